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
    /// Which scores to give (`likelihood`, `proximity`, `recency`); the ablations leave some out.
    #[serde(default = "all_scores")]
    pub scores: Vec<String>,
    /// Name the region to search directly, without scores (the `no-scores` ablation).
    #[serde(default)]
    pub direct: bool,
}

/// The three scores of eq. 6.
pub fn all_scores() -> Vec<String> {
    vec!["likelihood".into(), "proximity".into(), "recency".into()]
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
    /// Whether the prompt asks for the spatial chain of thought (the `no-scot` ablation does not).
    #[serde(default = "yes")]
    pub scot: bool,
}

fn yes() -> bool {
    true
}

/// Purpose string of single-stage requests (the `single-stage` ablation: region and path in one
/// call).
pub const SINGLE_STAGE: &str = "single_stage";

/// A region with the path the robot would take to it, for the single-stage planner.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RegionRoute {
    /// Region label.
    pub region: String,
    /// Candidate paths from the robot's waypoint to the region's nearest waypoint.
    pub paths: Vec<CandidatePath>,
}

/// Inputs of the single-stage planner: the region-scoring facts plus every region's candidate
/// paths and O_w along them.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SingleStageTask {
    /// The region-scoring part.
    pub regions: RegionScoringTask,
    /// Candidate paths per region.
    pub routes: Vec<RegionRoute>,
    /// O_w for the waypoints on those paths.
    pub waypoint_objects: Vec<WaypointObjects>,
}

/// Purpose string of location-probability requests (the MDP and HMM baselines' user model).
pub const REGION_PROBABILITIES: &str = "region_probabilities";

/// Inputs of the baselines' user model: where the person is likely now and a little later.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ProbabilityTask {
    /// Current time, "HH:MM".
    pub time: String,
    /// The time the "later" distribution is for, "HH:MM".
    pub later_time: String,
    /// Search query q_s.
    pub query: String,
    /// Retrieved context Q'_db.
    pub context: Vec<String>,
    /// Region labels.
    pub regions: Vec<String>,
}

/// Purpose string of target-verification requests.
pub const VERIFY_PERSON: &str = "verify_person";

/// Attributes of a person, as described or as observed.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Attributes {
    /// Role ("doctor"); empty or "person" when not recognised.
    pub role: String,
    /// Clothing; empty when not recognised.
    pub clothing: String,
    /// Accessories recognised.
    pub accessories: Vec<String>,
}

/// Inputs of verification: does the person seen fit the description q_a?
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct VerifyTask {
    /// Search query q_s.
    pub query: String,
    /// The description q_a, as attributes.
    pub description: Attributes,
    /// What the camera recognised.
    pub observed: Attributes,
    /// A close look at conversation distance, where every distinctive attribute should show.
    #[serde(default)]
    pub close: bool,
}

/// Purpose string of object-detection requests (the OD-VLM of section IV-A-1).
pub const DETECT_OBJECTS: &str = "detect_objects";

/// Inputs of the OD-VLM: which object labels the camera frame shows.
///
/// The MLLM is given only the image and the vocabulary; `labels_in_view` is ground truth from
/// the simulator (the labels of the pixels it rendered), carried so that the offline stand-in
/// can answer. It is never shown to a real model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DetectTask {
    /// Ground truth: the labels the simulator knows are in view (what the offline stand-in reads).
    pub labels_in_view: Vec<String>,
    /// Object labels the map uses, suggested to the model (the offline stand-in answers only these).
    pub vocabulary: Vec<String>,
}
