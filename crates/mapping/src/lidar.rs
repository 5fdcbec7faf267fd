//! A simulated 2D lidar: beams in a horizontal plane at [`LIDAR_HEIGHT`], returning the range
//! to the first solid thing at least that tall (walls, blocking furniture, people), with
//! Gaussian range noise and dropouts.

use mllm_search_sim::robot::Pose;
use rand::RngExt;
use rand::rngs::ChaCha8Rng;

use crate::scene::{Scene, cast};

/// Height of the scan plane above the floor, metres.
pub const LIDAR_HEIGHT: f64 = 0.3;

/// Lidar settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LidarConfig {
    /// Beams per scan, evenly over the field of view.
    pub beams: usize,
    /// Field of view, radians (centred on the heading).
    pub fov: f64,
    /// Longest range, metres.
    pub max_range: f64,
    /// Range noise standard deviation, metres.
    pub range_sd: f64,
    /// Probability that a beam returns nothing.
    pub dropout: f64,
}

impl Default for LidarConfig {
    /// A 360-beam, 360 degree, 12 m lidar with 2 cm noise and 1% dropouts (a typical
    /// RPLidar-class sensor on a Jackal-size robot).
    fn default() -> LidarConfig {
        LidarConfig {
            beams: 360,
            fov: std::f64::consts::TAU,
            max_range: 12.0,
            range_sd: 0.02,
            dropout: 0.01,
        }
    }
}

/// One scan.
#[derive(Clone, Debug, PartialEq)]
pub struct Scan {
    /// Beam angles relative to the heading, radians.
    pub angles: Vec<f64>,
    /// Ranges, metres; `None` where the beam returned nothing.
    pub ranges: Vec<Option<f64>>,
    /// The sensor's longest range.
    pub max_range: f64,
}

fn gauss(rng: &mut ChaCha8Rng) -> f64 {
    // Box-Muller.
    let u: f64 = rng.random::<f64>().max(1e-12);
    let v: f64 = rng.random();
    (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}

/// A scan from `pose` (true pose; noise is added to the ranges) with people at `people`.
///
/// ```
/// use mllm_search_map::{OccupancyGrid, Origin};
/// use mllm_search_mapping::{lidar::{LidarConfig, scan}, scene::Scene};
/// use mllm_search_sim::robot::Pose;
/// use rand::SeedableRng;
/// // A 4 m x 4 m room with walls on its border.
/// let mut grid = OccupancyGrid::new(80, 80, 0.05, Origin { x: 0.0, y: 0.0, yaw: 0.0 });
/// for i in 0..80 { for (x, y) in [(i, 0), (i, 79), (0, i), (79, i)] { grid.set(x, y, 100); } }
/// let scene = Scene::new(&grid, &[]);
/// let cfg = LidarConfig { range_sd: 0.0, dropout: 0.0, ..LidarConfig::default() };
/// let mut rng = rand::rngs::ChaCha8Rng::seed_from_u64(1);
/// let s = scan(&scene, Pose { x: 2.0, y: 2.0, theta: 0.0 }, &[], &cfg, &mut rng);
/// let ahead = s.ranges[s.angles.iter().position(|a| a.abs() < 1e-9).unwrap()].unwrap();
/// assert!((ahead - 1.95).abs() < 0.05, "{ahead}");
/// ```
pub fn scan(
    scene: &Scene,
    pose: Pose,
    people: &[(f64, f64)],
    cfg: &LidarConfig,
    rng: &mut ChaCha8Rng,
) -> Scan {
    let n = cfg.beams.max(1);
    let full = (cfg.fov - std::f64::consts::TAU).abs() < 1e-9;
    let step = if full {
        cfg.fov / n as f64
    } else {
        cfg.fov / (n.max(2) - 1) as f64
    };
    let start = if full {
        -std::f64::consts::PI
    } else {
        -cfg.fov / 2.0
    };
    let mut angles = Vec::with_capacity(n);
    let mut ranges = Vec::with_capacity(n);
    for k in 0..n {
        let a = start + step * k as f64;
        // The beam at exactly the heading is at index n/2 for a full circle; keep 0 exact.
        let a = if a.abs() < 1e-12 { 0.0 } else { a };
        angles.push(a);
        let hit = cast(scene, pose.x, pose.y, pose.theta + a, cfg.max_range, people)
            .into_iter()
            .find(|h| h.occupant.solid && h.occupant.top >= LIDAR_HEIGHT);
        let r = match hit {
            Some(h) if rng.random::<f64>() >= cfg.dropout => {
                Some((h.distance + cfg.range_sd * gauss(rng)).max(0.0))
            }
            _ => None,
        };
        ranges.push(r);
    }
    Scan {
        angles,
        ranges,
        max_range: cfg.max_range,
    }
}

/// A standard normal sample (shared with the odometry model).
pub(crate) fn normal(rng: &mut ChaCha8Rng) -> f64 {
    gauss(rng)
}
