//! Simple polygons in map metres: containment, area, and scan-line rasterisation.

use serde::{Deserialize, Serialize};

use crate::grid::GridGeometry;

/// A simple polygon (no holes), vertices in order, in map metres; the last vertex connects back
/// to the first.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Polygon {
    /// Vertices `[x, y]`.
    pub points: Vec<[f64; 2]>,
}

impl Polygon {
    /// Wraps a vertex list.
    pub fn new(points: Vec<[f64; 2]>) -> Polygon {
        Polygon { points }
    }

    /// Axis-aligned rectangle from two corners.
    pub fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Polygon {
        Polygon::new(vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]])
    }

    /// Rectangle of `length` x `width` centred at (x, y), rotated by `yaw` radians.
    pub fn oriented_rect(x: f64, y: f64, yaw: f64, length: f64, width: f64) -> Polygon {
        let (s, c) = yaw.sin_cos();
        let (hl, hw) = (length / 2.0, width / 2.0);
        let pts = [[-hl, -hw], [hl, -hw], [hl, hw], [-hl, hw]]
            .iter()
            .map(|[u, v]| [x + c * u - s * v, y + s * u + c * v])
            .collect();
        Polygon::new(pts)
    }

    /// Even-odd point-in-polygon test (points on an edge may go either way).
    ///
    /// ```
    /// use mllm_search_map::polygon::Polygon;
    /// let square = Polygon::rect(0.0, 0.0, 2.0, 2.0);
    /// assert!(square.contains(1.0, 1.0));
    /// assert!(!square.contains(3.0, 1.0));
    /// ```
    pub fn contains(&self, x: f64, y: f64) -> bool {
        let p = &self.points;
        let mut inside = false;
        let mut j = p.len().wrapping_sub(1);
        for i in 0..p.len() {
            let ([xi, yi], [xj, yj]) = (p[i], p[j]);
            if (yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi {
                inside = !inside;
            }
            j = i;
        }
        inside
    }

    /// Signed area by the shoelace formula (positive when counter-clockwise).
    pub fn signed_area(&self) -> f64 {
        let p = &self.points;
        let n = p.len();
        (0..n)
            .map(|i| p[i][0] * p[(i + 1) % n][1] - p[(i + 1) % n][0] * p[i][1])
            .sum::<f64>()
            / 2.0
    }

    /// Absolute area in square metres.
    pub fn area(&self) -> f64 {
        self.signed_area().abs()
    }

    /// Area centroid (falls back to the vertex mean for degenerate polygons).
    pub fn centroid(&self) -> [f64; 2] {
        let p = &self.points;
        let n = p.len();
        let a = self.signed_area();
        if a.abs() < 1e-12 {
            let (sx, sy) = p
                .iter()
                .fold((0.0, 0.0), |(sx, sy), q| (sx + q[0], sy + q[1]));
            return [sx / n as f64, sy / n as f64];
        }
        let (mut cx, mut cy) = (0.0, 0.0);
        for i in 0..n {
            let (q0, q1) = (p[i], p[(i + 1) % n]);
            let cross = q0[0] * q1[1] - q1[0] * q0[1];
            cx += (q0[0] + q1[0]) * cross;
            cy += (q0[1] + q1[1]) * cross;
        }
        [cx / (6.0 * a), cy / (6.0 * a)]
    }

    /// Bounding box `[xmin, ymin, xmax, ymax]`.
    pub fn bbox(&self) -> [f64; 4] {
        self.points.iter().fold(
            [
                f64::INFINITY,
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::NEG_INFINITY,
            ],
            |b, q| {
                [
                    b[0].min(q[0]),
                    b[1].min(q[1]),
                    b[2].max(q[0]),
                    b[3].max(q[1]),
                ]
            },
        )
    }

    /// Calls `f(cx, cy)` for every grid cell whose centre is inside the polygon, row by row
    /// (scan-line fill, so the cost is the number of rows plus the number of cells filled).
    ///
    /// ```
    /// use mllm_search_map::grid::{GridGeometry, Origin};
    /// use mllm_search_map::polygon::Polygon;
    /// let g = GridGeometry { width: 10, height: 10, resolution: 1.0, origin: Origin::default() };
    /// let mut n = 0;
    /// Polygon::rect(2.0, 2.0, 5.0, 4.0).for_each_cell(&g, |_, _| n += 1);
    /// assert_eq!(n, 6); // 3 x 2 cell centres
    /// ```
    pub fn for_each_cell(&self, g: &GridGeometry, mut f: impl FnMut(usize, usize)) {
        let n = self.points.len();
        if n < 3 || g.is_empty() {
            return;
        }
        // Work in continuous cell coordinates so rotated origins are handled too.
        let pts: Vec<(f64, f64)> = self
            .points
            .iter()
            .map(|p| g.world_to_cell_f(p[0], p[1]))
            .collect();
        let ymin = pts.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
        let ymax = pts.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
        let row0 = (ymin - 0.5).ceil().max(0.0) as usize;
        let row1 = ((ymax - 0.5).floor()).min(g.height as f64 - 1.0);
        if row1 < 0.0 {
            return;
        }
        let mut xs: Vec<f64> = Vec::new();
        for row in row0..=row1 as usize {
            let yc = row as f64 + 0.5;
            xs.clear();
            let mut j = n - 1;
            for i in 0..n {
                let ((xi, yi), (xj, yj)) = (pts[i], pts[j]);
                if (yi > yc) != (yj > yc) {
                    xs.push(xi + (yc - yi) * (xj - xi) / (yj - yi));
                }
                j = i;
            }
            xs.sort_by(|a, b| a.total_cmp(b));
            for pair in xs.chunks_exact(2) {
                let c0 = (pair[0] - 0.5).ceil().max(0.0);
                let c1 = (pair[1] - 0.5).floor().min(g.width as f64 - 1.0);
                if c1 < c0 {
                    continue;
                }
                for col in c0 as usize..=c1 as usize {
                    f(col, row);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::Origin;

    #[test]
    fn area_and_centroid() {
        let p = Polygon::rect(0.0, 0.0, 4.0, 2.0);
        assert_eq!(p.area(), 8.0);
        assert_eq!(p.centroid(), [2.0, 1.0]);
        let l = Polygon::new(vec![
            [0.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [1.0, 1.0],
            [1.0, 2.0],
            [0.0, 2.0],
        ]);
        assert_eq!(l.area(), 3.0);
    }

    #[test]
    fn scanline_agrees_with_contains() {
        let g = GridGeometry {
            width: 40,
            height: 30,
            resolution: 0.25,
            origin: Origin {
                x: -1.0,
                y: -2.0,
                yaw: 0.0,
            },
        };
        let p = Polygon::new(vec![
            [0.1, -1.3],
            [6.2, 0.4],
            [3.3, 4.9],
            [1.7, 1.1],
            [-0.6, 3.8],
        ]);
        let mut filled = vec![false; g.len()];
        p.for_each_cell(&g, |x, y| filled[g.index(x, y)] = true);
        for y in 0..g.height {
            for x in 0..g.width {
                let (wx, wy) = g.cell_to_world(x, y);
                assert_eq!(filled[g.index(x, y)], p.contains(wx, wy), "cell {x},{y}");
            }
        }
    }

    #[test]
    fn oriented_rect_area() {
        let r = Polygon::oriented_rect(1.0, 1.0, 0.7, 2.0, 0.5);
        assert!((r.area() - 1.0).abs() < 1e-12);
        assert!(r.contains(1.0, 1.0));
    }
}
