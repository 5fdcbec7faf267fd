//! The 2.5D world the simulated sensors see: walls from the occupancy grid (2.5 m tall),
//! objects as boxes from the floor to their height with a label, and people as upright
//! cylinders. Sensors cast rays through its cells.

use mllm_search_map::GridGeometry;
use mllm_search_map::OccupancyGrid;
use mllm_search_map::floorplan::EnvObject;

/// Height of walls, metres.
pub const WALL_HEIGHT: f64 = 2.5;
/// Radius of a person's body, metres.
pub const PERSON_RADIUS: f64 = 0.3;
/// Height of a person, metres.
pub const PERSON_HEIGHT: f64 = 1.7;
/// Label index of walls in [`Scene::labels`].
pub const WALL: u16 = 0;
/// Label index of people.
pub const PERSON: u16 = 1;
/// Label value for "nothing" (floor, or out of range) in label images.
pub const NONE: u16 = u16::MAX;

/// What occupies one cell.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Occupant {
    /// Label index into [`Scene::labels`].
    pub label: u16,
    /// Object index into [`Scene::objects`], if an object.
    pub object: Option<usize>,
    /// Top of it, metres above the floor.
    pub top: f64,
    /// Whether it stops a lidar beam and the robot (walls, furniture that blocks); curtains,
    /// rugs and the like do not.
    pub solid: bool,
}

/// The world as sensors see it.
#[derive(Clone, Debug)]
pub struct Scene {
    /// Cell geometry (that of the environment's grid).
    pub geometry: GridGeometry,
    /// Per cell, the tallest thing in it, if any.
    pub cells: Vec<Option<Occupant>>,
    /// Label names; 0 is "wall", 1 is "person", then the objects' labels in first-seen order.
    pub labels: Vec<String>,
    /// The objects (ground truth, for tests and the ground-truth segmenter).
    pub objects: Vec<EnvObject>,
    /// Each object's label index.
    pub object_labels: Vec<u16>,
}

impl Scene {
    /// The scene of an environment: occupied grid cells are walls unless an object covers them;
    /// every object (blocking or not) is a box of its height.
    pub fn new(grid: &OccupancyGrid, objects: &[EnvObject]) -> Scene {
        let g = grid.geometry;
        let mut cells: Vec<Option<Occupant>> = vec![None; g.len()];
        for cy in 0..g.height {
            for cx in 0..g.width {
                if !grid.is_free(cx, cy) && grid.value(cx, cy) > 50 {
                    cells[g.index(cx, cy)] = Some(Occupant {
                        label: WALL,
                        object: None,
                        top: WALL_HEIGHT,
                        solid: true,
                    });
                }
            }
        }
        let mut labels = vec!["wall".to_string(), "person".to_string()];
        let mut object_labels = Vec::new();
        for (i, o) in objects.iter().enumerate() {
            let label = match labels.iter().position(|l| *l == o.label) {
                Some(k) => k as u16,
                None => {
                    labels.push(o.label.clone());
                    (labels.len() - 1) as u16
                }
            };
            object_labels.push(label);
            o.footprint().for_each_cell(&g, |cx, cy| {
                let k = g.index(cx, cy);
                // An object inside a wall cell (a painting) takes the cell: it is what the
                // camera sees there.
                let replace = match cells[k] {
                    None => true,
                    Some(c) => c.object.is_none() || c.top < o.height,
                };
                if replace {
                    let in_wall = cells[k].is_some_and(|c| c.label == WALL);
                    cells[k] = Some(Occupant {
                        label,
                        object: Some(i),
                        top: o.height.min(WALL_HEIGHT),
                        solid: o.blocks || in_wall,
                    });
                }
            });
        }
        Scene {
            geometry: g,
            cells,
            labels,
            objects: objects.to_vec(),
            object_labels,
        }
    }

    /// What occupies the cell containing a world point (None outside the grid or on free floor).
    pub fn at(&self, x: f64, y: f64) -> Option<Occupant> {
        let (cx, cy) = self.geometry.world_to_cell(x, y)?;
        self.cells[self.geometry.index(cx, cy)]
    }

    /// Whether a world point lies outside the grid.
    pub fn outside(&self, x: f64, y: f64) -> bool {
        self.geometry.world_to_cell(x, y).is_none()
    }
}

/// A hit along a horizontal ray.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// Distance from the ray origin, metres.
    pub distance: f64,
    /// What was hit.
    pub occupant: Occupant,
}

/// Everything a horizontal ray from (x, y) in direction `angle` meets up to `max_range`, in
/// order of distance, stopping at the first wall (walls are taller than anything seen over
/// them); people (centres in `people`) are cylinders of [`PERSON_RADIUS`].
pub fn cast(
    scene: &Scene,
    x: f64,
    y: f64,
    angle: f64,
    max_range: f64,
    people: &[(f64, f64)],
) -> Vec<Hit> {
    let (dx, dy) = (angle.cos(), angle.sin());
    let step = scene.geometry.resolution * 0.5;
    let mut hits: Vec<Hit> = Vec::new();
    // People: ray-circle intersections.
    for &(px, py) in people {
        let (ox, oy) = (px - x, py - y);
        let t = ox * dx + oy * dy;
        let d2 = ox * ox + oy * oy - t * t;
        let r2 = PERSON_RADIUS * PERSON_RADIUS;
        if t > 0.0 && d2 <= r2 {
            let near = t - (r2 - d2).sqrt();
            if near > 0.0 && near <= max_range {
                hits.push(Hit {
                    distance: near,
                    occupant: Occupant {
                        label: PERSON,
                        object: None,
                        top: PERSON_HEIGHT,
                        solid: true,
                    },
                });
            }
        }
    }
    let mut last: Option<(usize, Option<usize>)> = None;
    let mut t = 0.0;
    while t <= max_range {
        let (px, py) = (x + dx * t, y + dy * t);
        if scene.outside(px, py) {
            break;
        }
        if let Some(o) = scene.at(px, py) {
            let key = (o.label as usize, o.object);
            if last != Some(key) {
                hits.push(Hit {
                    distance: t,
                    occupant: o,
                });
                last = Some(key);
            }
            if o.label == WALL {
                break;
            }
        } else {
            last = None;
        }
        t += step;
    }
    hits.sort_by(|a, b| a.distance.total_cmp(&b.distance));
    // Nothing behind the first wall.
    if let Some(k) = hits.iter().position(|h| h.occupant.label == WALL) {
        hits.truncate(k + 1);
    }
    hits
}
