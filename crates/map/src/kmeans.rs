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
    let d2: Vec<f64> = points.iter().map(|p| sq(p, &centroids[0])).collect();
    // D^2 weights in a sum/max tree: sampling and updates cost O(log n), and a bucket grid
    // limits each update to the points the new centre can be nearest to, so k-means++ stays fast
    // for thousands of centres.
    let mut tree = WeightTree::new(&d2);
    let grid = PointGrid::new(points, k);
    while centroids.len() < k {
        let total = tree.sum();
        let pick = if total > 0.0 {
            tree.find(rng.random::<f64>() * total)
        } else {
            rng.random_range(0..n)
        };
        let c = points[pick];
        centroids.push(c);
        let reach = tree.max().sqrt();
        grid.for_each_near(c, reach, |i| {
            let d = sq(&points[i], &c);
            if d < tree.get(i) {
                tree.set(i, d);
            }
        });
    }
    centroids
}

/// Binary tree over non-negative weights keeping sums and maxima of every subtree.
struct WeightTree {
    size: usize,
    sum: Vec<f64>,
    max: Vec<f64>,
}

impl WeightTree {
    fn new(w: &[f64]) -> WeightTree {
        let size = w.len().next_power_of_two();
        let mut sum = vec![0.0; 2 * size];
        let mut max = vec![0.0; 2 * size];
        sum[size..size + w.len()].copy_from_slice(w);
        max[size..size + w.len()].copy_from_slice(w);
        for i in (1..size).rev() {
            sum[i] = sum[2 * i] + sum[2 * i + 1];
            max[i] = max[2 * i].max(max[2 * i + 1]);
        }
        WeightTree { size, sum, max }
    }

    fn sum(&self) -> f64 {
        self.sum[1]
    }

    fn max(&self) -> f64 {
        self.max[1]
    }

    fn get(&self, i: usize) -> f64 {
        self.sum[self.size + i]
    }

    fn set(&mut self, i: usize, v: f64) {
        let mut j = self.size + i;
        self.sum[j] = v;
        self.max[j] = v;
        while j > 1 {
            j /= 2;
            self.sum[j] = self.sum[2 * j] + self.sum[2 * j + 1];
            self.max[j] = self.max[2 * j].max(self.max[2 * j + 1]);
        }
    }

    /// Leaf where the running sum passes `u` (skips zero-weight leaves).
    fn find(&self, mut u: f64) -> usize {
        let mut j = 1;
        while j < self.size {
            let left = self.sum[2 * j];
            if u < left || self.sum[2 * j + 1] <= 0.0 {
                j *= 2;
            } else {
                u -= left;
                j = 2 * j + 1;
            }
        }
        j - self.size
    }
}

/// Points bucketed on a square grid about one expected cluster wide.
struct PointGrid {
    x0: f64,
    y0: f64,
    cell: f64,
    cols: usize,
    rows: usize,
    start: Vec<usize>,
    items: Vec<usize>,
}

impl PointGrid {
    fn new(points: &[[f64; 2]], k: usize) -> PointGrid {
        let (mut x0, mut y0, mut x1, mut y1) = (
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        );
        for p in points {
            x0 = x0.min(p[0]);
            y0 = y0.min(p[1]);
            x1 = x1.max(p[0]);
            y1 = y1.max(p[1]);
        }
        let area = ((x1 - x0) * (y1 - y0)).max(1e-12);
        let cell = (area / k.max(1) as f64).sqrt().max(1e-9);
        let cols = (((x1 - x0) / cell) as usize + 1).min(4096);
        let rows = (((y1 - y0) / cell) as usize + 1).min(4096);
        let cell = cell
            .max((x1 - x0) / cols as f64)
            .max((y1 - y0) / rows as f64)
            * (1.0 + 1e-9);
        let key = |p: &[f64; 2]| {
            let cx = (((p[0] - x0) / cell) as usize).min(cols - 1);
            let cy = (((p[1] - y0) / cell) as usize).min(rows - 1);
            cy * cols + cx
        };
        let mut start = vec![0usize; cols * rows + 1];
        for p in points {
            start[key(p) + 1] += 1;
        }
        for i in 0..cols * rows {
            start[i + 1] += start[i];
        }
        let mut fill = start.clone();
        let mut items = vec![0usize; points.len()];
        for (i, p) in points.iter().enumerate() {
            let b = key(p);
            items[fill[b]] = i;
            fill[b] += 1;
        }
        PointGrid {
            x0,
            y0,
            cell,
            cols,
            rows,
            start,
            items,
        }
    }

    /// Calls `f(i)` for every point in the buckets overlapping the disc of radius `r` at `c`.
    fn for_each_near(&self, c: [f64; 2], r: f64, mut f: impl FnMut(usize)) {
        let span =
            |v: f64, o: f64, n: usize| (((v - o) / self.cell).floor().max(0.0) as usize).min(n - 1);
        let (cx0, cx1) = (
            span(c[0] - r, self.x0, self.cols),
            span(c[0] + r, self.x0, self.cols),
        );
        let (cy0, cy1) = (
            span(c[1] - r, self.y0, self.rows),
            span(c[1] + r, self.y0, self.rows),
        );
        for cy in cy0..=cy1 {
            for cx in cx0..=cx1 {
                let b = cy * self.cols + cx;
                for &i in &self.items[self.start[b]..self.start[b + 1]] {
                    f(i);
                }
            }
        }
    }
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
