//! ROS `map_server` maps: a YAML header and a PGM (P2/P5) or PNG image.
//!
//! The conventions are map_server's: `origin` is the world pose of the lower-left pixel, pixel
//! values become occupancy probabilities `p = (255 - v) / 255` (or `v / 255` with `negate`),
//! and `mode` (trinary, scale, raw) decides how `p` becomes a cell value.

use std::io::Write;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::error::{MapError, parse_yaml, read_text};
use crate::grid::{FREE, OCCUPIED, OccupancyGrid, Origin, UNKNOWN};

/// How map_server turns pixels into occupancy values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Free, occupied or unknown only.
    Trinary,
    /// Free, occupied, or a scaled value in between; transparent pixels are unknown.
    Scale,
    /// The pixel value is the occupancy value.
    Raw,
}

/// The parsed YAML header of a map_server map.
#[derive(Clone, Debug, PartialEq)]
pub struct MapMetadata {
    /// Image path as written in the YAML (relative to the YAML's folder unless absolute).
    pub image: PathBuf,
    /// Metres per pixel.
    pub resolution: f64,
    /// World pose of the lower-left pixel.
    pub origin: Origin,
    /// Whether white means occupied.
    pub negate: bool,
    /// Probability above which a cell is occupied.
    pub occupied_thresh: f64,
    /// Probability below which a cell is free.
    pub free_thresh: f64,
    /// Pixel interpretation.
    pub mode: Mode,
}

/// map_server's defaults, used when a YAML leaves the thresholds out (some published maps do).
pub const DEFAULT_OCCUPIED_THRESH: f64 = 0.65;
/// See [`DEFAULT_OCCUPIED_THRESH`].
pub const DEFAULT_FREE_THRESH: f64 = 0.196;

#[derive(Deserialize)]
#[serde(untagged)]
enum IntOrBool {
    Int(i64),
    Bool(bool),
}

#[derive(Deserialize)]
struct RawYaml {
    image: Option<String>,
    resolution: Option<f64>,
    origin: Option<Vec<f64>>,
    negate: Option<IntOrBool>,
    occupied_thresh: Option<f64>,
    free_thresh: Option<f64>,
    mode: Option<String>,
}

/// Parses a map_server YAML header; `path` is only used in error messages.
pub fn parse_metadata(path: &Path, text: &str) -> Result<MapMetadata, MapError> {
    let raw: RawYaml = parse_yaml(path, text)?;
    let missing = |f: &str| MapError::field(path, f, "is missing (map_server requires it)");
    let image = raw.image.ok_or_else(|| missing("image"))?;
    let resolution = raw.resolution.ok_or_else(|| missing("resolution"))?;
    if !(resolution.is_finite() && resolution > 0.0) {
        return Err(MapError::field(
            path,
            "resolution",
            format!("must be a positive number of metres per pixel, got {resolution}"),
        ));
    }
    let origin = raw.origin.ok_or_else(|| missing("origin"))?;
    if origin.len() != 3 || origin.iter().any(|v| !v.is_finite()) {
        return Err(MapError::field(
            path,
            "origin",
            format!("expected [x, y, yaw] (three finite numbers), got {origin:?}"),
        ));
    }
    let negate = match raw.negate {
        None => false,
        Some(IntOrBool::Bool(b)) => b,
        Some(IntOrBool::Int(0)) => false,
        Some(IntOrBool::Int(1)) => true,
        Some(IntOrBool::Int(n)) => {
            return Err(MapError::field(
                path,
                "negate",
                format!("expected 0 or 1, got {n}"),
            ));
        }
    };
    let occupied_thresh = raw.occupied_thresh.unwrap_or(DEFAULT_OCCUPIED_THRESH);
    let free_thresh = raw.free_thresh.unwrap_or(DEFAULT_FREE_THRESH);
    for (f, v) in [
        ("occupied_thresh", occupied_thresh),
        ("free_thresh", free_thresh),
    ] {
        if !(0.0..=1.0).contains(&v) {
            return Err(MapError::field(
                path,
                f,
                format!("must be in [0, 1], got {v}"),
            ));
        }
    }
    if free_thresh >= occupied_thresh {
        return Err(MapError::field(
            path,
            "free_thresh",
            format!("must be below occupied_thresh ({occupied_thresh}), got {free_thresh}"),
        ));
    }
    let mode = match raw.mode.as_deref() {
        None | Some("trinary") => Mode::Trinary,
        Some("scale") => Mode::Scale,
        Some("raw") => Mode::Raw,
        Some(other) => {
            return Err(MapError::field(
                path,
                "mode",
                format!("expected trinary, scale or raw, got {other:?}"),
            ));
        }
    };
    Ok(MapMetadata {
        image: PathBuf::from(image),
        resolution,
        origin: Origin {
            x: origin[0],
            y: origin[1],
            yaw: origin[2],
        },
        negate,
        occupied_thresh,
        free_thresh,
        mode,
    })
}

/// Occupancy value of one pixel under map_server's rules (`color` is the channel average).
pub fn pixel_to_value(meta: &MapMetadata, color: u8, alpha: u8) -> i8 {
    if meta.mode == Mode::Raw {
        return if color > 100 { UNKNOWN } else { color as i8 };
    }
    if meta.mode == Mode::Scale && alpha == 0 {
        return UNKNOWN;
    }
    let c = color as f64;
    let p = if meta.negate {
        c / 255.0
    } else {
        (255.0 - c) / 255.0
    };
    if p > meta.occupied_thresh {
        OCCUPIED
    } else if p < meta.free_thresh {
        FREE
    } else if meta.mode == Mode::Scale {
        let v = 99.0 * (p - meta.free_thresh) / (meta.occupied_thresh - meta.free_thresh);
        (v.round() as i8).clamp(1, 99)
    } else {
        UNKNOWN
    }
}

/// Loads a map_server map (YAML + PGM/PNG) into an occupancy grid.
pub fn load_map(yaml_path: &Path) -> Result<OccupancyGrid, MapError> {
    let text = read_text(yaml_path)?;
    let meta = parse_metadata(yaml_path, &text)?;
    let image_path = resolve_image(yaml_path, &meta.image);
    let bytes = std::fs::read(&image_path).map_err(|e| MapError::read(&image_path, e))?;
    grid_from_image(&meta, &image_path, &bytes)
}

fn resolve_image(yaml_path: &Path, image: &Path) -> PathBuf {
    if image.is_absolute() {
        image.to_path_buf()
    } else {
        yaml_path.parent().unwrap_or(Path::new(".")).join(image)
    }
}

/// Decodes image bytes (PGM P2/P5 or PNG) into a grid with the header's geometry.
pub fn grid_from_image(
    meta: &MapMetadata,
    image_path: &Path,
    bytes: &[u8],
) -> Result<OccupancyGrid, MapError> {
    let format = image::guess_format(bytes).map_err(|_| MapError::Image {
        path: image_path.to_path_buf(),
        message: "not a recognised image; expected a PGM (P2 or P5) or PNG file".into(),
    })?;
    if !matches!(format, image::ImageFormat::Pnm | image::ImageFormat::Png) {
        return Err(MapError::Image {
            path: image_path.to_path_buf(),
            message: format!("{format:?} images are not supported; expected PGM (P2/P5) or PNG"),
        });
    }
    let img = image::load_from_memory_with_format(bytes, format).map_err(|e| MapError::Image {
        path: image_path.to_path_buf(),
        message: format!("cannot decode: {e}"),
    })?;
    let has_alpha = img.color().has_alpha();
    let channels = img.color().channel_count() - u8::from(has_alpha);
    let rgba = img.to_rgba8();
    let (w, h) = (rgba.width() as usize, rgba.height() as usize);
    if w == 0 || h == 0 {
        return Err(MapError::Image {
            path: image_path.to_path_buf(),
            message: "image has no pixels".into(),
        });
    }
    let mut grid = OccupancyGrid::new(w, h, meta.resolution, meta.origin);
    for (px, py, p) in rgba.enumerate_pixels() {
        let [r, g, b, a] = p.0;
        let color = if channels >= 3 {
            ((r as u16 + g as u16 + b as u16) / 3) as u8
        } else {
            r
        };
        let alpha = if has_alpha { a } else { 255 };
        // Image row 0 is the top; grid row 0 is the bottom.
        grid.set(
            px as usize,
            h - 1 - py as usize,
            pixel_to_value(meta, color, alpha),
        );
    }
    Ok(grid)
}

/// Pixel that map_saver writes for a cell value: 254 free, 0 occupied, 205 unknown.
pub fn value_to_pixel(v: i8) -> u8 {
    match v {
        FREE => 254,
        v if v >= OCCUPIED => 0,
        _ => 205,
    }
}

/// Writes `grid` as `yaml_path` plus a binary PGM (P5) next to it, trinary like map_saver, so
/// that ROS tools (map_server, nav2) read it unchanged.
pub fn save_map(grid: &OccupancyGrid, yaml_path: &Path) -> Result<(), MapError> {
    let stem = yaml_path
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("map");
    let pgm_name = format!("{stem}.pgm");
    let pgm_path = yaml_path.with_file_name(&pgm_name);
    let (w, h) = (grid.width(), grid.height());
    let mut buf = Vec::with_capacity(w * h + 64);
    write!(buf, "P5\n# mllm-search map\n{w} {h}\n255\n").expect("writing to a Vec");
    for row in (0..h).rev() {
        buf.extend((0..w).map(|col| value_to_pixel(grid.value(col, row))));
    }
    std::fs::write(&pgm_path, &buf).map_err(|e| MapError::write(&pgm_path, e))?;
    let o = grid.geometry.origin;
    let yaml = format!(
        "image: {pgm_name}\nmode: trinary\nresolution: {}\norigin: [{}, {}, {}]\nnegate: 0\noccupied_thresh: {}\nfree_thresh: {}\n",
        grid.resolution(),
        o.x,
        o.y,
        o.yaw,
        DEFAULT_OCCUPIED_THRESH,
        DEFAULT_FREE_THRESH
    );
    std::fs::write(yaml_path, yaml).map_err(|e| MapError::write(yaml_path, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn meta(mode: Mode) -> MapMetadata {
        MapMetadata {
            image: "m.pgm".into(),
            resolution: 0.05,
            origin: Origin::default(),
            negate: false,
            occupied_thresh: 0.65,
            free_thresh: 0.196,
            mode,
        }
    }

    #[test]
    fn map_saver_pixels_read_back() {
        let m = meta(Mode::Trinary);
        for v in [FREE, OCCUPIED, UNKNOWN] {
            assert_eq!(pixel_to_value(&m, value_to_pixel(v), 255), v);
        }
    }

    #[test]
    fn scale_mode_keeps_intermediate_values() {
        let m = meta(Mode::Scale);
        let v = pixel_to_value(&m, 128, 255);
        assert!(v > 0 && v < 100, "{v}");
        assert_eq!(pixel_to_value(&m, 128, 0), UNKNOWN);
    }

    #[test]
    fn negate_swaps_black_and_white() {
        let mut m = meta(Mode::Trinary);
        m.negate = true;
        assert_eq!(pixel_to_value(&m, 255, 255), OCCUPIED);
        assert_eq!(pixel_to_value(&m, 0, 255), FREE);
    }

    #[test]
    fn header_errors_name_the_field() {
        let p = Path::new("bad.yaml");
        let e = parse_metadata(p, "image: a.pgm\nresolution: 0.05\n").unwrap_err();
        assert!(e.to_string().contains("origin"), "{e}");
        let e = parse_metadata(p, "image: a.pgm\nresolution: -1\norigin: [0,0,0]\n").unwrap_err();
        assert!(e.to_string().contains("resolution"), "{e}");
        let e = parse_metadata(p, "image: a.pgm\nresolution: 0.05\norigin: [0, 0]\n").unwrap_err();
        assert!(e.to_string().contains("[x, y, yaw]"), "{e}");
        let e = parse_metadata(
            p,
            "image: a.pgm\nresolution: 0.05\norigin: [0,0,0]\nmode: fancy\n",
        )
        .unwrap_err();
        assert!(e.to_string().contains("trinary"), "{e}");
        let e = parse_metadata(p, "image: [a\nresolution: 0.05\n").unwrap_err();
        assert!(e.to_string().contains("line"), "{e}");
    }

    #[test]
    fn integer_origin_and_boolean_negate_are_accepted() {
        let m = parse_metadata(
            Path::new("m.yaml"),
            "image: m.png\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: false\n",
        )
        .unwrap();
        assert_eq!(m.origin, Origin::default());
        assert_eq!(m.free_thresh, DEFAULT_FREE_THRESH);
    }
}
