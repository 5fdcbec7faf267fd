//! The ten methods of Table I, selectable by name: MLLM-Search, its six ablations (section V-D)
//! and the three baselines (section V-E).

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::region::RegionVariant;

/// A person-search method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// Region planner with all three scores, SCoT waypoint planner.
    MllmSearch,
    /// One MLLM call plans the region and the path together (w/ SS).
    SingleStage,
    /// Region planner without the likelihood score s_l.
    NoLikelihood,
    /// Region planner without the proximity score s_p.
    NoProximity,
    /// Region planner without the recency score s_r.
    NoRecency,
    /// Region planner without scores: the model names the region (w/o sum of scores).
    NoScores,
    /// Waypoint planner with the plain prompt, no spatial chain of thought.
    NoScot,
    /// Value iteration over regions with the user-location PDF and travel cost.
    Mdp,
    /// Forward filtering of the person's region with negative observations.
    Hmm,
    /// Uniformly random region choice.
    RandomWalk,
}

impl Method {
    /// All ten, in Table I's row order.
    pub const ALL: [Method; 10] = [
        Method::MllmSearch,
        Method::SingleStage,
        Method::NoLikelihood,
        Method::NoProximity,
        Method::NoRecency,
        Method::NoScores,
        Method::NoScot,
        Method::Mdp,
        Method::Hmm,
        Method::RandomWalk,
    ];

    /// The name used on the command line and in results.
    pub fn name(self) -> &'static str {
        match self {
            Method::MllmSearch => "mllm-search",
            Method::SingleStage => "single-stage",
            Method::NoLikelihood => "no-likelihood",
            Method::NoProximity => "no-proximity",
            Method::NoRecency => "no-recency",
            Method::NoScores => "no-scores",
            Method::NoScot => "no-scot",
            Method::Mdp => "mdp",
            Method::Hmm => "hmm",
            Method::RandomWalk => "random-walk",
        }
    }

    /// The row label of Table I.
    pub fn label(self) -> &'static str {
        match self {
            Method::MllmSearch => "MLLM-Search (our method)",
            Method::SingleStage => "MLLM-Search w/ SS",
            Method::NoLikelihood => "MLLM-Search w/o s_l",
            Method::NoProximity => "MLLM-Search w/o s_p",
            Method::NoRecency => "MLLM-Search w/o s_r",
            Method::NoScores => "MLLM-Search w/o Σs",
            Method::NoScot => "MLLM-Search w/o SCoT",
            Method::Mdp => "MDP-based Planner",
            Method::Hmm => "HMM-based Planner",
            Method::RandomWalk => "Random Walk",
        }
    }

    /// One line for `mllm-search methods`.
    pub fn summary(self) -> &'static str {
        match self {
            Method::MllmSearch => {
                "region planner (likelihood + proximity + recency, CoT) then SCoT waypoint planner"
            }
            Method::SingleStage => "one MLLM call scores the regions and plans the path to one",
            Method::NoLikelihood => "region planner without the likelihood score s_l",
            Method::NoProximity => "region planner without the proximity score s_p",
            Method::NoRecency => "region planner without the recency score s_r",
            Method::NoScores => "the MLLM names the next region directly, no scores",
            Method::NoScot => "waypoint planner with a plain prompt instead of spatial CoT",
            Method::Mdp => {
                "value iteration over regions: user-location PDF and transitions from the MLLM, travel cost"
            }
            Method::Hmm => {
                "HMM forward filter over the person's region, negative observations, most likely region"
            }
            Method::RandomWalk => "uniformly random region, shortest path",
        }
    }

    /// Whether this is one of the comparison baselines (no MLLM planners, shortest paths).
    pub fn is_baseline(self) -> bool {
        matches!(self, Method::Mdp | Method::Hmm | Method::RandomWalk)
    }

    /// The region-planner variant of an MLLM-Search method.
    pub fn region_variant(self) -> RegionVariant {
        match self {
            Method::NoLikelihood => RegionVariant::without("likelihood"),
            Method::NoProximity => RegionVariant::without("proximity"),
            Method::NoRecency => RegionVariant::without("recency"),
            Method::NoScores => RegionVariant::direct(),
            _ => RegionVariant::full(),
        }
    }

    /// Whether the waypoint prompt uses the spatial chain of thought.
    pub fn scot(self) -> bool {
        self != Method::NoScot
    }
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Method {
    type Err = String;

    /// Parses a method name (also accepting `_` for `-` and any case).
    fn from_str(s: &str) -> Result<Method, String> {
        let key = s.trim().to_lowercase().replace('_', "-");
        Method::ALL
            .iter()
            .copied()
            .find(|m| m.name() == key)
            .ok_or_else(|| {
                format!(
                    "unknown method {s:?}; the methods are {}",
                    Method::ALL.map(Method::name).join(", ")
                )
            })
    }
}
