//! OG-SLAM: an occupancy grid from lidar scans and noisy odometry, by scan matching and
//! log-odds updates (the approach of Hector SLAM and of gmapping's per-particle maps, with one
//! hypothesis). Each scan's pose is the odometry prediction refined by a correlative search
//! (a window of shifts and turns scored against the map so far, then a finer window around the
//! best); the scan then updates the map along every beam: cells it passed through get more
//! likely free, its end cell more likely occupied.
//!
//! The map frame is anchored at the robot's known start pose, and its extent is given up front
//! (the building's bounds, or generous ones); nothing else of the true map is used.

use mllm_search_map::{GridGeometry, OccupancyGrid};
use mllm_search_sim::robot::Pose;
use rand::rngs::ChaCha8Rng;

use crate::lidar::{Scan, normal};

/// Mapping settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlamConfig {
    /// Log-odds added to a cell a beam ends in.
    pub l_occ: f32,
    /// Log-odds added to a cell a beam passes through.
    pub l_free: f32,
    /// Log-odds bound, so that the map can change its mind about a moved object.
    pub l_max: f32,
    /// Half-width of the coarse search window, metres and radians.
    pub search_xy: f64,
    /// Half-width of the coarse search window in heading, radians.
    pub search_theta: f64,
    /// Every how many beams the matcher uses (all are used for the map update).
    pub match_stride: usize,
}

impl Default for SlamConfig {
    /// Log-odds +0.85 / -0.4 (p = 0.7 / 0.4 per observation), bounded at +-6; a +-10 cm,
    /// +-4 degree window around the odometry prediction (several times the odometry error
    /// between two scans, small enough not to jump to a look-alike stretch of corridor),
    /// searched at three levels down to about 1 cm and 0.2 degrees; every 3rd beam for
    /// matching.
    fn default() -> SlamConfig {
        SlamConfig {
            l_occ: 0.85,
            l_free: -0.4,
            l_max: 6.0,
            search_xy: 0.1,
            search_theta: 4f64.to_radians(),
            match_stride: 3,
        }
    }
}

/// Odometry noise: standard deviations proportional to the motion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OdometryNoise {
    /// Metres of translation error per metre driven.
    pub per_m: f64,
    /// Radians of heading error per radian turned.
    pub per_rad: f64,
    /// Radians of heading error per metre driven.
    pub rad_per_m: f64,
}

impl Default for OdometryNoise {
    /// 5% of the distance, 5% of the turn, and 1 degree of drift per metre: wheel odometry on a
    /// smooth floor.
    fn default() -> OdometryNoise {
        OdometryNoise {
            per_m: 0.05,
            per_rad: 0.05,
            rad_per_m: 1f64.to_radians(),
        }
    }
}

/// The motion from `a` to `b` in `a`'s frame: (forward, left, turn).
pub fn relative(a: Pose, b: Pose) -> (f64, f64, f64) {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    let (c, s) = (a.theta.cos(), a.theta.sin());
    (c * dx + s * dy, -s * dx + c * dy, wrap(b.theta - a.theta))
}

/// `a` moved by (forward, left, turn) in its own frame.
pub fn compose(a: Pose, d: (f64, f64, f64)) -> Pose {
    let (c, s) = (a.theta.cos(), a.theta.sin());
    Pose {
        x: a.x + c * d.0 - s * d.1,
        y: a.y + s * d.0 + c * d.1,
        theta: wrap(a.theta + d.2),
    }
}

/// An angle in (-pi, pi].
pub fn wrap(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    let mut r = a % t;
    if r <= -std::f64::consts::PI {
        r += t;
    } else if r > std::f64::consts::PI {
        r -= t;
    }
    r
}

/// A motion as wheel odometry reports it: the true motion with noise.
pub fn noisy_motion(
    d: (f64, f64, f64),
    noise: &OdometryNoise,
    rng: &mut ChaCha8Rng,
) -> (f64, f64, f64) {
    let dist = d.0.hypot(d.1);
    (
        d.0 + noise.per_m * dist * normal(rng),
        d.1 + noise.per_m * dist * normal(rng),
        d.2 + (noise.per_rad * d.2.abs() + noise.rad_per_m * dist) * normal(rng),
    )
}

/// Weight of the prior, in beams of perfect fit per unit of squared normalised correction.
const PRIOR_WEIGHT: f64 = 0.5;
/// Spread of the prior on a scan-matching correction, metres.
const PRIOR_XY: f64 = 0.05;
/// Spread of the prior on a heading correction, radians.
const PRIOR_THETA: f64 = 0.02;

/// The map being built and the robot's estimated pose in it.
#[derive(Clone, Debug)]
pub struct OgSlam {
    /// Cell geometry of the map.
    pub geometry: GridGeometry,
    /// Log-odds of occupancy per cell (0 = unknown).
    pub log_odds: Vec<f32>,
    /// The current pose estimate.
    pub pose: Pose,
    /// Every scan's estimated pose, in order.
    pub trajectory: Vec<Pose>,
    cfg: SlamConfig,
    field: Field,
    field_at: Pose,
    since_field: usize,
}

/// Scans between refreshes of the likelihood field.
const FIELD_EVERY: usize = 5;

/// The likelihood field in a window of the map.
#[derive(Clone, Debug, Default)]
struct Field {
    x0: usize,
    y0: usize,
    w: usize,
    h: usize,
    values: Vec<f32>,
}

/// Reach of the likelihood field (and of the beams the matcher uses), metres.
pub const FIELD_RADIUS_M: f64 = 14.0;

impl OgSlam {
    /// An empty map of `geometry` with the robot at `start`.
    pub fn new(geometry: GridGeometry, start: Pose, cfg: SlamConfig) -> OgSlam {
        OgSlam {
            geometry,
            log_odds: vec![0.0; geometry.len()],
            pose: start,
            trajectory: Vec::new(),
            cfg,
            field: Field::default(),
            field_at: start,
            since_field: 0,
        }
    }

    fn cell(&self, x: f64, y: f64) -> Option<usize> {
        self.geometry
            .world_to_cell(x, y)
            .map(|(cx, cy)| self.geometry.index(cx, cy))
    }

    /// Recomputes the match field around `pose` (within [`FIELD_RADIUS_M`]) from the map so
    /// far, so that scoring a beam is one lookup.
    fn refresh_field(&mut self, pose: Pose) {
        let g = self.geometry;
        let r = (FIELD_RADIUS_M / g.resolution).ceil() as i64;
        let (fx, fy) = g.world_to_cell_f(pose.x, pose.y);
        let (cx, cy) = (fx.floor() as i64, fy.floor() as i64);
        let x0 = (cx - r).max(0) as usize;
        let y0 = (cy - r).max(0) as usize;
        let x1 = ((cx + r) as usize).min(g.width.saturating_sub(1));
        let y1 = ((cy + r) as usize).min(g.height.saturating_sub(1));
        if x1 < x0 || y1 < y0 {
            return;
        }
        let (w, h) = (x1 - x0 + 1, y1 - y0 + 1);
        let mut mask = vec![false; w * h];
        let mut any = false;
        for y in 0..h {
            for x in 0..w {
                let occ = self.log_odds[g.index(x0 + x, y0 + y)] > 0.0;
                mask[y * w + x] = occ;
                any |= occ;
            }
        }
        // 1 on an occupied cell, 0.5 next to one: a basin a cell and a half wide, enough for
        // the coarse level, sharp enough for the fine one.
        let mut field = vec![0.0f32; w * h];
        if any {
            for y in 0..h {
                for x in 0..w {
                    if !mask[y * w + x] {
                        continue;
                    }
                    for ny in y.saturating_sub(1)..=(y + 1).min(h - 1) {
                        for nx in x.saturating_sub(1)..=(x + 1).min(w - 1) {
                            let v = &mut field[ny * w + nx];
                            *v = v.max(0.5);
                        }
                    }
                }
            }
            for (v, &m) in field.iter_mut().zip(&mask) {
                if m {
                    *v = 1.0;
                }
            }
        }
        self.field = Field {
            x0,
            y0,
            w,
            h,
            values: field,
        };
    }

    /// How well a scan taken at `pose` fits the map: beam end points on occupied cells score 1,
    /// next to one 0.5.
    fn score(&self, pose: Pose, scan: &Scan) -> f64 {
        let g = &self.geometry;
        let f = &self.field;
        let mut s = 0.0f64;
        for k in (0..scan.ranges.len()).step_by(self.cfg.match_stride.max(1)) {
            let Some(r) = scan.ranges[k] else { continue };
            let a = pose.theta + scan.angles[k];
            let (x, y) = (pose.x + r * a.cos(), pose.y + r * a.sin());
            let (fx, fy) = g.world_to_cell_f(x, y);
            let (cx, cy) = (
                fx.floor() as i64 - f.x0 as i64,
                fy.floor() as i64 - f.y0 as i64,
            );
            if cx >= 0 && cy >= 0 && (cx as usize) < f.w && (cy as usize) < f.h {
                s += f.values[cy as usize * f.w + cx as usize] as f64;
            }
        }
        s
    }

    /// The best pose in a window around `guess`: `steps` per side in x, y and heading.
    fn search(
        &self,
        guess: Pose,
        scan: &Scan,
        half_xy: f64,
        half_t: f64,
        steps: i64,
    ) -> (Pose, f64) {
        let mut best = (guess, f64::NEG_INFINITY, f64::INFINITY);
        for it in -steps..=steps {
            for ix in -steps..=steps {
                for iy in -steps..=steps {
                    let (dx, dy, dt) = (
                        half_xy * ix as f64 / steps as f64,
                        half_xy * iy as f64 / steps as f64,
                        half_t * it as f64 / steps as f64,
                    );
                    let p = Pose {
                        x: guess.x + dx,
                        y: guess.y + dy,
                        theta: wrap(guess.theta + dt),
                    };
                    // The fit, less a Gaussian prior on the correction to the odometry (so an
                    // ambiguous scan keeps the odometry's guess).
                    let prior = PRIOR_WEIGHT
                        * ((dx * dx + dy * dy) / (PRIOR_XY * PRIOR_XY)
                            + (dt * dt) / (PRIOR_THETA * PRIOR_THETA));
                    let s = self.score(p, scan) - prior;
                    // Ties go to the smaller correction.
                    let size = dx.hypot(dy) + dt.abs();
                    if s > best.1 + 1e-9 || ((s - best.1).abs() <= 1e-9 && size < best.2) {
                        best = (p, s, size);
                    }
                }
            }
        }
        (best.0, best.1)
    }

    /// One step: predict with the odometry motion (forward, left, turn), match the scan, update
    /// the map. The first scan only updates the map.
    pub fn update(&mut self, odometry: (f64, f64, f64), scan: &Scan) {
        let guess = compose(self.pose, odometry);
        let pose = if self.trajectory.is_empty() {
            self.pose
        } else {
            // The field changes slowly: refresh it every few scans or after a move.
            let moved = (guess.x - self.field_at.x).hypot(guess.y - self.field_at.y);
            if self.field.values.is_empty() || self.since_field >= FIELD_EVERY || moved > 1.0 {
                self.refresh_field(guess);
                self.field_at = guess;
                self.since_field = 0;
            }
            self.since_field += 1;
            // Three levels, each a third the size of the one before, around the best so far.
            let mut best = guess;
            let (mut hx, mut ht) = (self.cfg.search_xy, self.cfg.search_theta);
            for _ in 0..3 {
                best = self.search(best, scan, hx, ht, 3).0;
                hx /= 3.0;
                ht /= 3.0;
            }
            best
        };
        self.pose = pose;
        self.trajectory.push(pose);
        self.integrate(pose, scan);
    }

    /// Localises a scan in the finished map without changing it (scan-to-map matching around
    /// `guess`, a window three times the mapping one): poses consistent with the final map,
    /// the way a robot localises (AMCL) in the map it built.
    pub fn localise(&mut self, guess: Pose, scan: &Scan) -> Pose {
        self.refresh_field(guess);
        self.field_at = guess;
        self.since_field = 0;
        let mut best = guess;
        let (mut hx, mut ht) = (3.0 * self.cfg.search_xy, 3.0 * self.cfg.search_theta);
        for _ in 0..4 {
            best = self.search(best, scan, hx, ht, 3).0;
            hx /= 3.0;
            ht /= 3.0;
        }
        best
    }

    /// The log-odds update of every beam of `scan` taken at `pose`.
    pub fn integrate(&mut self, pose: Pose, scan: &Scan) {
        let g = self.geometry;
        let Some((x0, y0)) = g.world_to_cell(pose.x, pose.y) else {
            return;
        };
        let (lo, lf, lm) = (self.cfg.l_occ, self.cfg.l_free, self.cfg.l_max);
        for (k, r) in scan.ranges.iter().enumerate() {
            let a = pose.theta + scan.angles[k];
            let reach = r.unwrap_or(scan.max_range).min(scan.max_range);
            let (ex, ey) = (pose.x + reach * a.cos(), pose.y + reach * a.sin());
            let (fx, fy) = g.world_to_cell_f(ex, ey);
            let end = (fx.floor() as i64, fy.floor() as i64);
            let mut cells = Vec::new();
            mllm_search_map::bresenham::line((x0 as i64, y0 as i64), end, |cx, cy| {
                if cx >= 0 && cy >= 0 && (cx as usize) < g.width && (cy as usize) < g.height {
                    cells.push(g.index(cx as usize, cy as usize));
                    true
                } else {
                    false
                }
            });
            let hit = r.is_some() && cells.last().is_some_and(|&c| Some(c) == self.cell(ex, ey));
            let n = cells.len();
            for (i, &c) in cells.iter().enumerate() {
                let v = &mut self.log_odds[c];
                if hit && i + 1 == n {
                    *v = (*v + lo).min(lm);
                } else {
                    *v = (*v + lf).max(-lm);
                }
            }
        }
    }

    /// The map as a ROS-style occupancy grid: occupied (100) above log-odds 0.5, free (0) below
    /// -0.5, unknown (-1) between.
    pub fn to_grid(&self) -> OccupancyGrid {
        let g = self.geometry;
        let mut grid = OccupancyGrid::new(g.width, g.height, g.resolution, g.origin);
        for cy in 0..g.height {
            for cx in 0..g.width {
                let l = self.log_odds[g.index(cx, cy)];
                let v = if l > 0.5 {
                    100
                } else if l < -0.5 {
                    0
                } else {
                    -1
                };
                grid.set(cx, cy, v);
            }
        }
        grid
    }
}

/// Intersection over union of the free cells of two grids of the same geometry, counting only
/// cells where `mask` is true (e.g. the reachable part of the building).
pub fn free_iou(a: &OccupancyGrid, b: &OccupancyGrid, mask: Option<&[bool]>) -> f64 {
    let g = a.geometry;
    let (mut inter, mut union) = (0usize, 0usize);
    for cy in 0..g.height {
        for cx in 0..g.width {
            if mask.is_some_and(|m| !m[g.index(cx, cy)]) {
                continue;
            }
            let (fa, fb) = (a.value(cx, cy) == 0, b.value(cx, cy) == 0);
            if fa && fb {
                inter += 1;
            }
            if fa || fb {
                union += 1;
            }
        }
    }
    if union == 0 {
        1.0
    } else {
        inter as f64 / union as f64
    }
}
