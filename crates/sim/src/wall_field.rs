//! Distance to the nearest wall and the direction away from it, on every cell of an occupancy
//! grid: what the social force model's wall repulsion needs, precomputed once per map.

use mllm_search_map::edt::distance_transform;
use mllm_search_map::grid::OccupancyGrid;

/// Clearance field of a map (occupied and unknown cells are walls).
pub struct WallField {
    width: usize,
    height: usize,
    resolution: f64,
    origin: (f64, f64),
    /// Distance to the nearest wall cell, metres.
    dist: Vec<f32>,
}

impl WallField {
    /// Builds the field of `grid` (exact EDT).
    pub fn new(grid: &OccupancyGrid) -> WallField {
        let g = grid.geometry;
        let d = distance_transform(&grid.obstacle_mask(), g.width, g.height);
        let res = g.resolution as f32;
        WallField {
            width: g.width,
            height: g.height,
            resolution: g.resolution,
            origin: (g.origin.x, g.origin.y),
            dist: d.into_iter().map(|c| c * res).collect(),
        }
    }

    fn sample(&self, cx: i64, cy: i64) -> f64 {
        if cx < 0 || cy < 0 || cx >= self.width as i64 || cy >= self.height as i64 {
            return 0.0;
        }
        self.dist[cy as usize * self.width + cx as usize] as f64
    }

    /// Distance to the nearest wall at a world point (bilinear between cell centres), metres.
    pub fn distance(&self, x: f64, y: f64) -> f64 {
        let fx = (x - self.origin.0) / self.resolution - 0.5;
        let fy = (y - self.origin.1) / self.resolution - 0.5;
        let (x0, y0) = (fx.floor(), fy.floor());
        let (tx, ty) = (fx - x0, fy - y0);
        let (x0, y0) = (x0 as i64, y0 as i64);
        let a = self.sample(x0, y0) * (1.0 - tx) + self.sample(x0 + 1, y0) * tx;
        let b = self.sample(x0, y0 + 1) * (1.0 - tx) + self.sample(x0 + 1, y0 + 1) * tx;
        a * (1.0 - ty) + b * ty
    }

    /// Unit vector pointing away from the nearest wall (the distance gradient), or zero where
    /// the field is flat.
    pub fn away(&self, x: f64, y: f64) -> (f64, f64) {
        let h = self.resolution;
        let gx = self.distance(x + h, y) - self.distance(x - h, y);
        let gy = self.distance(x, y + h) - self.distance(x, y - h);
        let n = gx.hypot(gy);
        if n < 1e-9 {
            (0.0, 0.0)
        } else {
            (gx / n, gy / n)
        }
    }
}
