//! A* on an 8-connected boolean grid with flat arrays (no hash maps): the routing inner loop of
//! the simulator, where a generic A* over closures and hash maps costs milliseconds per route.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// Shortest 8-connected path of free cells from `start` to `goal` (row-major indices), with
/// octile costs (10 straight, 14 diagonal) and the octile distance as heuristic; `None` if the
/// goal cannot be reached. Reuse `scratch` across calls to avoid reallocating.
///
/// ```
/// use mllm_search_sim::grid_astar::{astar, Scratch};
/// // 4 x 3 grid with a wall in column 1 except the top row.
/// let free = [true, false, true, true,
///             true, false, true, true,
///             true, true,  true, true];
/// let mut s = Scratch::default();
/// let path = astar(&free, 4, 3, 0, 3, &mut s).unwrap();
/// assert_eq!(path.first(), Some(&0));
/// assert_eq!(path.last(), Some(&3));
/// assert!(path.contains(&9)); // through the gap
/// ```
pub fn astar(
    free: &[bool],
    width: usize,
    height: usize,
    start: usize,
    goal: usize,
    scratch: &mut Scratch,
) -> Option<Vec<usize>> {
    let n = width * height;
    if start >= n || goal >= n || !free[start] || !free[goal] {
        return None;
    }
    scratch.reset(n);
    let (gx, gy) = ((goal % width) as i64, (goal / width) as i64);
    let h = |i: usize| {
        let (dx, dy) = (
            ((i % width) as i64 - gx).abs(),
            ((i / width) as i64 - gy).abs(),
        );
        (10 * dx.max(dy) + 4 * dx.min(dy)) as u32
    };
    let mut open = BinaryHeap::new();
    scratch.g[start] = 0;
    scratch.stamp[start] = scratch.epoch;
    open.push(Reverse((h(start), 0u32, start as u32)));
    const DIRS: [(i64, i64, u32); 8] = [
        (1, 0, 10),
        (-1, 0, 10),
        (0, 1, 10),
        (0, -1, 10),
        (1, 1, 14),
        (-1, 1, 14),
        (1, -1, 14),
        (-1, -1, 14),
    ];
    while let Some(Reverse((_, g, i))) = open.pop() {
        let i = i as usize;
        if i == goal {
            let mut path = vec![goal];
            let mut c = goal;
            while c != start {
                c = scratch.parent[c] as usize;
                path.push(c);
            }
            path.reverse();
            return Some(path);
        }
        if g > scratch.g[i] {
            continue;
        }
        let (x, y) = ((i % width) as i64, (i / width) as i64);
        for &(dx, dy, c) in &DIRS {
            let (nx, ny) = (x + dx, y + dy);
            if nx < 0 || ny < 0 || nx >= width as i64 || ny >= height as i64 {
                continue;
            }
            let j = ny as usize * width + nx as usize;
            if !free[j] {
                continue;
            }
            let ng = g + c;
            if scratch.stamp[j] != scratch.epoch || ng < scratch.g[j] {
                scratch.stamp[j] = scratch.epoch;
                scratch.g[j] = ng;
                scratch.parent[j] = i as u32;
                open.push(Reverse((ng + h(j), ng, j as u32)));
            }
        }
    }
    None
}

/// Reusable per-cell arrays; an epoch counter marks which entries are current, so a new search
/// does not clear them.
#[derive(Default)]
pub struct Scratch {
    g: Vec<u32>,
    parent: Vec<u32>,
    stamp: Vec<u32>,
    epoch: u32,
}

impl Scratch {
    fn reset(&mut self, n: usize) {
        if self.g.len() != n {
            self.g = vec![u32::MAX; n];
            self.parent = vec![0; n];
            self.stamp = vec![0; n];
            self.epoch = 0;
        }
        self.epoch = self.epoch.wrapping_add(1);
        if self.epoch == 0 {
            self.stamp.fill(0);
            self.epoch = 1;
        }
    }
}
