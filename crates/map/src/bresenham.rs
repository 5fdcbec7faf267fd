//! Bresenham's line algorithm [40], used to check that an edge between two waypoints crosses
//! no obstacle.

/// Calls `visit(x, y)` for every cell of the Bresenham line from `a` to `b` (both included),
/// stopping early and returning `false` as soon as `visit` does.
///
/// ```
/// use mllm_search_map::bresenham::line;
/// let mut cells = Vec::new();
/// line((0, 0), (4, 2), |x, y| { cells.push((x, y)); true });
/// assert_eq!(cells, vec![(0, 0), (1, 1), (2, 1), (3, 2), (4, 2)]);
/// ```
pub fn line(a: (i64, i64), b: (i64, i64), mut visit: impl FnMut(i64, i64) -> bool) -> bool {
    let (mut x, mut y) = a;
    let dx = (b.0 - a.0).abs();
    let dy = -(b.1 - a.1).abs();
    let sx = if a.0 < b.0 { 1 } else { -1 };
    let sy = if a.1 < b.1 { 1 } else { -1 };
    let mut err = dx + dy;
    loop {
        if !visit(x, y) {
            return false;
        }
        if (x, y) == b {
            return true;
        }
        let e2 = 2 * err;
        if e2 >= dy {
            err += dy;
            x += sx;
        }
        if e2 <= dx {
            err += dx;
            y += sy;
        }
    }
}

/// True if no cell on the Bresenham line between two cells is blocked in the row-major
/// `blocked` mask of width `width` (cells off the mask count as blocked).
///
/// ```
/// use mllm_search_map::bresenham::line_is_clear;
/// // 3 x 3 with the centre blocked.
/// let blocked = [false, false, false, false, true, false, false, false, false];
/// assert!(!line_is_clear(&blocked, 3, (0, 0), (2, 2)));
/// assert!(line_is_clear(&blocked, 3, (0, 0), (2, 0)));
/// ```
pub fn line_is_clear(blocked: &[bool], width: usize, a: (usize, usize), b: (usize, usize)) -> bool {
    // Bresenham breaks ties by direction; always trace from the smaller cell so that the answer
    // for (a, b) and (b, a) is the same.
    let (a, b) = if (a.1, a.0) <= (b.1, b.0) {
        (a, b)
    } else {
        (b, a)
    };
    let height = blocked.len() / width.max(1);
    line(
        (a.0 as i64, a.1 as i64),
        (b.0 as i64, b.1 as i64),
        |x, y| {
            x >= 0
                && y >= 0
                && (x as usize) < width
                && (y as usize) < height
                && !blocked[y as usize * width + x as usize]
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_of_sight_is_symmetric() {
        let mut state = 99u64;
        let blocked: Vec<bool> = (0..40 * 40)
            .map(|_| {
                state = state.wrapping_mul(6364136223846793005).wrapping_add(1);
                (state >> 33).is_multiple_of(7)
            })
            .collect();
        for a in [(0, 0), (3, 17), (39, 2), (20, 20)] {
            for b in [(5, 6), (38, 39), (1, 30), (21, 2)] {
                assert_eq!(
                    line_is_clear(&blocked, 40, a, b),
                    line_is_clear(&blocked, 40, b, a)
                );
            }
        }
    }

    #[test]
    fn symmetric_endpoints_and_eight_connected() {
        for &(a, b) in &[
            ((0, 0), (7, 3)),
            ((5, 5), (-3, 2)),
            ((0, 0), (0, -6)),
            ((2, 9), (9, 2)),
        ] {
            let mut cells = Vec::new();
            line(a, b, |x, y| {
                cells.push((x, y));
                true
            });
            assert_eq!(cells.first(), Some(&a));
            assert_eq!(cells.last(), Some(&b));
            for w in cells.windows(2) {
                assert!((w[0].0 - w[1].0).abs() <= 1 && (w[0].1 - w[1].1).abs() <= 1);
            }
            let n = (b.0 - a.0).abs().max((b.1 - a.1).abs()) as usize + 1;
            assert_eq!(cells.len(), n);
        }
    }
}
