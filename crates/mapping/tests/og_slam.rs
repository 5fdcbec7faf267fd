//! OG-SLAM on a synthetic floor: a corridor with side rooms and boxes, driven with noisy
//! odometry. Scan matching must keep the pose error far below dead reckoning's, and the map's
//! free space must match the truth.

use mllm_search_map::{OccupancyGrid, Origin};
use mllm_search_mapping::lidar::{LidarConfig, scan};
use mllm_search_mapping::og_slam::{
    OdometryNoise, OgSlam, SlamConfig, compose, free_iou, noisy_motion, relative,
};
use mllm_search_mapping::scene::Scene;
use mllm_search_sim::robot::Pose;
use rand::SeedableRng;
use rand::rngs::ChaCha8Rng;

/// 20 m x 8 m: outer walls, a wall along y = 4 with doors, pillars in the corridor.
fn floor() -> OccupancyGrid {
    let (w, h) = (400, 160);
    let mut g = OccupancyGrid::new(
        w,
        h,
        0.05,
        Origin {
            x: 0.0,
            y: 0.0,
            yaw: 0.0,
        },
    );
    for cy in 0..h {
        for cx in 0..w {
            g.set(cx, cy, 0);
        }
    }
    for i in 0..w {
        g.set(i, 0, 100);
        g.set(i, h - 1, 100);
        // The inner wall with three 1 m doors.
        let door = [(60, 80), (180, 200), (300, 320)]
            .iter()
            .any(|&(a, b)| i >= a && i < b);
        if !door {
            g.set(i, 80, 100);
        }
    }
    for i in 0..h {
        g.set(0, i, 100);
        g.set(w - 1, i, 100);
    }
    // Pillars and room walls for structure along the corridor.
    for (x0, y0) in [(100, 30), (220, 40), (340, 25), (140, 120), (260, 110)] {
        for cx in x0..x0 + 8 {
            for cy in y0..y0 + 8 {
                g.set(cx, cy, 100);
            }
        }
    }
    for cy in 80..h {
        for cx in [130usize, 250] {
            g.set(cx, cy, 100);
        }
    }
    g
}

#[test]
fn scan_matching_beats_dead_reckoning_and_the_map_matches() {
    let truth = floor();
    let scene = Scene::new(&truth, &[]);
    let lidar = LidarConfig::default();
    let noise = OdometryNoise::default();
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    // Along the corridor and back through the rooms.
    let stops = [
        (1.0, 2.0),
        (19.0, 2.0),
        (15.5, 2.0),
        (15.5, 6.0),
        (4.0, 6.0),
        (3.5, 2.0),
    ];
    let mut pose = Pose {
        x: stops[0].0,
        y: stops[0].1,
        theta: 0.0,
    };
    let mut slam = OgSlam::new(truth.geometry, pose, SlamConfig::default());
    let mut dead = pose;
    let mut last = pose;
    let (mut slam_err, mut dead_err, mut n) = (0.0f64, 0.0f64, 0);
    let step =
        |p: Pose, slam: &mut OgSlam, dead: &mut Pose, last: &mut Pose, rng: &mut ChaCha8Rng| {
            let s = scan(&scene, p, &[], &lidar, rng);
            let odo = noisy_motion(relative(*last, p), &noise, rng);
            *dead = compose(*dead, odo);
            slam.update(odo, &s);
            *last = p;
            (
                (slam.pose.x - p.x).hypot(slam.pose.y - p.y),
                (dead.x - p.x).hypot(dead.y - p.y),
            )
        };
    step(pose, &mut slam, &mut dead, &mut last, &mut rng);
    for w in stops.windows(2) {
        let (to_x, to_y) = w[1];
        let heading = (to_y - pose.y).atan2(to_x - pose.x);
        let turn = mllm_search_mapping::og_slam::wrap(heading - pose.theta);
        for _ in 0..6 {
            pose.theta = mllm_search_mapping::og_slam::wrap(pose.theta + turn / 6.0);
            step(pose, &mut slam, &mut dead, &mut last, &mut rng);
        }
        let d = (to_x - pose.x).hypot(to_y - pose.y);
        let k = (d / 0.25).ceil() as usize;
        for _ in 0..k {
            pose = compose(pose, (d / k as f64, 0.0, 0.0));
            let (e, de) = step(pose, &mut slam, &mut dead, &mut last, &mut rng);
            slam_err = slam_err.max(e);
            dead_err = dead_err.max(de);
            n += 1;
        }
    }
    let map = slam.to_grid();
    let iou = free_iou(&map, &truth, None);
    eprintln!(
        "OG-SLAM synthetic: {n} scans, max pose error {slam_err:.3} m (dead reckoning {dead_err:.3} m), free IoU {iou:.3}"
    );
    assert!(slam_err < 0.15, "scan matching drifted {slam_err:.3} m");
    assert!(
        dead_err > 2.0 * slam_err,
        "dead reckoning {dead_err:.3} vs {slam_err:.3}"
    );
    assert!(iou > 0.9, "free-space IoU {iou:.3}");
}
