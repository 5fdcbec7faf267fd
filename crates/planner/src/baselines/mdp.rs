//! MDP-based planner (after [20], [21]): the state is the robot's region, an action moves it
//! to another region, the reward of searching region j at step k is the probability that the
//! person is there then, minus a travel cost. The person's distribution evolves by
//! T = s I + (1 - s) 1 pi_later^T from the current PDF. Finite-horizon value iteration gives the
//! first action. The policy depends on the current region only (the Markov assumption), which
//! is why it revisits regions (section II-C).

/// Planner settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MdpParams {
    /// Decisions looked ahead.
    pub horizon: usize,
    /// Discount per decision.
    pub discount: f64,
    /// Reward lost per metre travelled, relative to finding the person for sure (1.0).
    pub cost_per_m: f64,
}

impl Default for MdpParams {
    /// Four decisions ahead, discount 0.9, and a full crossing of a 50 m building costing a
    /// fifth of the reward of a certain find.
    fn default() -> MdpParams {
        MdpParams {
            horizon: 4,
            discount: 0.9,
            cost_per_m: 0.004,
        }
    }
}

/// The region to search next.
///
/// `now`, `later`: the user-location PDFs (any scale); `stay`: the probability the person stays
/// put per decision; `dist[i][j]`: travel metres between regions; `from_robot[j]`: metres from
/// the robot to region j; `current`: the robot's region, which the first action may not repeat.
///
/// ```
/// use mllm_search_planner::baselines::mdp::{MdpParams, plan};
/// let dist = vec![vec![0.0, 10.0], vec![10.0, 0.0]];
/// let next = plan(&[0.1, 0.9], &[0.1, 0.9], 0.9, &dist, &[0.0, 10.0], Some(0), &MdpParams::default());
/// assert_eq!(next, 1);
/// ```
pub fn plan(
    now: &[f64],
    later: &[f64],
    stay: f64,
    dist: &[Vec<f64>],
    from_robot: &[f64],
    current: Option<usize>,
    params: &MdpParams,
) -> usize {
    let n = now.len();
    assert!(n > 0, "the MDP needs at least one region");
    let norm = |v: &[f64]| -> Vec<f64> {
        let t: f64 = v.iter().sum();
        if t > 1e-12 {
            v.iter().map(|x| x / t).collect()
        } else {
            vec![1.0 / n as f64; n]
        }
    };
    let (p0, pl) = (norm(now), norm(later));
    let s = stay.clamp(0.0, 1.0);
    // P^(k): the person's distribution at decision k.
    let mut dists = vec![p0];
    for _ in 1..params.horizon.max(1) {
        let prev = dists.last().expect("non-empty");
        dists.push(
            prev.iter()
                .zip(&pl)
                .map(|(b, q)| s * b + (1.0 - s) * q)
                .collect(),
        );
    }
    // Backward induction: value[k][i] = best return from region i before decision k.
    let h = dists.len();
    let mut next_value = vec![0.0; n];
    for k in (1..h).rev() {
        let mut value = vec![f64::NEG_INFINITY; n];
        for (i, v) in value.iter_mut().enumerate() {
            for j in (0..n).filter(|&j| j != i || n == 1) {
                let q =
                    dists[k][j] - params.cost_per_m * dist[i][j] + params.discount * next_value[j];
                if q > *v {
                    *v = q;
                }
            }
        }
        next_value = value;
    }
    let mut best = (f64::NEG_INFINITY, 0);
    for j in 0..n {
        if Some(j) == current && n > 1 {
            continue;
        }
        let q = dists[0][j] - params.cost_per_m * from_robot[j] + params.discount * next_value[j];
        if q > best.0 + 1e-12 {
            best = (q, j);
        }
    }
    best.1
}
