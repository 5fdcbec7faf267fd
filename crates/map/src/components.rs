//! Connected components of a cell mask (8-connectivity, the moves a robot on the grid can make),
//! by union-find over row runs: a floor is a few runs per row, so this touches each cell once
//! to write its label and does the joining on runs.

/// Labels of the 8-connected components of `mask`: 0 for cells outside the mask, 1..=n for
/// the components, numbered in row-major order of their first cell. Returns the labels and the
/// size of each component (index 0 unused).
///
/// ```
/// use mllm_search_map::components::label_components;
/// let mask = [true, false, true,
///             true, false, false,
///             false, false, true];
/// let (labels, sizes) = label_components(&mask, 3, 3);
/// assert_eq!(labels, vec![1, 0, 2, 1, 0, 0, 0, 0, 3]);
/// assert_eq!(sizes, vec![0, 2, 1, 1]);
/// ```
pub fn label_components(mask: &[bool], width: usize, height: usize) -> (Vec<u32>, Vec<usize>) {
    assert_eq!(
        mask.len(),
        width * height,
        "mask size does not match width x height"
    );
    // Runs (row, first column, last column), in row-major order.
    let mut runs: Vec<(u32, u32, u32)> = Vec::new();
    let mut row_start = vec![0usize; height + 1];
    for y in 0..height {
        row_start[y] = runs.len();
        let row = &mask[y * width..(y + 1) * width];
        let mut x = 0;
        while x < width {
            if row[x] {
                let x0 = x;
                while x < width && row[x] {
                    x += 1;
                }
                runs.push((y as u32, x0 as u32, (x - 1) as u32));
            } else {
                x += 1;
            }
        }
    }
    row_start[height] = runs.len();
    let mut parent: Vec<u32> = (0..runs.len() as u32).collect();
    fn find(p: &mut [u32], mut a: u32) -> u32 {
        while p[a as usize] != a {
            p[a as usize] = p[p[a as usize] as usize];
            a = p[a as usize];
        }
        a
    }
    for y in 1..height {
        let (prev, cur) = (
            row_start[y - 1]..row_start[y],
            row_start[y]..row_start[y + 1],
        );
        let mut i = prev.start;
        for j in cur {
            let (_, b0, b1) = runs[j];
            // Skip previous-row runs that end left of this run's reach.
            while i < prev.end && runs[i].2 + 1 < b0 {
                i += 1;
            }
            let mut k = i;
            while k < prev.end && runs[k].1 <= b1 + 1 {
                let (ra, rb) = (find(&mut parent, k as u32), find(&mut parent, j as u32));
                if ra != rb {
                    parent[ra.max(rb) as usize] = ra.min(rb);
                }
                k += 1;
            }
        }
    }
    let mut labels = vec![0u32; mask.len()];
    let mut label_of_root = vec![0u32; runs.len()];
    let mut sizes = vec![0usize];
    for (r, &(y, x0, x1)) in runs.iter().enumerate() {
        let root = find(&mut parent, r as u32) as usize;
        if label_of_root[root] == 0 {
            sizes.push(0);
            label_of_root[root] = (sizes.len() - 1) as u32;
        }
        let l = label_of_root[root];
        sizes[l as usize] += (x1 - x0 + 1) as usize;
        let base = y as usize * width;
        labels[base + x0 as usize..=base + x1 as usize].fill(l);
    }
    (labels, sizes)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flood(mask: &[bool], w: usize, h: usize) -> Vec<u32> {
        let mut labels = vec![0u32; mask.len()];
        let mut next = 0;
        for s in 0..mask.len() {
            if !mask[s] || labels[s] != 0 {
                continue;
            }
            next += 1;
            let mut stack = vec![s];
            labels[s] = next;
            while let Some(i) = stack.pop() {
                let (x, y) = ((i % w) as i64, (i / w) as i64);
                for dy in -1..=1 {
                    for dx in -1..=1 {
                        let (nx, ny) = (x + dx, y + dy);
                        if nx >= 0 && ny >= 0 && nx < w as i64 && ny < h as i64 {
                            let j = ny as usize * w + nx as usize;
                            if mask[j] && labels[j] == 0 {
                                labels[j] = next;
                                stack.push(j);
                            }
                        }
                    }
                }
            }
        }
        labels
    }

    #[test]
    fn agrees_with_flood_fill() {
        let mut state = 7u64;
        for (w, h, density) in [
            (1, 1, 50),
            (17, 9, 40),
            (33, 21, 55),
            (40, 40, 62),
            (5, 60, 50),
        ] {
            let mask: Vec<bool> = (0..w * h)
                .map(|_| {
                    state = state
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    (state >> 33) % 100 < density
                })
                .collect();
            let (labels, sizes) = label_components(&mask, w, h);
            assert_eq!(labels, flood(&mask, w, h), "{w}x{h}");
            assert_eq!(
                sizes.iter().sum::<usize>(),
                mask.iter().filter(|m| **m).count()
            );
        }
    }
}
