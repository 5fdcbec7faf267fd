//! The planners' inputs as structured data, carried in [`crate::MllmRequest::task`] next to the
//! prose prompt, so that backends which do not read prose (the offline reasoner) answer from
//! exactly the same facts the MLLM is given.

use serde::{Deserialize, Serialize};

/// Purpose string of region-scoring requests (Fig. 3).
pub const REGION_SCORES: &str = "region_scores";

/// What the region planner knows about one region.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RegionFacts {
    /// Region label L_r.
    pub name: String,
    /// One line on what is there.
    pub description: String,
    /// Objects assigned to it (O_r).
    pub objects: Vec<String>,
    /// Travel distance from the robot's waypoint on the waypoint graph, metres.
    pub distance_m: f64,
}

/// A past visit in the search history H.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Visit {
    /// Region searched.
    pub region: String,
    /// When, "HH:MM".
    pub time: String,
}

/// Inputs of eq. 6: S_{t+1} = MLLM_RP(q_s, Q'_db, w_t, H_t, O_r, M_wp).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RegionScoringTask {
    /// Current time t, "HH:MM".
    pub time: String,
    /// Search query q_s (with the appearance q_a).
    pub query: String,
    /// Retrieved context Q'_db.
    pub context: Vec<String>,
    /// Robot's waypoint w_t.
    pub current_waypoint: usize,
    /// Every search region with its facts.
    pub regions: Vec<RegionFacts>,
    /// Search history, oldest first.
    pub history: Vec<Visit>,
}

/// Purpose string of waypoint-path requests (Fig. 4).
pub const WAYPOINT_PATH: &str = "waypoint_path";

/// One candidate path p_i from w_t to w_{t+1}.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CandidatePath {
    /// 1-based number used in the prompt and the answer.
    pub path_num: usize,
    /// Waypoint ids from the robot's waypoint to the destination.
    pub waypoints: Vec<usize>,
    /// Length along the edges, metres.
    pub length_m: f64,
}

/// Objects seen from a waypoint (an entry of O_w).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WaypointObjects {
    /// Waypoint id.
    pub waypoint: usize,
    /// Object labels assigned to it.
    pub objects: Vec<String>,
}

/// Inputs of eq. 8: p_{t+1} = MLLM_WP(q_s, Q'_db, w_t, r_{t+1}, p_i, H_t, M_wp, O_w).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PathTask {
    /// Current time, "HH:MM".
    pub time: String,
    /// Search query q_s.
    pub query: String,
    /// Retrieved context Q'_db.
    pub context: Vec<String>,
    /// Robot's waypoint w_t.
    pub current_waypoint: usize,
    /// Destination waypoint w_{t+1}.
    pub destination: usize,
    /// Region r_{t+1} being searched.
    pub region: String,
    /// Candidate paths p_i, shortest first.
    pub paths: Vec<CandidatePath>,
    /// O_w for the waypoints on the candidate paths.
    pub waypoint_objects: Vec<WaypointObjects>,
}
