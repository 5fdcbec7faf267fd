//! Vector floor plans (environments): outline, walls, doors, regions and objects, rasterised to
//! an occupancy grid. The format is documented in `docs/environments.md`.

use std::collections::HashSet;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{MapError, parse_yaml, read_text};
use crate::grid::{FREE, GridGeometry, OCCUPIED, OccupancyGrid, Origin, UNKNOWN};
use crate::polygon::Polygon;
use crate::regions::{Region, check_polygon};

/// Default raster resolution of environments, metres per cell.
pub const DEFAULT_RESOLUTION: f64 = 0.05;

/// An object in the building: what the planners' O_r and O_w assignments are made of.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnvObject {
    /// Category, as perception would name it ("bed", "chair").
    pub label: String,
    /// Optional unique instance name.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Centre x, metres.
    pub x: f64,
    /// Centre y, metres.
    pub y: f64,
    /// Rotation of the footprint, degrees counter-clockwise.
    #[serde(default)]
    pub yaw_deg: f64,
    /// Footprint: length along the object's own x axis, then width, metres.
    pub size: [f64; 2],
    /// Height, metres.
    pub height: f64,
    /// Whether the robot cannot drive through it (and so it is drawn into the grid).
    pub blocks: bool,
}

impl EnvObject {
    /// The rotated footprint polygon.
    pub fn footprint(&self) -> Polygon {
        Polygon::oriented_rect(
            self.x,
            self.y,
            self.yaw_deg.to_radians(),
            self.size[0],
            self.size[1],
        )
    }

    /// Name if given, otherwise the label.
    pub fn display_name(&self) -> &str {
        self.name.as_deref().unwrap_or(&self.label)
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct WallSpec {
    points: Vec<[f64; 2]>,
    thickness: Option<f64>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct DoorSpec {
    name: Option<String>,
    from: [f64; 2],
    to: [f64; 2],
    #[serde(default = "yes")]
    open: bool,
}

fn yes() -> bool {
    true
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RegionSpec {
    id: String,
    name: String,
    description: String,
    polygon: Option<Vec<[f64; 2]>>,
    polygons: Option<Vec<Vec<[f64; 2]>>>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct EnvironmentSpec {
    schema_version: u32,
    name: String,
    title: Option<String>,
    resolution: Option<f64>,
    wall_thickness: Option<f64>,
    outline: Vec<[f64; 2]>,
    #[serde(default)]
    walls: Vec<WallSpec>,
    #[serde(default)]
    doors: Vec<DoorSpec>,
    regions: Vec<RegionSpec>,
    #[serde(default)]
    objects: Vec<EnvObject>,
}

/// A wall polyline with its thickness.
#[derive(Clone, Debug, PartialEq)]
pub struct Wall {
    /// Vertices of the centre line, metres.
    pub points: Vec<[f64; 2]>,
    /// Full thickness, metres.
    pub thickness: f64,
}

/// A door opening between two jambs on a wall's centre line.
#[derive(Clone, Debug, PartialEq)]
pub struct Door {
    /// Optional name.
    pub name: Option<String>,
    /// First jamb.
    pub from: [f64; 2],
    /// Second jamb.
    pub to: [f64; 2],
    /// A closed door is drawn as wall.
    pub open: bool,
}

/// A building described by vectors, checked and ready to rasterise.
#[derive(Clone, Debug, PartialEq)]
pub struct Environment {
    /// Short identifier.
    pub name: String,
    /// One line for people.
    pub title: String,
    /// Default raster resolution.
    pub resolution: f64,
    /// Floor footprint.
    pub outline: Polygon,
    /// Walls.
    pub walls: Vec<Wall>,
    /// Door openings.
    pub doors: Vec<Door>,
    /// Search regions.
    pub regions: Vec<Region>,
    /// Objects.
    pub objects: Vec<EnvObject>,
}

const HOSPITAL: &str = include_str!("../environments/hospital.yaml");
const OFFICE: &str = include_str!("../environments/office.yaml");

/// Names of the environments embedded in the binary.
pub const BUILTIN: [&str; 2] = ["hospital", "office"];

impl Environment {
    /// One of the embedded environments by name (`hospital`, `office`).
    pub fn builtin(name: &str) -> Option<Environment> {
        let text = match name {
            "hospital" => HOSPITAL,
            "office" => OFFICE,
            _ => return None,
        };
        let path = format!("<built-in {name}.yaml>");
        Some(
            Environment::parse(Path::new(&path), text)
                .expect("built-in environments are checked by the tests"),
        )
    }

    /// Loads an environment file.
    pub fn load(path: &Path) -> Result<Environment, MapError> {
        Environment::parse(path, &read_text(path)?)
    }

    /// Parses and checks environment YAML; `path` is only used in error messages.
    pub fn parse(path: &Path, text: &str) -> Result<Environment, MapError> {
        let spec: EnvironmentSpec = parse_yaml(path, text)?;
        if spec.schema_version != 1 {
            return Err(MapError::field(
                path,
                "schema_version",
                format!("expected 1, got {}", spec.schema_version),
            ));
        }
        let positive = |field: &str, v: f64| -> Result<f64, MapError> {
            if v.is_finite() && v > 0.0 {
                Ok(v)
            } else {
                Err(MapError::field(
                    path,
                    field,
                    format!("must be a positive number, got {v}"),
                ))
            }
        };
        let resolution = positive("resolution", spec.resolution.unwrap_or(DEFAULT_RESOLUTION))?;
        let default_thickness = positive("wall_thickness", spec.wall_thickness.unwrap_or(0.15))?;
        let outline = check_polygon(path, "outline", &spec.outline)?;
        let mut walls = Vec::with_capacity(spec.walls.len());
        for (i, w) in spec.walls.into_iter().enumerate() {
            if w.points.len() < 2 {
                return Err(MapError::field(
                    path,
                    format!("walls[{i}].points"),
                    "a wall needs at least 2 points",
                ));
            }
            let thickness = positive(
                &format!("walls[{i}].thickness"),
                w.thickness.unwrap_or(default_thickness),
            )?;
            walls.push(Wall {
                points: w.points,
                thickness,
            });
        }
        let doors = spec
            .doors
            .into_iter()
            .map(|d| Door {
                name: d.name,
                from: d.from,
                to: d.to,
                open: d.open,
            })
            .collect();
        let mut ids = HashSet::new();
        let mut regions = Vec::with_capacity(spec.regions.len());
        for (i, r) in spec.regions.into_iter().enumerate() {
            let valid_id = !r.id.is_empty()
                && r.id
                    .chars()
                    .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_');
            if !valid_id {
                return Err(MapError::field(
                    path,
                    format!("regions[{i}].id"),
                    format!("expected [a-z0-9_]+, got {:?}", r.id),
                ));
            }
            if !ids.insert(r.id.clone()) {
                return Err(MapError::field(
                    path,
                    format!("regions[{i}].id"),
                    format!("duplicate region id {:?}", r.id),
                ));
            }
            let mut polygons = Vec::new();
            if let Some(p) = &r.polygon {
                polygons.push(check_polygon(path, &format!("regions[{i}].polygon"), p)?);
            }
            for (j, p) in r.polygons.iter().flatten().enumerate() {
                polygons.push(check_polygon(
                    path,
                    &format!("regions[{i}].polygons[{j}]"),
                    p,
                )?);
            }
            if polygons.is_empty() {
                return Err(MapError::field(
                    path,
                    format!("regions[{i}]"),
                    "needs `polygon` or `polygons`",
                ));
            }
            regions.push(Region {
                id: r.id,
                name: r.name,
                description: r.description,
                polygons,
            });
        }
        let mut names = HashSet::new();
        for (i, o) in spec.objects.iter().enumerate() {
            positive(&format!("objects[{i}].size[0]"), o.size[0])?;
            positive(&format!("objects[{i}].size[1]"), o.size[1])?;
            positive(&format!("objects[{i}].height"), o.height)?;
            if let Some(n) = &o.name
                && !names.insert(n.clone())
            {
                return Err(MapError::field(
                    path,
                    format!("objects[{i}].name"),
                    format!("duplicate object name {n:?}"),
                ));
            }
        }
        Ok(Environment {
            name: spec.name,
            title: spec.title.unwrap_or_default(),
            resolution,
            outline,
            walls,
            doors,
            regions,
            objects: spec.objects,
        })
    }

    /// Rasterises the plan at `resolution` metres per cell (see `docs/environments.md`).
    pub fn rasterise(&self, resolution: f64) -> OccupancyGrid {
        let [x0, y0, x1, y1] = self.outline.bbox();
        let margin = 0.5;
        let width = ((x1 - x0 + 2.0 * margin) / resolution).ceil() as usize;
        let height = ((y1 - y0 + 2.0 * margin) / resolution).ceil() as usize;
        let origin = Origin {
            x: x0 - margin,
            y: y0 - margin,
            yaw: 0.0,
        };
        let mut grid = OccupancyGrid::new(width, height, resolution, origin);
        let g = grid.geometry;
        let mut inside = vec![false; g.len()];
        self.outline
            .for_each_cell(&g, |cx, cy| inside[g.index(cx, cy)] = true);
        for (v, &ins) in grid.data.iter_mut().zip(&inside) {
            *v = if ins { FREE } else { UNKNOWN };
        }
        let max_thickness = self.walls.iter().map(|w| w.thickness).fold(0.0, f64::max);
        for w in &self.walls {
            for seg in w.points.windows(2) {
                draw_thick_segment(&mut grid, seg[0], seg[1], w.thickness, OCCUPIED);
            }
        }
        for d in &self.doors {
            let poly = door_polygon(d, max_thickness + 2.0 * resolution);
            let value = if d.open { FREE } else { OCCUPIED };
            poly.for_each_cell(&g, |cx, cy| {
                if inside[g.index(cx, cy)] {
                    grid.set(cx, cy, value);
                }
            });
        }
        for o in self.objects.iter().filter(|o| o.blocks) {
            o.footprint()
                .for_each_cell(&g, |cx, cy| grid.set(cx, cy, OCCUPIED));
            // Objects smaller than a cell still block the cell under their centre.
            if let Some((cx, cy)) = g.world_to_cell(o.x, o.y) {
                grid.set(cx, cy, OCCUPIED);
            }
        }
        grid
    }
}

fn door_polygon(d: &Door, depth: f64) -> Polygon {
    let (dx, dy) = (d.to[0] - d.from[0], d.to[1] - d.from[1]);
    let len = dx.hypot(dy);
    let c = [(d.from[0] + d.to[0]) / 2.0, (d.from[1] + d.to[1]) / 2.0];
    Polygon::oriented_rect(c[0], c[1], dy.atan2(dx), len, depth)
}

/// Marks every cell whose centre is within `thickness / 2` of segment a-b, plus the cells the
/// segment passes through, so a wall is never thinner than a cell or leaky.
fn draw_thick_segment(
    grid: &mut OccupancyGrid,
    a: [f64; 2],
    b: [f64; 2],
    thickness: f64,
    value: i8,
) {
    let g: GridGeometry = grid.geometry;
    let r = thickness / 2.0;
    let (xmin, xmax) = (a[0].min(b[0]) - r, a[0].max(b[0]) + r);
    let (ymin, ymax) = (a[1].min(b[1]) - r, a[1].max(b[1]) + r);
    let (c0, r0) = g.world_to_cell_f(xmin, ymin);
    let (c1, r1) = g.world_to_cell_f(xmax, ymax);
    let clamp = |v: f64, n: usize| v.floor().clamp(0.0, n as f64 - 1.0) as usize;
    for cy in clamp(r0, g.height)..=clamp(r1, g.height) {
        for cx in clamp(c0, g.width)..=clamp(c1, g.width) {
            let p = g.cell_to_world(cx, cy);
            if point_segment_distance(p, a, b) <= r {
                grid.set(cx, cy, value);
            }
        }
    }
    let (fa, fb) = (g.world_to_cell_f(a[0], a[1]), g.world_to_cell_f(b[0], b[1]));
    let steps = ((fb.0 - fa.0).abs().max((fb.1 - fa.1).abs()) * 2.0).ceil() as usize + 1;
    for i in 0..=steps {
        let t = i as f64 / steps as f64;
        let (x, y) = (fa.0 + t * (fb.0 - fa.0), fa.1 + t * (fb.1 - fa.1));
        if x >= 0.0 && y >= 0.0 && (x as usize) < g.width && (y as usize) < g.height {
            grid.set(x as usize, y as usize, value);
        }
    }
}

/// Euclidean distance from point p to segment a-b.
pub fn point_segment_distance(p: (f64, f64), a: [f64; 2], b: [f64; 2]) -> f64 {
    let (vx, vy) = (b[0] - a[0], b[1] - a[1]);
    let (wx, wy) = (p.0 - a[0], p.1 - a[1]);
    let l2 = vx * vx + vy * vy;
    let t = if l2 > 0.0 {
        ((wx * vx + wy * vy) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p.0 - (a[0] + t * vx)).hypot(p.1 - (a[1] + t * vy))
}

#[cfg(test)]
mod tests {
    use super::*;

    const ROOM: &str = "schema_version: 1\nname: t\noutline: [[0,0],[10,0],[10,5],[0,5]]\nwalls:\n  - points: [[0,0],[10,0],[10,5],[0,5],[0,0]]\n  - points: [[5,0],[5,5]]\ndoors:\n  - from: [5, 2]\n    to: [5, 3]\nregions:\n  - id: left\n    name: Left\n    description: the left room\n    polygon: [[0,0],[5,0],[5,5],[0,5]]\nobjects:\n  - label: table\n    x: 2\n    y: 2.5\n    size: [1, 1]\n    height: 0.7\n    blocks: true\n";

    #[test]
    fn rasterises_walls_doors_and_objects() {
        let env = Environment::parse(Path::new("t.yaml"), ROOM).unwrap();
        let grid = env.rasterise(0.1);
        let g = grid.geometry;
        let at = |x: f64, y: f64| {
            let (cx, cy) = g.world_to_cell(x, y).unwrap();
            grid.value(cx, cy)
        };
        assert_eq!(at(-0.3, 2.0), UNKNOWN, "outside the outline");
        assert_eq!(at(0.0, 2.0), OCCUPIED, "outer wall");
        assert_eq!(at(5.0, 1.0), OCCUPIED, "inner wall");
        assert_eq!(at(5.0, 2.5), FREE, "door");
        assert_eq!(at(2.0, 2.5), OCCUPIED, "blocking table");
        assert_eq!(at(7.0, 2.5), FREE, "floor");
    }

    #[test]
    fn unknown_fields_are_rejected_with_a_line() {
        let text = ROOM.replace("walls:", "wals:");
        let e = Environment::parse(Path::new("t.yaml"), &text)
            .unwrap_err()
            .to_string();
        assert!(e.contains("t.yaml") && e.contains("wals"), "{e}");
    }

    #[test]
    fn bad_region_id() {
        let text = ROOM.replace("id: left", "id: Left Room");
        let e = Environment::parse(Path::new("t.yaml"), &text)
            .unwrap_err()
            .to_string();
        assert!(e.contains("regions[0].id"), "{e}");
    }

    #[test]
    fn builtin_environments_load() {
        for name in BUILTIN {
            let env = Environment::builtin(name).unwrap();
            assert!(!env.regions.is_empty());
        }
    }
}
