//! The mapping tour: before any search, the robot drives through the whole building once,
//! scanning with its lidar (OG-SLAM builds the occupancy grid from the scans and noisy
//! odometry) and looking around with its depth camera at the waypoints (S-SLAM builds the
//! semantic map, at the poses SLAM estimated). The route is a depth-first walk of the
//! building's waypoint graph, which an integrator would drive by hand or teleoperation; the
//! building is empty of people during the tour (mapping at night).

use std::time::Instant;

use mllm_search_map::floorplan::{EnvObject, Environment};
use mllm_search_map::tmg::{TmgParams, build_waypoint_graph};
use mllm_search_map::{GridGeometry, MapError, OccupancyGrid};
use mllm_search_mllm::Mllm;
use mllm_search_mllm::offline::OfflineReasoner;
use mllm_search_sim::robot::Pose;
use rand::SeedableRng;
use rand::rngs::ChaCha8Rng;
use serde::Serialize;

use crate::MappingError;
use crate::depth_camera::{CameraIntrinsics, DepthNoise, render, to_rgb};
use crate::lidar::{LidarConfig, Scan, scan};
use crate::object_eval::{ObjectScores, evaluate};
use crate::od_vlm::detect_objects;
use crate::og_slam::{
    OdometryNoise, OgSlam, SlamConfig, compose, free_iou, noisy_motion, relative, wrap,
};
use crate::scene::Scene;
use crate::segmentation::{GroundTruthSegmenter, GroundTruthView, Segmenter, labels_from_masks};
use crate::semantic_map::{MIN_INSTANCE_CELLS, ObjectInstance, SemanticMap};

/// Tour settings.
#[derive(Clone, Debug)]
pub struct SurveyConfig {
    /// The lidar.
    pub lidar: LidarConfig,
    /// The mapper.
    pub slam: SlamConfig,
    /// Wheel odometry noise.
    pub odometry: OdometryNoise,
    /// A scan every this many metres driven.
    pub scan_every_m: f64,
    /// A scan every this many radians turned.
    pub scan_every_rad: f64,
    /// The depth camera.
    pub camera: CameraIntrinsics,
    /// Its noise.
    pub depth_noise: DepthNoise,
    /// Look around with the camera at every this many waypoints of the tour.
    pub look_every: usize,
    /// Camera frames per look-around.
    pub headings: usize,
    /// Map resolution, metres per cell.
    pub resolution: f64,
    /// Seed of all noise.
    pub seed: u64,
    /// Place camera frames at the true poses instead of SLAM's (a diagnostic: what the
    /// semantic map would be with perfect localisation).
    pub oracle_poses: bool,
}

impl Default for SurveyConfig {
    fn default() -> SurveyConfig {
        SurveyConfig {
            lidar: LidarConfig::default(),
            slam: SlamConfig::default(),
            odometry: OdometryNoise::default(),
            scan_every_m: 0.25,
            scan_every_rad: 15f64.to_radians(),
            camera: CameraIntrinsics::default(),
            depth_noise: DepthNoise::default(),
            look_every: 1,
            headings: 4,
            resolution: 0.05,
            seed: 0,
            oracle_poses: false,
        }
    }
}

/// What a tour measured.
#[derive(Clone, Debug, Serialize)]
pub struct SurveyFigures {
    /// Scans taken.
    pub scans: usize,
    /// Camera frames taken.
    pub frames: usize,
    /// Metres driven.
    pub driven_m: f64,
    /// Free-space IoU of the built map against the true one, over the reachable part.
    pub free_iou: f64,
    /// Mean and largest distance between the estimated and the true pose at the scans, metres.
    pub pose_error_mean_m: f64,
    /// Largest pose error, metres.
    pub pose_error_max_m: f64,
    /// Objects recovered, and their precision and recall against the true objects in view
    /// (same label, within [`MATCH_M`] of the object's centre, of its visible part, or of its
    /// group of touching same-label objects; see [`crate::object_eval`]).
    pub objects: ObjectScores,
    /// The same within [`MATCH_LOOSE_M`], the scale of the localisation error.
    pub objects_loose: ObjectScores,
    /// Labels the OD-VLM named, summed over frames.
    pub detections: usize,
    /// The OD-VLM.
    pub detector: String,
    /// The segmenter.
    pub segmenter: String,
    /// Wall-clock milliseconds of the whole tour.
    pub ms: f64,
}

/// Smallest object instance the tour keeps, cells (0.005 m^2 each): twice the semantic map's
/// default, since frames placed with SLAM's pose error leave small smeared fragments at the
/// edges of objects.
pub const SURVEY_MIN_CELLS: usize = 2 * MIN_INSTANCE_CELLS;

/// Centroid distance within which a recovered object matches a true one, metres.
pub const MATCH_M: f64 = 0.5;
/// A looser match distance, allowing for SLAM's pose error (tenths of a metre, up to a third of
/// a metre on the hospital tour), metres.
pub const MATCH_LOOSE_M: f64 = 1.0;

/// The result of a tour.
pub struct Survey {
    /// The occupancy grid built by OG-SLAM.
    pub grid: OccupancyGrid,
    /// The semantic map built by S-SLAM.
    pub semantic: SemanticMap,
    /// The recovered objects.
    pub instances: Vec<ObjectInstance>,
    /// The recovered objects as environment objects (for the waypoint map's O_r and O_w).
    pub objects: Vec<EnvObject>,
    /// True and estimated poses at each scan.
    pub trajectory: Vec<(Pose, Pose)>,
    /// The figures.
    pub figures: SurveyFigures,
}

/// Who labels the camera images: the OD-VLM names the objects in a frame, the segmenter cuts
/// them out (section IV-A-1).
pub struct Perception<'a> {
    /// The object-detection model (through the MLLM layer).
    pub detector: &'a dyn Mllm,
    /// The open-vocabulary segmenter.
    pub segmenter: &'a dyn Segmenter,
    /// Re-asks per detection.
    pub max_reasks: u32,
}

impl Perception<'static> {
    /// The embedded default: the offline reasoner as OD-VLM (it lists the labels the simulator
    /// knows are in view) and the ground-truth segmenter.
    pub fn offline() -> Perception<'static> {
        Perception {
            detector: &OfflineReasoner,
            segmenter: &GroundTruthSegmenter,
            max_reasks: 2,
        }
    }
}

/// Runs the tour through `env`, labelling camera frames with `perception`.
pub fn survey(
    env: &Environment,
    cfg: &SurveyConfig,
    perception: &Perception,
) -> Result<Survey, MappingError> {
    let t0 = Instant::now();
    let truth = env.rasterise(cfg.resolution);
    let graph = build_waypoint_graph(&truth, &env.regions, &TmgParams::default())?;
    let scene = Scene::new(&truth, &env.objects);
    let n = graph.waypoints.len();
    if n == 0 {
        return Err(MapError::Build("the building has no waypoints to tour".into()).into());
    }
    // Depth-first walk of the graph from waypoint 1, then shortest paths between consecutive
    // first visits, so every waypoint is passed.
    let adj = graph.adjacency();
    let mut order = Vec::new();
    let mut seen = vec![false; n];
    let mut stack = vec![0usize];
    while let Some(v) = stack.pop() {
        if seen[v] {
            continue;
        }
        seen[v] = true;
        order.push(v);
        let mut next: Vec<usize> = adj[v].iter().copied().filter(|&w| !seen[w]).collect();
        next.sort_by(|a, b| {
            let d = |w: usize| {
                (graph.waypoints[w].x - graph.waypoints[v].x)
                    .hypot(graph.waypoints[w].y - graph.waypoints[v].y)
            };
            d(*b).total_cmp(&d(*a))
        });
        stack.extend(next);
    }
    let pos = |w: usize| (graph.waypoints[w].x, graph.waypoints[w].y);
    let mut route: Vec<usize> = vec![order[0]];
    for w in order.iter().skip(1) {
        let from = *route.last().expect("non-empty");
        let path = pathfinding::prelude::dijkstra(
            &from,
            |&u| {
                adj[u]
                    .iter()
                    .map(|&v| {
                        let (a, b) = (pos(u), pos(v));
                        (v, ((a.0 - b.0).hypot(a.1 - b.1) * 1000.0) as u64)
                    })
                    .collect::<Vec<_>>()
            },
            |&u| u == *w,
        )
        .map(|(p, _)| p)
        .unwrap_or_else(|| vec![from, *w]);
        route.extend(path.into_iter().skip(1));
    }
    let start = pos(route[0]);
    let start_pose = Pose {
        x: start.0,
        y: start.1,
        theta: 0.0,
    };
    let mut drive = Drive {
        scene: &scene,
        cfg,
        truth: start_pose,
        last: start_pose,
        slam: OgSlam::new(truth.geometry, start_pose, cfg.slam),
        rng: ChaCha8Rng::seed_from_u64(cfg.seed),
        trajectory: Vec::new(),
        scans: 0,
    };
    let mut semantic = SemanticMap::new(truth.geometry, scene.labels.clone(), 0.1, 2.5);
    // The same frames without free-space clearing: what the camera saw at all, for scoring.
    let mut raw = semantic.clone();
    raw.clear_free_space = false;
    let mut looks: Vec<(crate::depth_camera::Frame, Scan, Pose)> = Vec::new();
    let (mut frames, mut driven) = (0usize, 0.0f64);
    drive.scan_here();
    for (k, w) in route.iter().enumerate().skip(1) {
        let target = pos(*w);
        // Turn toward the next waypoint, then drive to it, scanning on the way.
        let heading = (target.1 - drive.truth.y).atan2(target.0 - drive.truth.x);
        drive.turn(wrap(heading - drive.truth.theta));
        let dist = (target.0 - drive.truth.x).hypot(target.1 - drive.truth.y);
        drive.forward(dist);
        driven += dist;
        // Look around with the camera at first visits.
        let first_visit = route[..k].iter().all(|v| v != w);
        if first_visit && cfg.look_every > 0 && k % cfg.look_every == 0 {
            for _ in 0..cfg.headings.max(1) {
                let here = drive.truth;
                let frame = render(
                    &scene,
                    here,
                    &[],
                    &cfg.camera,
                    &cfg.depth_noise,
                    &mut drive.rng,
                );
                let s = scan(&scene, here, &[], &cfg.lidar, &mut drive.rng);
                looks.push((frame, s, drive.slam.pose));
                frames += 1;
                drive.turn(std::f64::consts::TAU / cfg.headings.max(1) as f64);
            }
        }
    }
    let Drive {
        mut slam,
        trajectory,
        scans,
        ..
    } = drive;
    // The semantic pass: each camera frame at its pose localised in the finished map (the
    // online estimate drifts while the map grows; the finished map is what the planners use).
    let vocabulary = scene.labels.clone();
    let index = |l: &str| vocabulary.iter().position(|v| v == l).map(|k| k as u16);
    let mut detections = 0usize;
    for (mut frame, s, online) in looks {
        frame.pose = if cfg.oracle_poses {
            frame.pose
        } else {
            slam.localise(online, &s)
        };
        // OD-VLM names the objects in the frame, the segmenter cuts them out; the frame's
        // label image is replaced by what they say.
        let mut in_view: Vec<String> = frame
            .labels
            .iter()
            .filter(|&&l| l != crate::scene::NONE)
            .map(|&l| vocabulary[l as usize].clone())
            .collect();
        in_view.sort();
        in_view.dedup();
        let rgb = to_rgb(&frame, &scene);
        let mut png = std::io::Cursor::new(Vec::new());
        rgb.write_to(&mut png, image::ImageFormat::Png)
            .map_err(|e| MapError::Build(format!("encoding a camera frame: {e}")))?;
        let found = detect_objects(
            perception.detector,
            png.get_ref(),
            &vocabulary,
            &in_view,
            perception.max_reasks,
        )?;
        detections += found.len();
        let truth_view = GroundTruthView {
            labels: &frame.labels,
            names: &vocabulary,
        };
        let masks = perception
            .segmenter
            .segment(&rgb, &found, Some(&truth_view))?;
        frame.labels = labels_from_masks(&masks, frame.width as u32, frame.height as u32, &index);
        semantic.integrate(&frame, &cfg.camera);
        raw.integrate(&frame, &cfg.camera);
    }
    let grid = slam.to_grid();
    // Reachable true free space: the free component the tour started in.
    let mask = reachable(&truth, start);
    let iou = free_iou(&grid, &truth, Some(&mask));
    let errors: Vec<f64> = trajectory
        .iter()
        .map(|(t, e)| (t.x - e.x).hypot(t.y - e.y))
        .collect();
    let instances = semantic.instances(SURVEY_MIN_CELLS);
    let scores = evaluate(&instances, &scene, &raw, MATCH_M);
    let loose = evaluate(&instances, &scene, &raw, MATCH_LOOSE_M);
    let objects = instances
        .iter()
        .map(|i| EnvObject {
            label: i.label.clone(),
            name: None,
            x: i.centroid.0,
            y: i.centroid.1,
            yaw_deg: 0.0,
            size: [
                (i.bbox[2] - i.bbox[0]).max(0.05),
                (i.bbox[3] - i.bbox[1]).max(0.05),
            ],
            height: i.height.max(0.05),
            blocks: false,
        })
        .collect();
    let figures = SurveyFigures {
        scans,
        frames,
        driven_m: driven,
        free_iou: iou,
        pose_error_mean_m: errors.iter().sum::<f64>() / errors.len().max(1) as f64,
        pose_error_max_m: errors.iter().copied().fold(0.0, f64::max),
        objects: scores,
        objects_loose: loose,
        detections,
        detector: perception.detector.name(),
        segmenter: perception.segmenter.name(),
        ms: t0.elapsed().as_secs_f64() * 1e3,
    };
    Ok(Survey {
        grid,
        semantic,
        instances,
        objects,
        trajectory,
        figures,
    })
}

/// The robot on its tour: its true pose, the SLAM estimate, and the scans it takes as it
/// turns and drives.
struct Drive<'a> {
    scene: &'a Scene,
    cfg: &'a SurveyConfig,
    truth: Pose,
    last: Pose,
    slam: OgSlam,
    rng: ChaCha8Rng,
    trajectory: Vec<(Pose, Pose)>,
    scans: usize,
}

impl Drive<'_> {
    /// A scan at the true pose, fed to SLAM with the noisy odometry since the last one.
    fn scan_here(&mut self) {
        let s = scan(self.scene, self.truth, &[], &self.cfg.lidar, &mut self.rng);
        let odo = noisy_motion(
            relative(self.last, self.truth),
            &self.cfg.odometry,
            &mut self.rng,
        );
        self.slam.update(odo, &s);
        self.last = self.truth;
        self.trajectory.push((self.truth, self.slam.pose));
        self.scans += 1;
    }

    /// Turns on the spot by `angle`, scanning every `scan_every_rad`.
    fn turn(&mut self, angle: f64) {
        let steps = (angle.abs() / self.cfg.scan_every_rad).ceil().max(1.0) as usize;
        for _ in 0..steps {
            self.truth.theta = wrap(self.truth.theta + angle / steps as f64);
            self.scan_here();
        }
    }

    /// Drives straight ahead by `dist`, scanning every `scan_every_m`.
    fn forward(&mut self, dist: f64) {
        let steps = (dist / self.cfg.scan_every_m).ceil().max(1.0) as usize;
        for _ in 0..steps {
            self.truth = compose(self.truth, (dist / steps as f64, 0.0, 0.0));
            self.scan_here();
        }
    }
}

/// Free cells 8-connected to `start` in `grid`.
fn reachable(grid: &OccupancyGrid, start: (f64, f64)) -> Vec<bool> {
    let g: GridGeometry = grid.geometry;
    let mut out = vec![false; g.len()];
    let Some((sx, sy)) = g.world_to_cell(start.0, start.1) else {
        return out;
    };
    let mut stack = vec![(sx, sy)];
    while let Some((x, y)) = stack.pop() {
        let i = g.index(x, y);
        if out[i] || !grid.is_free(x, y) {
            continue;
        }
        out[i] = true;
        for (dx, dy) in [
            (-1i64, 0i64),
            (1, 0),
            (0, -1),
            (0, 1),
            (-1, -1),
            (1, 1),
            (-1, 1),
            (1, -1),
        ] {
            let (nx, ny) = (x as i64 + dx, y as i64 + dy);
            if nx >= 0 && ny >= 0 && (nx as usize) < g.width && (ny as usize) < g.height {
                stack.push((nx as usize, ny as usize));
            }
        }
    }
    out
}
