//! Episodes: the search's clock and outcome. An [`EpisodeSpec`] says who is sought, from where,
//! until when and how close counts as found; [`Episode`] keeps the decisions a planner made and
//! turns the run into an [`EpisodeResult`] and a JSON [`EpisodeTrace`].

use serde::{Deserialize, Serialize};

use crate::metrics::EpisodeResult;
use crate::robot::{Robot, SimRobot};

/// Simulated reasoning time for offline and replayed runs, where no real latency was measured.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LatencyModel {
    /// Seconds per call.
    pub per_call_s: f64,
    /// Seconds per thousand prompt tokens.
    pub per_kilo_prompt_s: f64,
    /// Seconds per thousand completion tokens.
    pub per_kilo_completion_s: f64,
}

impl Default for LatencyModel {
    /// Roughly a hosted GPT-4o call with an image: 1.5 s plus 0.3 s per thousand prompt tokens
    /// plus 12 s per thousand answer tokens.
    fn default() -> LatencyModel {
        LatencyModel {
            per_call_s: 1.5,
            per_kilo_prompt_s: 0.3,
            per_kilo_completion_s: 12.0,
        }
    }
}

impl LatencyModel {
    /// Seconds a call of this size takes.
    pub fn seconds(&self, prompt_tokens: u64, completion_tokens: u64) -> f64 {
        self.per_call_s
            + self.per_kilo_prompt_s * prompt_tokens as f64 / 1000.0
            + self.per_kilo_completion_s * completion_tokens as f64 / 1000.0
    }
}

/// What an episode is about.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EpisodeSpec {
    /// Index of the target among the world's people (ground truth, never shown to planners).
    pub target: usize,
    /// Start time, seconds since midnight.
    pub start_s: f64,
    /// Time limit, seconds.
    pub time_limit_s: f64,
    /// How close the robot must be to the verified target, metres.
    pub success_distance_m: f64,
}

/// The record of one episode, written as `trace.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EpisodeTrace {
    /// The episode's settings.
    pub spec: EpisodeSpec,
    /// Robot positions (every step).
    pub robot_path: Vec<(f64, f64)>,
    /// Each person's positions (every half second); `target` indexes the target's.
    pub people_paths: Vec<Vec<(f64, f64)>>,
    /// Every decision with its inputs and outputs, as the planner logged them.
    pub decisions: Vec<serde_json::Value>,
    /// Where the target was verified, if it was.
    pub found_at: Option<(f64, f64)>,
    /// The outcome.
    pub result: EpisodeResult,
}

/// An episode in progress.
pub struct Episode {
    /// Settings.
    pub spec: EpisodeSpec,
    decisions: Vec<serde_json::Value>,
    start_pos: (f64, f64),
    reasoning_calls: u64,
}

impl Episode {
    /// Starts recording an episode for the robot at its current pose.
    pub fn new(spec: EpisodeSpec, robot: &SimRobot) -> Episode {
        let p = robot.pose();
        Episode {
            spec,
            decisions: Vec::new(),
            start_pos: (p.x, p.y),
            reasoning_calls: 0,
        }
    }

    /// Logs a decision and lets its reasoning time pass on the robot's clock.
    pub fn decide(
        &mut self,
        robot: &mut SimRobot,
        decision: serde_json::Value,
        calls: u64,
        reasoning_s: f64,
    ) {
        self.decisions.push(decision);
        self.reasoning_calls += calls;
        robot.wait(reasoning_s);
    }

    /// Whether the robot may still search.
    pub fn time_left(&self, robot: &SimRobot) -> bool {
        robot.time_s() < self.spec.start_s + self.spec.time_limit_s
    }

    /// Ends the episode. `verified_at` is where the planner verified the target (None: it never
    /// did); success also needs the robot within the success distance of the real target then.
    pub fn finish(self, robot: &SimRobot, verified_at: Option<(f64, f64)>) -> EpisodeTrace {
        let target = robot.world.people[self.spec.target].body.pos;
        let p = robot.pose();
        let near = (p.x - target.0).hypot(p.y - target.1) <= self.spec.success_distance_m;
        let in_time = robot.time_s() <= self.spec.start_s + self.spec.time_limit_s + 1e-9;
        let success = verified_at.is_some() && near && in_time;
        let shortest = robot.world.geodesic_m(self.start_pos, target);
        let result = EpisodeResult {
            success,
            path_length_m: robot.odometry_m(),
            shortest_path_m: shortest,
            search_time_s: robot.time_s() - self.spec.start_s,
            time_limit_s: self.spec.time_limit_s,
            reasoning_calls: self.reasoning_calls,
        };
        EpisodeTrace {
            spec: self.spec,
            robot_path: robot.trail.clone(),
            people_paths: robot.world.trails.clone(),
            decisions: self.decisions,
            found_at: if success { Some(target) } else { None },
            result,
        }
    }
}
