//! Random walk: the next region uniformly at random (section V-E's naive baseline).

use rand::RngExt;
use rand::rngs::ChaCha8Rng;

/// A uniformly random region index among `n`, other than `current` when there is a choice.
///
/// ```
/// use rand::SeedableRng;
/// use mllm_search_planner::baselines::random_walk::pick;
/// let mut rng = rand::rngs::ChaCha8Rng::seed_from_u64(7);
/// let r = pick(4, Some(2), &mut rng);
/// assert!(r < 4 && r != 2);
/// ```
pub fn pick(n: usize, current: Option<usize>, rng: &mut ChaCha8Rng) -> usize {
    assert!(n > 0, "random walk needs at least one region");
    match current {
        Some(c) if n > 1 && c < n => {
            let k = rng.random_range(0..n - 1);
            if k >= c { k + 1 } else { k }
        }
        _ => rng.random_range(0..n),
    }
}
