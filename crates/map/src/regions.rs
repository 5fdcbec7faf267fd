//! Named search regions and the region files that attach them to external maps.
//!
//! Three layouts load:
//! - regions with their own polygons (`polygon:` or `polygons:`), the format we write;
//! - regions that list `areas:` by id plus a top-level `areas:` list with polygons, the layout
//!   of the `regions.proposed.yaml` annotations of the AWS hospital and ServiceSim office;
//! - the BWI `locations.yaml` layout (`locations:` names and `polygons:` of pixel coordinates on
//!   the map image), used by the UT Austin GDC maps.

use std::collections::{HashMap, HashSet};
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{MapError, parse_yaml, read_text};
use crate::grid::GridGeometry;
use crate::polygon::Polygon;

/// A search region r_i: what the region planner scores and the picture labels.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Region {
    /// Stable identifier (`[a-z0-9_]` for our files; kept as given for external ones).
    pub id: String,
    /// Label L_r shown to the MLLM and on the picture, e.g. "Main Lobby".
    pub name: String,
    /// One line on what is there, for prompts and people.
    #[serde(default)]
    pub description: String,
    /// The rooms or zones that make up the region, in map metres.
    pub polygons: Vec<Polygon>,
}

impl Region {
    /// True if the world point lies in any of the region's polygons.
    pub fn contains(&self, x: f64, y: f64) -> bool {
        self.polygons.iter().any(|p| p.contains(x, y))
    }

    /// Total area in square metres.
    pub fn area(&self) -> f64 {
        self.polygons.iter().map(Polygon::area).sum()
    }
}

/// The region (index into `regions`) containing a point; the first match wins, so that files
/// with overlapping polygons still give one answer.
pub fn region_at(regions: &[Region], x: f64, y: f64) -> Option<usize> {
    regions.iter().position(|r| r.contains(x, y))
}

/// How far outside every region an object may be and still be assigned to the closest one:
/// enough for things on a region's walls (an elevator door, a painting), not for things in
/// rooms no region covers (a restroom's sink).
pub const NEAREST_REGION_M: f64 = 1.0;

/// The region an object belongs to in O_r: the one containing the point, else the closest
/// region within [`NEAREST_REGION_M`] (distance to its polygons' edges), else none.
///
/// ```
/// use mllm_search_map::polygon::Polygon;
/// use mllm_search_map::regions::{Region, closest_region};
/// let r = |id: &str, x0: f64| Region { id: id.into(), name: id.into(), description: String::new(), polygons: vec![Polygon::rect(x0, 0.0, x0 + 4.0, 4.0)] };
/// let regions = [r("a", 0.0), r("b", 10.0)];
/// assert_eq!(closest_region(&regions, 2.0, 2.0), Some(0));
/// assert_eq!(closest_region(&regions, 4.5, 2.0), Some(0)); // on a's wall
/// assert_eq!(closest_region(&regions, 7.0, 2.0), None); // between, far from both
/// ```
pub fn closest_region(regions: &[Region], x: f64, y: f64) -> Option<usize> {
    if let Some(i) = region_at(regions, x, y) {
        return Some(i);
    }
    regions
        .iter()
        .enumerate()
        .map(|(i, r)| {
            let d = r
                .polygons
                .iter()
                .flat_map(|p| {
                    p.points
                        .iter()
                        .zip(p.points.iter().cycle().skip(1))
                        .map(|(a, b)| crate::floorplan::point_segment_distance((x, y), *a, *b))
                })
                .fold(f64::INFINITY, f64::min);
            (i, d)
        })
        .filter(|&(_, d)| d <= NEAREST_REGION_M)
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(i, _)| i)
}

#[derive(Deserialize)]
struct RegionFile {
    schema_version: Option<u32>,
    regions: Option<Vec<RegionEntry>>,
    areas: Option<Vec<AreaEntry>>,
    locations: Option<Vec<String>>,
    polygons: Option<Vec<Vec<f64>>>,
}

#[derive(Deserialize)]
struct RegionEntry {
    id: String,
    name: Option<String>,
    description: Option<String>,
    note: Option<String>,
    polygon: Option<Vec<[f64; 2]>>,
    polygons: Option<Vec<Vec<[f64; 2]>>>,
    areas: Option<Vec<String>>,
}

#[derive(Deserialize)]
struct AreaEntry {
    id: String,
    label: Option<String>,
    polygon: Vec<[f64; 2]>,
}

/// Loads a region file for a map with geometry `geometry` (needed only for pixel polygons).
pub fn load_regions(path: &Path, geometry: &GridGeometry) -> Result<Vec<Region>, MapError> {
    let text = read_text(path)?;
    parse_regions(path, &text, geometry)
}

/// Parses region-file text; `path` is only used in error messages.
pub fn parse_regions(
    path: &Path,
    text: &str,
    geometry: &GridGeometry,
) -> Result<Vec<Region>, MapError> {
    let file: RegionFile = parse_yaml(path, text)?;
    if let Some(v) = file.schema_version
        && v != 1
    {
        return Err(MapError::field(
            path,
            "schema_version",
            format!("expected 1, got {v}"),
        ));
    }
    let regions = match (file.regions, file.locations) {
        (Some(entries), _) => regions_from_entries(path, entries, file.areas.unwrap_or_default())?,
        (None, Some(names)) => {
            regions_from_pixels(path, names, file.polygons.unwrap_or_default(), geometry)?
        }
        (None, None) => {
            return Err(MapError::field(
                path,
                "regions",
                "is missing: expected a list of regions (or a BWI `locations:` list with `polygons:`)",
            ));
        }
    };
    let mut seen = HashSet::new();
    for (i, r) in regions.iter().enumerate() {
        if !seen.insert(r.id.as_str()) {
            return Err(MapError::field(
                path,
                format!("regions[{i}].id"),
                format!("duplicate id {:?}", r.id),
            ));
        }
    }
    Ok(regions)
}

pub(crate) fn check_polygon(
    path: &Path,
    field: &str,
    pts: &[[f64; 2]],
) -> Result<Polygon, MapError> {
    if pts.len() < 3 {
        return Err(MapError::field(
            path,
            field,
            format!("a polygon needs at least 3 points, got {}", pts.len()),
        ));
    }
    if pts.iter().flatten().any(|v| !v.is_finite()) {
        return Err(MapError::field(
            path,
            field,
            "has a coordinate that is not a finite number",
        ));
    }
    let p = Polygon::new(pts.to_vec());
    if p.area() <= 0.0 {
        return Err(MapError::field(
            path,
            field,
            "has zero area (are the points collinear?)",
        ));
    }
    Ok(p)
}

fn regions_from_entries(
    path: &Path,
    entries: Vec<RegionEntry>,
    areas: Vec<AreaEntry>,
) -> Result<Vec<Region>, MapError> {
    let mut area_by_id: HashMap<String, (Polygon, Option<String>)> = HashMap::new();
    for (i, a) in areas.into_iter().enumerate() {
        let poly = check_polygon(path, &format!("areas[{i}].polygon"), &a.polygon)?;
        area_by_id.insert(a.id, (poly, a.label));
    }
    let mut out = Vec::with_capacity(entries.len());
    for (i, e) in entries.into_iter().enumerate() {
        let mut polygons = Vec::new();
        let mut labels = Vec::new();
        if let Some(p) = &e.polygon {
            polygons.push(check_polygon(path, &format!("regions[{i}].polygon"), p)?);
        }
        for (j, p) in e.polygons.iter().flatten().enumerate() {
            polygons.push(check_polygon(
                path,
                &format!("regions[{i}].polygons[{j}]"),
                p,
            )?);
        }
        for (j, a) in e.areas.iter().flatten().enumerate() {
            let (poly, label) = area_by_id.get(a).ok_or_else(|| {
                MapError::field(
                    path,
                    format!("regions[{i}].areas[{j}]"),
                    format!("no area with id {a:?} in `areas`"),
                )
            })?;
            polygons.push(poly.clone());
            labels.extend(label.clone());
        }
        if polygons.is_empty() {
            return Err(MapError::field(
                path,
                format!("regions[{i}]"),
                format!(
                    "region {:?} has no geometry: give `polygon`, `polygons` or `areas`",
                    e.id
                ),
            ));
        }
        let description = e
            .description
            .or(e.note)
            .unwrap_or_else(|| labels.join("; "));
        out.push(Region {
            name: e.name.unwrap_or_else(|| e.id.clone()),
            id: e.id,
            description,
            polygons,
        });
    }
    Ok(out)
}

fn regions_from_pixels(
    path: &Path,
    names: Vec<String>,
    polygons: Vec<Vec<f64>>,
    g: &GridGeometry,
) -> Result<Vec<Region>, MapError> {
    if names.len() != polygons.len() {
        return Err(MapError::field(
            path,
            "polygons",
            format!(
                "has {} entries but `locations` names {}",
                polygons.len(),
                names.len()
            ),
        ));
    }
    let mut out = Vec::with_capacity(names.len());
    for (i, (name, flat)) in names.into_iter().zip(polygons).enumerate() {
        if flat.len() % 2 != 0 {
            return Err(MapError::field(
                path,
                format!("polygons[{i}]"),
                "expected pairs of pixel coordinates [col, row, ...]",
            ));
        }
        // Pixel corners: column c is world x = origin + c * res; row r counts from the image top.
        let pts: Vec<[f64; 2]> = flat
            .chunks_exact(2)
            .map(|c| {
                let (lx, ly) = (c[0] * g.resolution, (g.height as f64 - c[1]) * g.resolution);
                let (s, co) = g.origin.yaw.sin_cos();
                [g.origin.x + co * lx - s * ly, g.origin.y + s * lx + co * ly]
            })
            .collect();
        let poly = check_polygon(path, &format!("polygons[{i}]"), &pts)?;
        out.push(Region {
            id: name.clone(),
            name,
            description: String::new(),
            polygons: vec![poly],
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::Origin;

    fn geom() -> GridGeometry {
        GridGeometry {
            width: 100,
            height: 100,
            resolution: 0.1,
            origin: Origin::default(),
        }
    }

    #[test]
    fn areas_are_resolved() {
        let text = "regions:\n  - id: a\n    name: A\n    areas: [r1, r2]\nareas:\n  - id: r1\n    label: room one\n    polygon: [[0,0],[1,0],[1,1]]\n  - id: r2\n    polygon: [[2,2],[3,2],[3,3],[2,3]]\n";
        let r = parse_regions(Path::new("r.yaml"), text, &geom()).unwrap();
        assert_eq!(r.len(), 1);
        assert_eq!(r[0].polygons.len(), 2);
        assert_eq!(r[0].description, "room one");
        assert!(r[0].contains(2.5, 2.5));
    }

    #[test]
    fn unknown_area_is_named() {
        let text = "regions:\n  - id: a\n    areas: [nope]\n";
        let e = parse_regions(Path::new("r.yaml"), text, &geom())
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("regions[0].areas[0]") && e.contains("nope"),
            "{e}"
        );
    }

    #[test]
    fn pixel_polygons_flip_rows() {
        let text = "locations: [room]\npolygons:\n- [0, 100, 10, 100, 10, 90, 0, 90]\n";
        let r = parse_regions(Path::new("l.yaml"), text, &geom()).unwrap();
        assert!(r[0].contains(0.5, 0.5));
        assert!(!r[0].contains(0.5, 9.5));
    }

    #[test]
    fn degenerate_polygon_is_rejected() {
        let text = "regions:\n  - id: a\n    polygon: [[0,0],[1,1]]\n";
        let e = parse_regions(Path::new("r.yaml"), text, &geom())
            .unwrap_err()
            .to_string();
        assert!(e.contains("at least 3 points"), "{e}");
    }
}
