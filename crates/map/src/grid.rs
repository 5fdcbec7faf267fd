//! Occupancy grid in the ROS `nav_msgs/OccupancyGrid` convention.

use serde::{Deserialize, Serialize};

/// Occupancy value of an unknown cell, as in `nav_msgs/OccupancyGrid`.
pub const UNKNOWN: i8 = -1;
/// Occupancy value of a free cell.
pub const FREE: i8 = 0;
/// Occupancy value of an occupied cell.
pub const OCCUPIED: i8 = 100;

/// What a cell means to a planner; intermediate occupancies count as unknown so that nothing
/// uncertain is ever treated as drivable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Cell {
    /// Known to be empty.
    Free,
    /// Known to hold an obstacle.
    Occupied,
    /// Never observed, off the floor, or of uncertain occupancy.
    Unknown,
}

impl Cell {
    /// Classifies a `nav_msgs` occupancy value (-1, 0..=100).
    pub fn from_value(v: i8) -> Cell {
        match v {
            FREE => Cell::Free,
            v if v >= OCCUPIED => Cell::Occupied,
            _ => Cell::Unknown,
        }
    }
}

/// World pose of the grid's lower-left corner, as in map_server's `origin: [x, y, yaw]`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Default)]
pub struct Origin {
    /// World x of the lower-left corner of cell (0, 0), metres.
    pub x: f64,
    /// World y of the lower-left corner of cell (0, 0), metres.
    pub y: f64,
    /// Rotation of the grid about z, radians (almost always 0; kept for round trips).
    pub yaw: f64,
}

/// Grid geometry without the cells, so that regions and pixel annotations can be placed on a
/// map without holding its data.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GridGeometry {
    /// Number of columns.
    pub width: usize,
    /// Number of rows.
    pub height: usize,
    /// Side of a cell in metres.
    pub resolution: f64,
    /// World pose of the lower-left corner.
    pub origin: Origin,
}

impl GridGeometry {
    /// World coordinates of a cell centre; column `cx` grows with x, row `cy` grows with y
    /// (row 0 is the bottom row, as in ROS, not the top row of the image).
    pub fn cell_to_world(&self, cx: usize, cy: usize) -> (f64, f64) {
        let lx = (cx as f64 + 0.5) * self.resolution;
        let ly = (cy as f64 + 0.5) * self.resolution;
        let (s, c) = self.origin.yaw.sin_cos();
        (
            self.origin.x + c * lx - s * ly,
            self.origin.y + s * lx + c * ly,
        )
    }

    /// The cell that contains a world point, or `None` off the grid.
    pub fn world_to_cell(&self, x: f64, y: f64) -> Option<(usize, usize)> {
        let (fx, fy) = self.world_to_cell_f(x, y);
        if fx < 0.0 || fy < 0.0 {
            return None;
        }
        let (cx, cy) = (fx.floor() as usize, fy.floor() as usize);
        (cx < self.width && cy < self.height).then_some((cx, cy))
    }

    /// Continuous cell coordinates of a world point (cell (i, j) spans [i, i+1) x [j, j+1)).
    pub fn world_to_cell_f(&self, x: f64, y: f64) -> (f64, f64) {
        let (dx, dy) = (x - self.origin.x, y - self.origin.y);
        let (s, c) = self.origin.yaw.sin_cos();
        (
            (c * dx + s * dy) / self.resolution,
            (-s * dx + c * dy) / self.resolution,
        )
    }

    /// Number of cells.
    pub fn len(&self) -> usize {
        self.width * self.height
    }

    /// True for a grid with no cells.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Row-major index of a cell (row 0 = bottom).
    #[inline]
    pub fn index(&self, cx: usize, cy: usize) -> usize {
        cy * self.width + cx
    }

    /// Size of the grid in metres (width, height).
    pub fn extent(&self) -> (f64, f64) {
        (
            self.width as f64 * self.resolution,
            self.height as f64 * self.resolution,
        )
    }
}

/// A 2D occupancy grid: the metric map M_occ the waypoint map is built on.
#[derive(Clone, Debug, PartialEq)]
pub struct OccupancyGrid {
    /// Size, resolution and placement.
    pub geometry: GridGeometry,
    /// Occupancy per cell, row-major from the bottom row: -1 unknown, 0 free, 100 occupied,
    /// values in between only from map_server's `scale` mode.
    pub data: Vec<i8>,
}

impl OccupancyGrid {
    /// An all-unknown grid of the given size.
    pub fn new(width: usize, height: usize, resolution: f64, origin: Origin) -> OccupancyGrid {
        OccupancyGrid {
            geometry: GridGeometry {
                width,
                height,
                resolution,
                origin,
            },
            data: vec![UNKNOWN; width * height],
        }
    }

    /// Number of columns.
    pub fn width(&self) -> usize {
        self.geometry.width
    }

    /// Number of rows.
    pub fn height(&self) -> usize {
        self.geometry.height
    }

    /// Side of a cell in metres.
    pub fn resolution(&self) -> f64 {
        self.geometry.resolution
    }

    /// Raw occupancy value of a cell.
    #[inline]
    pub fn value(&self, cx: usize, cy: usize) -> i8 {
        self.data[self.geometry.index(cx, cy)]
    }

    /// Sets the raw occupancy value of a cell.
    #[inline]
    pub fn set(&mut self, cx: usize, cy: usize, v: i8) {
        let i = self.geometry.index(cx, cy);
        self.data[i] = v;
    }

    /// Class of a cell.
    #[inline]
    pub fn cell(&self, cx: usize, cy: usize) -> Cell {
        Cell::from_value(self.value(cx, cy))
    }

    /// True if the cell is known free.
    #[inline]
    pub fn is_free(&self, cx: usize, cy: usize) -> bool {
        self.value(cx, cy) == FREE
    }

    /// Counts of (free, occupied, unknown) cells.
    pub fn counts(&self) -> (usize, usize, usize) {
        let mut c = (0, 0, 0);
        for &v in &self.data {
            match Cell::from_value(v) {
                Cell::Free => c.0 += 1,
                Cell::Occupied => c.1 += 1,
                Cell::Unknown => c.2 += 1,
            }
        }
        c
    }

    /// Mask of cells that block motion and sight: occupied or unknown (row-major, bottom first).
    pub fn obstacle_mask(&self) -> Vec<bool> {
        self.data.iter().map(|&v| v != FREE).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn world_cell_round_trip() {
        let g = GridGeometry {
            width: 10,
            height: 20,
            resolution: 0.5,
            origin: Origin {
                x: -2.0,
                y: 3.0,
                yaw: 0.0,
            },
        };
        assert_eq!(g.world_to_cell(-2.0, 3.0), Some((0, 0)));
        assert_eq!(g.world_to_cell(-2.01, 3.0), None);
        assert_eq!(g.world_to_cell(2.99, 12.99), Some((9, 19)));
        assert_eq!(g.world_to_cell(3.0, 5.0), None);
        let (x, y) = g.cell_to_world(3, 7);
        assert_eq!((x, y), (-0.25, 6.75));
        assert_eq!(g.world_to_cell(x, y), Some((3, 7)));
    }

    #[test]
    fn rotated_origin_round_trip() {
        let g = GridGeometry {
            width: 10,
            height: 10,
            resolution: 0.1,
            origin: Origin {
                x: 1.0,
                y: 1.0,
                yaw: std::f64::consts::FRAC_PI_2,
            },
        };
        let (x, y) = g.cell_to_world(2, 5);
        assert!(
            (x - (1.0 - 0.55)).abs() < 1e-9 && (y - 1.25).abs() < 1e-9,
            "{x} {y}"
        );
        assert_eq!(g.world_to_cell(x, y), Some((2, 5)));
    }

    #[test]
    fn classes() {
        assert_eq!(Cell::from_value(-1), Cell::Unknown);
        assert_eq!(Cell::from_value(0), Cell::Free);
        assert_eq!(Cell::from_value(50), Cell::Unknown);
        assert_eq!(Cell::from_value(100), Cell::Occupied);
    }
}
