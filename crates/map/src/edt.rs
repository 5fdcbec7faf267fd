//! Exact Euclidean distance transform (eq. 3), Felzenszwalb & Huttenlocher's linear-time
//! lower envelope of parabolas.
//!
//! `D(p) = min_{o in O} |p - o|` over obstacle cells `O`, measured between cell centres, in
//! cells. Everything outside the grid counts as obstacle: a map ends where the robot's
//! knowledge ends, so the border is never "far from walls".

/// Exact distance, in cells, from every cell to the nearest obstacle cell (or to the nearest
/// cell just outside the grid), row-major like the mask.
///
/// ```
/// use mllm_search_map::edt::distance_transform;
/// // 5 x 1 corridor with an obstacle in the middle.
/// let mask = [false, false, true, false, false];
/// let d = distance_transform(&mask, 5, 1);
/// assert_eq!(d, vec![1.0, 1.0, 0.0, 1.0, 1.0]);
/// ```
pub fn distance_transform(obstacle: &[bool], width: usize, height: usize) -> Vec<f32> {
    squared_distance_transform(obstacle, width, height)
        .into_iter()
        .map(|d| (d as f32).sqrt())
        .collect()
}

/// Exact squared distance in cells (integers, so no rounding anywhere).
///
/// ```
/// use mllm_search_map::edt::squared_distance_transform;
/// let mut mask = vec![false; 9 * 9];
/// mask[0] = true;
/// let d2 = squared_distance_transform(&mask, 9, 9);
/// assert_eq!(d2[2 * 9 + 2], 8); // two cells right and two up from the obstacle
/// assert_eq!(d2[4 * 9 + 4], 25); // the border is five cells away
/// ```
pub fn squared_distance_transform(obstacle: &[bool], width: usize, height: usize) -> Vec<u64> {
    assert_eq!(
        obstacle.len(),
        width * height,
        "mask size does not match width x height"
    );
    if width == 0 || height == 0 {
        return Vec::new();
    }
    // Pass 1, columns: vertical distance to the nearest obstacle in the same column, done as
    // two row-major sweeps so that memory is read in order.
    let mut col = vec![0u32; width * height];
    for x in 0..width {
        col[x] = if obstacle[x] { 0 } else { 1 };
    }
    for y in 1..height {
        let (prev, cur) = col.split_at_mut(y * width);
        let prev = &prev[(y - 1) * width..];
        let cur = &mut cur[..width];
        let obs = &obstacle[y * width..(y + 1) * width];
        for x in 0..width {
            cur[x] = if obs[x] { 0 } else { prev[x] + 1 };
        }
    }
    {
        let last = (height - 1) * width;
        for x in 0..width {
            col[last + x] = col[last + x].min(1);
        }
    }
    for y in (0..height - 1).rev() {
        let (cur, next) = col.split_at_mut((y + 1) * width);
        let cur = &mut cur[y * width..];
        let next = &next[..width];
        for x in 0..width {
            cur[x] = cur[x].min(next[x] + 1);
        }
    }
    // Pass 2, rows: lower envelope of parabolas f(p) + (q - p)^2, with virtual obstacles at
    // p = -1 and p = width.
    let mut out = vec![0u64; width * height];
    let n = width + 2;
    let mut f = vec![0i64; n];
    let mut v = vec![0usize; n];
    let mut z = vec![0f64; n + 1];
    for y in 0..height {
        let row = &col[y * width..(y + 1) * width];
        f[0] = 0;
        f[n - 1] = 0;
        for x in 0..width {
            let c = row[x] as i64;
            f[x + 1] = c * c;
        }
        lower_envelope(&f, &mut v, &mut z, &mut out[y * width..(y + 1) * width]);
    }
    out
}

/// 1D squared distance transform of sampled function `f` (index 0 and n-1 are the virtual
/// border obstacles); writes `d[q] = min_p (q - p)^2 + f[p]` for q = 1..n-1 into `out`.
fn lower_envelope(f: &[i64], v: &mut [usize], z: &mut [f64], out: &mut [u64]) {
    let n = f.len();
    let sq = |i: usize| (i as i64) * (i as i64);
    let mut k = 0usize;
    v[0] = 0;
    z[0] = f64::NEG_INFINITY;
    z[1] = f64::INFINITY;
    for q in 1..n {
        let mut s;
        loop {
            let p = v[k];
            s = ((f[q] + sq(q)) - (f[p] + sq(p))) as f64 / (2 * (q as i64 - p as i64)) as f64;
            // z[0] is -inf, so this stops at k = 0 at the latest.
            if s > z[k] {
                break;
            }
            k -= 1;
        }
        k += 1;
        v[k] = q;
        z[k] = s;
        z[k + 1] = f64::INFINITY;
    }
    let mut k = 0usize;
    for q in 1..n - 1 {
        while z[k + 1] < q as f64 {
            k += 1;
        }
        let p = v[k] as i64;
        let d = q as i64 - p;
        out[q - 1] = (d * d + f[v[k]]) as u64;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn brute(obstacle: &[bool], w: usize, h: usize) -> Vec<u64> {
        let mut obs: Vec<(i64, i64)> = Vec::new();
        for y in -1..=h as i64 {
            for x in -1..=w as i64 {
                let outside = x < 0 || y < 0 || x >= w as i64 || y >= h as i64;
                if outside || obstacle[y as usize * w + x as usize] {
                    obs.push((x, y));
                }
            }
        }
        let mut out = vec![0; w * h];
        for y in 0..h {
            for x in 0..w {
                out[y * w + x] = obs
                    .iter()
                    .map(|&(ox, oy)| ((ox - x as i64).pow(2) + (oy - y as i64).pow(2)) as u64)
                    .min()
                    .unwrap();
            }
        }
        out
    }

    #[test]
    fn matches_brute_force_on_random_masks() {
        let mut state = 12345u64;
        for (w, h) in [(1, 1), (1, 7), (7, 1), (13, 9), (32, 17)] {
            for density in [0u64, 5, 30, 90] {
                let mask: Vec<bool> = (0..w * h)
                    .map(|_| {
                        state = state
                            .wrapping_mul(6364136223846793005)
                            .wrapping_add(1442695040888963407);
                        (state >> 33) % 100 < density
                    })
                    .collect();
                assert_eq!(
                    squared_distance_transform(&mask, w, h),
                    brute(&mask, w, h),
                    "{w}x{h} density {density}"
                );
            }
        }
    }
}
