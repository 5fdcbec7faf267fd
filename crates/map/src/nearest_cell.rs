//! Exact nearest cell of a mask to a point, by growing square rings (eq. 4's arg min over the
//! safe set, without building a tree over millions of cells).

/// The cell `(x, y)` with `accept(x, y)` true that is nearest (Euclidean, between cell centres)
/// to the continuous cell position `(px, py)`, or `None` if no cell is accepted. Ties go to
/// the first cell in row-major order within the ring that finds them.
///
/// ```
/// use mllm_search_map::nearest_cell::nearest_cell;
/// let safe = |x: usize, y: usize| x >= 7 && y == 2;
/// assert_eq!(nearest_cell(10, 5, (1.5, 2.5), safe), Some((7, 2)));
/// assert_eq!(nearest_cell(10, 5, (1.5, 2.5), |_, _| false), None);
/// ```
pub fn nearest_cell(
    width: usize,
    height: usize,
    (px, py): (f64, f64),
    accept: impl Fn(usize, usize) -> bool,
) -> Option<(usize, usize)> {
    if width == 0 || height == 0 {
        return None;
    }
    let cx = (px.floor() as i64).clamp(0, width as i64 - 1);
    let cy = (py.floor() as i64).clamp(0, height as i64 - 1);
    let d2 = |x: i64, y: i64| (x as f64 + 0.5 - px).powi(2) + (y as f64 + 0.5 - py).powi(2);
    let mut best: Option<((usize, usize), f64)> = None;
    let max_r = width.max(height) as i64;
    for r in 0..=max_r {
        // Every cell in ring r is at least (r - 1) cells from the query cell's boundary.
        if let Some((_, bd)) = best {
            let reach = (r as f64 - 1.0).max(0.0);
            if reach * reach > bd {
                break;
            }
        }
        let (y0, y1) = (cy - r, cy + r);
        let (x0, x1) = (cx - r, cx + r);
        let mut visit = |x: i64, y: i64| {
            if x < 0 || y < 0 || x >= width as i64 || y >= height as i64 {
                return;
            }
            if accept(x as usize, y as usize) {
                let d = d2(x, y);
                if best.is_none_or(|(_, bd)| d < bd) {
                    best = Some(((x as usize, y as usize), d));
                }
            }
        };
        if r == 0 {
            visit(cx, cy);
            continue;
        }
        for x in x0..=x1 {
            visit(x, y0);
            visit(x, y1);
        }
        for y in y0 + 1..y1 {
            visit(x0, y);
            visit(x1, y);
        }
    }
    best.map(|(c, _)| c)
}
