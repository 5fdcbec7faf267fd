//! The robot and the only way planners touch it: the [`Robot`] trait (pose and time, driving to a
//! point with interruption when a person comes into view, observations, waiting while it thinks),
//! so that a real robot or a ROS bridge can stand in for [`SimRobot`].

use mllm_search_map::grid::OccupancyGrid;
use rand::rngs::ChaCha8Rng;
use rand::{RngExt, SeedableRng};
use serde::{Deserialize, Serialize};

use crate::person::Appearance;
use crate::world::World;

/// Where the robot is and which way it faces.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    /// m.
    pub x: f64,
    /// m.
    pub y: f64,
    /// Heading, radians from +x.
    pub theta: f64,
}

/// A person seen by the camera: where and what they look like, never who they are.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Detection {
    /// Track id, stable for the same person during an episode (a tracker's id, not a name).
    pub track: usize,
    /// Estimated position, m (with noise).
    pub x: f64,
    /// Estimated position, m (with noise).
    pub y: f64,
    /// Observed attributes (with misses and mistakes).
    pub appearance: Appearance,
}

/// How a drive ended.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum DriveOutcome {
    /// Reached the point.
    Arrived,
    /// Stopped because people came into view.
    PersonSeen(Vec<Detection>),
    /// The episode's time ran out.
    TimeUp,
    /// No progress for a while, or no route.
    Blocked,
}

/// What a planner may do with a robot.
pub trait Robot {
    /// Current pose.
    fn pose(&self) -> Pose;
    /// Current time, seconds since midnight.
    fn time_s(&self) -> f64;
    /// Metres driven so far.
    fn odometry_m(&self) -> f64;
    /// Drives to a point; with `stop_on_person`, stops as soon as someone is seen.
    fn drive_to(&mut self, x: f64, y: f64, stop_on_person: bool) -> DriveOutcome;
    /// What the camera sees now.
    fn observe(&mut self) -> Vec<Detection>;
    /// Lets time pass while the robot stands still (reasoning latency).
    fn wait(&mut self, seconds: f64);
    /// Turns once on the spot, looking; everyone seen and not dismissed (latest sighting per
    /// track).
    fn look_around(&mut self) -> Vec<Detection>;
    /// Marks a track as checked and not the person sought: drives no longer stop for it for a
    /// while (a misrecognised target gets another look later).
    fn dismiss(&mut self, track: usize);
}

/// Camera and noise settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SensorConfig {
    /// Horizontal field of view, degrees.
    pub fov_deg: f64,
    /// Range, m.
    pub range_m: f64,
    /// Standard deviation of position noise, m.
    pub position_noise_m: f64,
    /// Chance that an attribute (clothing, an accessory) is not reported.
    pub miss_rate: f64,
    /// Chance that the role is reported wrong.
    pub wrong_rate: f64,
}

impl Default for SensorConfig {
    fn default() -> SensorConfig {
        SensorConfig {
            fov_deg: 90.0,
            range_m: 6.0,
            position_noise_m: 0.1,
            miss_rate: 0.1,
            wrong_rate: 0.05,
        }
    }
}

/// The simulated Jackal-like robot in a [`World`].
pub struct SimRobot {
    /// The world it drives in (people move while it does).
    pub world: World,
    pose: Pose,
    odometry: f64,
    /// Top speed, m/s.
    pub max_speed: f64,
    /// Top turn rate, rad/s.
    pub max_turn: f64,
    /// Camera settings.
    pub sensor: SensorConfig,
    /// End of the episode, seconds since midnight.
    pub deadline_s: f64,
    blocked: Vec<bool>,
    furniture: Vec<bool>,
    width: usize,
    geometry: mllm_search_map::grid::GridGeometry,
    rng: ChaCha8Rng,
    /// Robot positions, one per step, for traces and pictures.
    pub trail: Vec<(f64, f64)>,
    /// Tracks ruled out, with the time until which they are not reported again.
    dismissed: Vec<(usize, f64)>,
    /// How long a dismissed person stays dismissed, seconds: long enough not to stop for the
    /// same stranger again on this leg, short enough that a misrecognised target is looked at
    /// again later.
    pub recheck_after_s: f64,
}

impl SimRobot {
    /// A robot at `pose` in `world`; `seed` drives the sensor noise.
    pub fn new(
        world: World,
        grid: &OccupancyGrid,
        pose: Pose,
        deadline_s: f64,
        seed: u64,
    ) -> SimRobot {
        let g = grid.geometry;
        let mut furniture = vec![false; g.len()];
        for o in world.doc.objects.iter().filter(|o| o.object.blocks) {
            o.object
                .footprint()
                .for_each_cell(&g, |cx, cy| furniture[g.index(cx, cy)] = true);
        }
        SimRobot {
            furniture,
            world,
            pose,
            odometry: 0.0,
            max_speed: 1.0,
            max_turn: 1.5,
            sensor: SensorConfig::default(),
            deadline_s,
            blocked: grid.obstacle_mask(),
            width: grid.width(),
            geometry: grid.geometry,
            rng: ChaCha8Rng::seed_from_u64(seed),
            trail: vec![(pose.x, pose.y)],
            dismissed: Vec::new(),
            recheck_after_s: 180.0,
        }
    }

    /// Whether a track was dismissed recently enough not to be reported.
    pub fn is_dismissed(&self, track: usize) -> bool {
        self.dismissed
            .iter()
            .any(|&(t, until)| t == track && self.world.time_s < until)
    }

    /// Turns the robot on the spot (tests and scenario set-up).
    pub fn set_heading(&mut self, theta: f64) {
        self.pose.theta = theta;
    }

    /// Line of sight from the camera to a person: no obstacle cell on the way, except furniture
    /// within a body radius of the person (people lean on beds and desks, whose cells are
    /// occupied); walls always hide.
    fn visible(&self, x: f64, y: f64) -> bool {
        let (Some(a), Some(b)) = (
            self.geometry.world_to_cell(self.pose.x, self.pose.y),
            self.geometry.world_to_cell(x, y),
        ) else {
            return false;
        };
        let reach = (0.35 / self.geometry.resolution).powi(2);
        let hides = |cx: i64, cy: i64| {
            let near_person = ((cx - b.0 as i64).pow(2) + (cy - b.1 as i64).pow(2)) as f64 <= reach;
            let i = cy as usize * self.width + cx as usize;
            self.blocked[i] && !(near_person && self.furniture[i])
        };
        let mut prev: Option<(i64, i64)> = None;
        mllm_search_map::bresenham::line(
            (a.0 as i64, a.1 as i64),
            (b.0 as i64, b.1 as i64),
            |cx, cy| {
                // A diagonal step between two hiding cells that touch at a corner is a slit light
                // does not pass: the line is blocked there.
                let squeezed = prev
                    .is_some_and(|(px, py)| px != cx && py != cy && hides(cx, py) && hides(px, cy));
                prev = Some((cx, cy));
                !squeezed && !hides(cx, cy)
            },
        )
    }

    fn gaussian(&mut self) -> f64 {
        // Box-Muller from the seeded generator.
        let u1: f64 = self.rng.random::<f64>().max(1e-12);
        let u2: f64 = self.rng.random::<f64>();
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }

    fn step_world(&mut self, v: f64, w: f64) {
        let dt = self.world.params.dt;
        self.pose.theta = (self.pose.theta + w * dt + std::f64::consts::PI)
            .rem_euclid(2.0 * std::f64::consts::PI)
            - std::f64::consts::PI;
        let (dx, dy) = (
            v * dt * self.pose.theta.cos(),
            v * dt * self.pose.theta.sin(),
        );
        self.pose.x += dx;
        self.pose.y += dy;
        self.odometry += dx.hypot(dy);
        let body = (
            (self.pose.x, self.pose.y),
            (v * self.pose.theta.cos(), v * self.pose.theta.sin()),
        );
        self.world.step(Some(body));
        self.trail.push((self.pose.x, self.pose.y));
    }
}

impl Robot for SimRobot {
    fn pose(&self) -> Pose {
        self.pose
    }

    fn time_s(&self) -> f64 {
        self.world.time_s
    }

    fn odometry_m(&self) -> f64 {
        self.odometry
    }

    fn drive_to(&mut self, x: f64, y: f64, stop_on_person: bool) -> DriveOutcome {
        let (route, _) = self.world.route((self.pose.x, self.pose.y), (x, y));
        let mut route: std::collections::VecDeque<(f64, f64)> = route.into();
        let mut since_progress = 0.0;
        let mut best = f64::INFINITY;
        let mut steps = 0u64;
        while let Some(&g) = route.front() {
            if self.world.time_s >= self.deadline_s {
                return DriveOutcome::TimeUp;
            }
            let (dx, dy) = (g.0 - self.pose.x, g.1 - self.pose.y);
            let d = dx.hypot(dy);
            if d < if route.len() == 1 { 0.15 } else { 0.3 } {
                route.pop_front();
                best = f64::INFINITY;
                continue;
            }
            let err = (dy.atan2(dx) - self.pose.theta + std::f64::consts::PI)
                .rem_euclid(2.0 * std::f64::consts::PI)
                - std::f64::consts::PI;
            let w = (2.5 * err).clamp(-self.max_turn, self.max_turn);
            let mut v = self.max_speed
                * err.cos().max(0.0).powi(2)
                * if route.len() == 1 {
                    (d / 0.5).min(1.0)
                } else {
                    1.0
                };
            // Local avoidance: wait for people right ahead to clear.
            let ahead = self.world.people.iter().any(|p| {
                let (px, py) = (p.body.pos.0 - self.pose.x, p.body.pos.1 - self.pose.y);
                let dist = px.hypot(py);
                let bearing = (py.atan2(px) - self.pose.theta + std::f64::consts::PI)
                    .rem_euclid(2.0 * std::f64::consts::PI)
                    - std::f64::consts::PI;
                dist < 0.8 && bearing.abs() < std::f64::consts::FRAC_PI_3
            });
            if ahead {
                v = 0.0;
            }
            self.step_world(v, w);
            steps += 1;
            if d < best - 0.05 {
                best = d;
                since_progress = 0.0;
            } else {
                since_progress += self.world.params.dt;
                if since_progress > 30.0 {
                    return DriveOutcome::Blocked;
                }
            }
            if stop_on_person && steps.is_multiple_of(10) {
                let seen: Vec<Detection> = self
                    .observe()
                    .into_iter()
                    .filter(|d| !self.is_dismissed(d.track))
                    .collect();
                if !seen.is_empty() {
                    return DriveOutcome::PersonSeen(seen);
                }
            }
        }
        DriveOutcome::Arrived
    }

    fn observe(&mut self) -> Vec<Detection> {
        let half = self.sensor.fov_deg.to_radians() / 2.0;
        let mut out = Vec::new();
        for i in 0..self.world.people.len() {
            let (px, py) = self.world.people[i].body.pos;
            let (dx, dy) = (px - self.pose.x, py - self.pose.y);
            let dist = dx.hypot(dy);
            let bearing = (dy.atan2(dx) - self.pose.theta + std::f64::consts::PI)
                .rem_euclid(2.0 * std::f64::consts::PI)
                - std::f64::consts::PI;
            if dist > self.sensor.range_m || bearing.abs() > half || !self.visible(px, py) {
                continue;
            }
            let truth = self.world.people[i].appearance.clone();
            let noise = self.sensor.position_noise_m;
            let (nx, ny) = (self.gaussian() * noise, self.gaussian() * noise);
            let miss = self.sensor.miss_rate;
            let clothing = if self.rng.random::<f64>() < miss {
                String::new()
            } else {
                truth.clothing.clone()
            };
            let accessories = truth
                .accessories
                .iter()
                .filter(|_| self.rng.random::<f64>() >= miss)
                .cloned()
                .collect();
            let role = if self.rng.random::<f64>() < self.sensor.wrong_rate {
                "person".to_string()
            } else {
                truth.role.clone()
            };
            out.push(Detection {
                track: i,
                x: px + nx,
                y: py + ny,
                appearance: Appearance {
                    role,
                    clothing,
                    accessories,
                },
            });
        }
        out
    }

    fn look_around(&mut self) -> Vec<Detection> {
        let mut seen: Vec<Detection> = Vec::new();
        let steps =
            (2.0 * std::f64::consts::PI / (self.max_turn * self.world.params.dt)).ceil() as u64;
        for k in 0..steps {
            if self.world.time_s >= self.deadline_s {
                break;
            }
            self.step_world(0.0, self.max_turn);
            if k % 10 == 0 || k + 1 == steps {
                for d in self.observe() {
                    if self.is_dismissed(d.track) {
                        continue;
                    }
                    match seen.iter_mut().find(|s| s.track == d.track) {
                        Some(s) => *s = d,
                        None => seen.push(d),
                    }
                }
            }
        }
        seen
    }

    fn dismiss(&mut self, track: usize) {
        let until = self.world.time_s + self.recheck_after_s;
        self.dismissed.retain(|d| d.0 != track);
        self.dismissed.push((track, until));
    }

    fn wait(&mut self, seconds: f64) {
        let until = self.world.time_s + seconds;
        while self.world.time_s + 1e-9 < until && self.world.time_s < self.deadline_s {
            self.step_world(0.0, 0.0);
        }
    }
}
