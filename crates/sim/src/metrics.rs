//! Search metrics of section V-B, exactly as the paper defines them (see `docs/metrics.md`).

use serde::{Deserialize, Serialize};

/// The outcome of one search episode.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EpisodeResult {
    /// S_i: the target was verified within reach before the time limit.
    pub success: bool,
    /// p_i: length of the robot's path, metres.
    pub path_length_m: f64,
    /// l_i: shortest path length, metres (geodesic from the start to where the target was found;
    /// see `docs/metrics.md`).
    pub shortest_path_m: f64,
    /// Search time, seconds (including time spent reasoning).
    pub search_time_s: f64,
    /// The episode's time limit, seconds.
    pub time_limit_s: f64,
    /// Reasoning calls made.
    pub reasoning_calls: u64,
}

/// Aggregates over episodes.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Aggregate {
    /// Episodes.
    pub n: usize,
    /// Mean success rate SR.
    pub sr: f64,
    /// Success weighted by path length: (1/N) sum S_i l_i / max(p_i, l_i).
    pub spl: f64,
    /// Mean search time over successful episodes, seconds (NaN when none succeeded).
    pub st_success_s: f64,
    /// Mean search time with failures counted at their time limit, seconds.
    pub st_all_s: f64,
}

/// SR, SPL and ST of a set of episodes.
///
/// ```
/// use mllm_search_sim::metrics::{aggregate, EpisodeResult};
/// let e = |success, p, l, t| EpisodeResult { success, path_length_m: p, shortest_path_m: l, search_time_s: t, time_limit_s: 600.0, reasoning_calls: 3 };
/// let a = aggregate(&[e(true, 20.0, 10.0, 100.0), e(false, 50.0, 30.0, 600.0)]);
/// assert_eq!(a.sr, 0.5);
/// assert_eq!(a.spl, 0.25); // (10 / 20 + 0) / 2
/// assert_eq!(a.st_success_s, 100.0);
/// assert_eq!(a.st_all_s, 350.0);
/// ```
pub fn aggregate(results: &[EpisodeResult]) -> Aggregate {
    let n = results.len();
    if n == 0 {
        return Aggregate {
            st_success_s: f64::NAN,
            st_all_s: f64::NAN,
            ..Aggregate::default()
        };
    }
    let successes: Vec<&EpisodeResult> = results.iter().filter(|r| r.success).collect();
    let spl = results
        .iter()
        .filter(|r| r.success)
        .map(|r| {
            let denom = r.path_length_m.max(r.shortest_path_m);
            if denom > 0.0 {
                r.shortest_path_m / denom
            } else {
                1.0
            }
        })
        .sum::<f64>()
        / n as f64;
    let st_success_s = if successes.is_empty() {
        f64::NAN
    } else {
        successes.iter().map(|r| r.search_time_s).sum::<f64>() / successes.len() as f64
    };
    let st_all_s = results
        .iter()
        .map(|r| {
            if r.success {
                r.search_time_s
            } else {
                r.time_limit_s
            }
        })
        .sum::<f64>()
        / n as f64;
    Aggregate {
        n,
        sr: successes.len() as f64 / n as f64,
        spl,
        st_success_s,
        st_all_s,
    }
}
