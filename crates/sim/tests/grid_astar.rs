//! The flat-array grid A* finds paths as short as pathfinding's generic A* on random grids, and
//! only through free cells with 8-connected steps.

use mllm_search_sim::grid_astar::{Scratch, astar};

fn cost(path: &[usize], w: usize) -> u32 {
    path.windows(2)
        .map(|p| {
            if (p[0] % w != p[1] % w) && (p[0] / w != p[1] / w) {
                14
            } else {
                10
            }
        })
        .sum()
}

#[test]
fn matches_generic_astar_on_random_grids() {
    let mut state = 42u64;
    let mut scratch = Scratch::default();
    for (w, h, density) in [(10usize, 10usize, 20u64), (30, 20, 30), (25, 25, 40)] {
        for trial in 0..20 {
            let free: Vec<bool> = (0..w * h)
                .map(|_| {
                    state = state
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    (state >> 33) % 100 >= density
                })
                .collect();
            let (s, g) = ((trial * 7) % (w * h), (w * h - 1 - trial * 3) % (w * h));
            let ours = astar(&free, w, h, s, g, &mut scratch);
            let theirs = if free[s] && free[g] {
                pathfinding::prelude::astar(
                    &s,
                    |&i| {
                        let (x, y) = ((i % w) as i64, (i / w) as i64);
                        let mut v = Vec::new();
                        for (dx, dy, c) in [
                            (1, 0, 10u32),
                            (-1, 0, 10),
                            (0, 1, 10),
                            (0, -1, 10),
                            (1, 1, 14),
                            (-1, 1, 14),
                            (1, -1, 14),
                            (-1, -1, 14),
                        ] {
                            let (nx, ny) = (x + dx, y + dy);
                            if nx >= 0
                                && ny >= 0
                                && nx < w as i64
                                && ny < h as i64
                                && free[ny as usize * w + nx as usize]
                            {
                                v.push((ny as usize * w + nx as usize, c));
                            }
                        }
                        v
                    },
                    |_| 0,
                    |&i| i == g,
                )
            } else {
                None
            };
            assert_eq!(ours.is_some(), theirs.is_some(), "{w}x{h} trial {trial}");
            if let (Some(p), Some((_, c))) = (ours, theirs) {
                assert_eq!(cost(&p, w), c, "{w}x{h} trial {trial}");
                assert!(p.iter().all(|&i| free[i]));
                assert!(
                    p.windows(2)
                        .all(|q| ((q[0] % w) as i64 - (q[1] % w) as i64).abs() <= 1
                            && ((q[0] / w) as i64 - (q[1] / w) as i64).abs() <= 1)
                );
            }
        }
    }
}
