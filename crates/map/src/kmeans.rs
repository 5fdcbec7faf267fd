//! Seeded k-means with k-means++ initialisation (Arthur & Vassilvitskii 2007), used to spread
//! waypoints over the safe points of a map.

use kiddo::{ImmutableKdTree, SquaredEuclidean};
use rand::rngs::ChaCha8Rng;
use rand::{RngExt, SeedableRng};

/// Result of a k-means run.
#[derive(Clone, Debug, PartialEq)]
pub struct KMeans {
    /// Cluster centres.
    pub centroids: Vec<[f64; 2]>,
    /// Index of the centre each point belongs to.
    pub assignment: Vec<usize>,
    /// Lloyd iterations run.
    pub iterations: usize,
    /// Sum of squared distances from points to their centres.
    pub inertia: f64,
}

/// Clusters `points` into `k` groups; the same `seed` gives the same clusters.
///
/// `k` is clamped to the number of points. Empty clusters are re-seeded at the point farthest
/// from its centre, so exactly `k` centres come back.
///
/// ```
/// use mllm_search_map::kmeans::kmeans;
/// let mut pts = Vec::new();
/// for i in 0..50 {
///     let t = i as f64 * 0.01;
///     pts.push([t, t]);
///     pts.push([10.0 + t, 10.0 - t]);
/// }
/// let km = kmeans(&pts, 2, 7, 100);
/// let mut xs: Vec<f64> = km.centroids.iter().map(|c| c[0].round()).collect();
/// xs.sort_by(f64::total_cmp);
/// assert_eq!(xs, vec![0.0, 10.0]);
/// assert_eq!(km, kmeans(&pts, 2, 7, 100)); // deterministic
/// ```
pub fn kmeans(points: &[[f64; 2]], k: usize, seed: u64, max_iterations: usize) -> KMeans {
    let k = k.min(points.len());
    if k == 0 {
        return KMeans {
            centroids: Vec::new(),
            assignment: vec![0; points.len()],
            iterations: 0,
            inertia: 0.0,
        };
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut centroids = plus_plus_init(points, k, &mut rng);
    let mut assignment = vec![usize::MAX; points.len()];
    let mut dist2 = vec![0.0f64; points.len()];
    let mut iterations = 0;
    loop {
        let changed = assign(points, &centroids, &mut assignment, &mut dist2);
        // Converged when at most 0.1% of the points still switch clusters.
        if changed * 1000 <= points.len() || iterations >= max_iterations {
            break;
        }
        iterations += 1;
        let mut sums = vec![[0.0f64; 3]; k];
        for (p, &a) in points.iter().zip(&assignment) {
            sums[a][0] += p[0];
            sums[a][1] += p[1];
            sums[a][2] += 1.0;
        }
        let mut empty = Vec::new();
        for (c, s) in centroids
            .iter_mut()
            .zip(&sums)
            .enumerate()
            .map(|(i, (c, s))| (c, (i, s)))
        {
            if s.1[2] > 0.0 {
                *c = [s.1[0] / s.1[2], s.1[1] / s.1[2]];
            } else {
                empty.push(s.0);
            }
        }
        for e in empty {
            let far = (0..points.len())
                .max_by(|&a, &b| dist2[a].total_cmp(&dist2[b]).then(b.cmp(&a)))
                .unwrap_or(0);
            centroids[e] = points[far];
            dist2[far] = 0.0;
        }
    }
    let inertia = dist2.iter().sum();
    KMeans {
        centroids,
        assignment,
        iterations,
        inertia,
    }
}

fn plus_plus_init(points: &[[f64; 2]], k: usize, rng: &mut ChaCha8Rng) -> Vec<[f64; 2]> {
    let n = points.len();
    let mut centroids = Vec::with_capacity(k);
    centroids.push(points[rng.random_range(0..n)]);
    let mut d2: Vec<f64> = points.iter().map(|p| sq(p, &centroids[0])).collect();
    while centroids.len() < k {
        let total: f64 = d2.iter().sum();
        let pick = if total > 0.0 {
            let mut target = rng.random::<f64>() * total;
            let mut idx = n - 1;
            for (i, &d) in d2.iter().enumerate() {
                if target < d {
                    idx = i;
                    break;
                }
                target -= d;
            }
            idx
        } else {
            rng.random_range(0..n)
        };
        let c = points[pick];
        centroids.push(c);
        for (d, p) in d2.iter_mut().zip(points) {
            *d = d.min(sq(p, &c));
        }
    }
    centroids
}

/// Nearest-centre assignment; returns how many points changed cluster.
fn assign(
    points: &[[f64; 2]],
    centroids: &[[f64; 2]],
    assignment: &mut [usize],
    dist2: &mut [f64],
) -> usize {
    let mut changed = 0;
    if centroids.len() <= 8 {
        for (i, p) in points.iter().enumerate() {
            let (best, d) = centroids
                .iter()
                .enumerate()
                .map(|(j, c)| (j, sq(p, c)))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .expect("at least one centroid");
            changed += usize::from(assignment[i] != best);
            assignment[i] = best;
            dist2[i] = d;
        }
        return changed;
    }
    let tree: ImmutableKdTree<f64, 2> =
        ImmutableKdTree::new_from_slice(centroids).expect("finite centroids");
    for (i, p) in points.iter().enumerate() {
        let nn = tree
            .query(p)
            .nearest_one::<SquaredEuclidean<f64>>()
            .execute();
        let best = nn.item as usize;
        changed += usize::from(assignment[i] != best);
        assignment[i] = best;
        dist2[i] = nn.distance;
    }
    changed
}

#[inline]
fn sq(a: &[f64; 2], b: &[f64; 2]) -> f64 {
    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)
}
