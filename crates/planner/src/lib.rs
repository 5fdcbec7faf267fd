//! Person Search Subsystem of MLLM-Search (section IV-B). So far: the MLLM region planner
//! (Fig. 3, eq. 6-7) and geodesic distances on the waypoint graph.

#![warn(missing_docs)]

pub mod baselines;
pub mod distance;
pub mod method;
pub mod probabilities;
pub mod region;
pub mod search;
pub mod single_stage;
pub mod verify;
pub mod waypoint;
