//! Typed errors of the map crate.

use std::path::{Path, PathBuf};

/// Everything that can go wrong while loading, building or rendering a map; each variant names
/// the file (and where it can, the field or line) so that a user knows what to fix.
#[derive(Debug, thiserror::Error)]
pub enum MapError {
    /// A file could not be read or written.
    #[error("{action} {}: {source}", path.display())]
    Io {
        /// "reading" or "writing".
        action: &'static str,
        /// The file.
        path: PathBuf,
        /// The operating system's reason.
        #[source]
        source: std::io::Error,
    },
    /// A YAML or JSON document is malformed or has the wrong shape (the message carries the line
    /// and column).
    #[error("{}: {message}", path.display())]
    Syntax {
        /// The file.
        path: PathBuf,
        /// Parser message with line and column.
        message: String,
    },
    /// A document parsed but a field holds a value that makes no sense.
    #[error("{}: field `{field}`: {message}", path.display())]
    Field {
        /// The file.
        path: PathBuf,
        /// Dotted path of the field, e.g. `regions[3].polygon`.
        field: String,
        /// What was wrong and what was expected.
        message: String,
    },
    /// An image could not be decoded or is of a kind map_server does not use.
    #[error("{}: {message}", path.display())]
    Image {
        /// The image file.
        path: PathBuf,
        /// What was wrong and what was expected.
        message: String,
    },
    /// The inputs are readable but the waypoint map cannot be built from them (no free space, bad
    /// parameters).
    #[error("{0}")]
    Build(String),
}

impl MapError {
    /// Shorthand for an I/O error while reading `path`.
    pub fn read(path: &Path, source: std::io::Error) -> MapError {
        MapError::Io {
            action: "reading",
            path: path.to_path_buf(),
            source,
        }
    }

    /// Shorthand for an I/O error while writing `path`.
    pub fn write(path: &Path, source: std::io::Error) -> MapError {
        MapError::Io {
            action: "writing",
            path: path.to_path_buf(),
            source,
        }
    }

    /// Shorthand for a bad field value.
    pub fn field(path: &Path, field: impl Into<String>, message: impl Into<String>) -> MapError {
        MapError::Field {
            path: path.to_path_buf(),
            field: field.into(),
            message: message.into(),
        }
    }
}

/// Parses YAML into `T`, turning parser errors into [`MapError::Syntax`] with line and column.
pub(crate) fn parse_yaml<T: serde::de::DeserializeOwned>(
    path: &Path,
    text: &str,
) -> Result<T, MapError> {
    serde_saphyr::from_str(text).map_err(|e| MapError::Syntax {
        path: path.to_path_buf(),
        message: e.to_string(),
    })
}

/// Reads a whole text file.
pub(crate) fn read_text(path: &Path) -> Result<String, MapError> {
    std::fs::read_to_string(path).map_err(|e| MapError::read(path, e))
}
