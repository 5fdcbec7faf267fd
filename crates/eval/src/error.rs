//! Typed errors of the evaluation crate.

use std::path::PathBuf;

/// What can go wrong loading scenarios or running episodes; each names the file and, where it
/// can, the line and field.
#[derive(Debug, thiserror::Error)]
pub enum EvalError {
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
    /// The YAML is malformed or has the wrong shape (the message carries line and column).
    #[error("{}: {message}", path.display())]
    Syntax {
        /// The file.
        path: PathBuf,
        /// Parser message with line and column.
        message: String,
    },
    /// A field holds a value that does not make sense for this scenario.
    #[error("{}{}: field `{field}`: {message}", path.display(), line.map(|l| format!(":{l}")).unwrap_or_default())]
    Field {
        /// The file.
        path: PathBuf,
        /// 1-based line of the value, when it could be found.
        line: Option<usize>,
        /// Dotted path of the field, e.g. `target.itinerary[2].region`.
        field: String,
        /// What was wrong and what was expected.
        message: String,
    },
    /// An output folder holds results of a different configuration, which a resume must not
    /// mix in.
    #[error("{}: {message}", path.display())]
    Mismatch {
        /// The folder's manifest.
        path: PathBuf,
        /// What differs and what to do.
        message: String,
    },
    /// The map of the scenario's environment could not be built.
    #[error(transparent)]
    Map(#[from] mllm_search_map::MapError),
    /// The model backend failed beyond its retries.
    #[error(transparent)]
    Mllm(#[from] mllm_search_mllm::MllmError),
}

impl EvalError {
    /// Shorthand for an I/O error while reading `path`.
    pub fn read(path: &std::path::Path, source: std::io::Error) -> EvalError {
        EvalError::Io {
            action: "reading",
            path: path.to_path_buf(),
            source,
        }
    }

    /// Shorthand for an I/O error while writing `path`.
    pub fn write(path: &std::path::Path, source: std::io::Error) -> EvalError {
        EvalError::Io {
            action: "writing",
            path: path.to_path_buf(),
            source,
        }
    }
}
