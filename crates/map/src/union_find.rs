//! Disjoint sets with path halving: the joining step of components, bridges and graph checks.

/// Root of `a` in the parent array `uf`, halving paths on the way.
///
/// ```
/// use mllm_search_map::union_find::{find, union};
/// let mut uf: Vec<usize> = (0..4).collect();
/// assert!(union(&mut uf, 0, 1));
/// assert!(!union(&mut uf, 1, 0));
/// assert_eq!(find(&mut uf, 1), find(&mut uf, 0));
/// assert_ne!(find(&mut uf, 2), find(&mut uf, 0));
/// ```
pub fn find(uf: &mut [usize], mut a: usize) -> usize {
    while uf[a] != a {
        uf[a] = uf[uf[a]];
        a = uf[a];
    }
    a
}

/// Joins the sets of `a` and `b` (the smaller root becomes the parent, so results do not depend
/// on argument order); true if they were apart.
pub fn union(uf: &mut [usize], a: usize, b: usize) -> bool {
    let (ra, rb) = (find(uf, a), find(uf, b));
    if ra == rb {
        return false;
    }
    uf[ra.max(rb)] = ra.min(rb);
    true
}
