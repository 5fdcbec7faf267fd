//! Bridging waypoints: the fix that makes the waypoint graph connected.
//!
//! A straight reading of TMG (k-means waypoints, edges only between waypoints that see each
//! other within sigma_max) leaves rooms cut off at their doors: the nearest waypoints on the two
//! sides of a door are rarely in line of sight. Here every cell of the reachable safe set is
//! labelled with its geodesically nearest waypoint by one multi-source Dijkstra (a geodesic
//! Voronoi partition), where steps near walls cost more so that paths run through the middle of
//! doors. Where two labels from different graph components touch, the two shortest paths meet:
//! that is a candidate bridge. A minimum spanning tree over components keeps the cheapest
//! bridges, and along each bridge path new waypoints are placed greedily, each at the farthest
//! path cell still in line of sight of the previous one and within sigma_max. Path cells are
//! safe cells, so every new waypoint keeps D >= sigma_min, and consecutive path cells are
//! 8-neighbours, so the placement always advances.

use std::collections::HashMap;

use crate::bresenham::line_is_clear;
use crate::union_find::union;

/// Inputs of a bridging pass, all on the grid (cells, row-major from the bottom).
pub struct BridgeInput<'a> {
    /// Grid width.
    pub width: usize,
    /// Grid height.
    pub height: usize,
    /// Cells the robot can stand on (the reachable safe set).
    pub reachable: &'a [bool],
    /// Cells that block sight (occupied or unknown).
    pub blocked: &'a [bool],
    /// Clearance D in cells.
    pub clearance: &'a [f32],
    /// sigma_min in cells.
    pub sigma_min: f32,
    /// sigma_max in cells.
    pub sigma_max: f32,
    /// Cell of every waypoint.
    pub waypoints: &'a [(usize, usize)],
    /// Graph component of every waypoint.
    pub component: &'a [usize],
}

/// New waypoints (cells) that connect all components, and the bridges used (as waypoint index
/// pairs of the two ends).
#[derive(Debug, Default)]
pub struct Bridges {
    /// Cells of the waypoints to add.
    pub new_waypoints: Vec<(usize, usize)>,
    /// For each bridge: the existing waypoints it joins.
    pub joined: Vec<(usize, usize)>,
}

/// Cheapest meeting of two components: (path cost, cell on one side, cell on the other).
type Candidate = (u64, usize, usize);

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

/// Coarsening factor of the bridge search: blocks of f x f cells, small enough that the
/// representatives of two touching blocks always see each other. They are at most (2f - 1) * sqrt 2
/// cells apart and at least sigma_min from obstacles, so every Bresenham cell between them stays
/// free when (2f - 1) / sqrt 2 + 1 / sqrt 2 < sigma_min.
fn block_factor(sigma_min_cells: f32) -> usize {
    let f = ((sigma_min_cells as f64 - 1.0) * std::f64::consts::SQRT_2 + 1.0) / 2.0 - 0.25;
    (f.floor() as usize).max(1)
}

/// Finds the bridges and the waypoints to place along them.
///
/// The search runs on blocks of f x f cells, each represented by its reachable cell of largest
/// clearance. Waves start from the waypoints of every component but the largest; the largest
/// one's waypoints are targets. The search stops as soon as the bridges found join every
/// component, so the big corridor system is mostly never flooded.
pub fn bridge_components(inp: &BridgeInput) -> Bridges {
    let (fw, fh) = (inp.width, inp.height);
    let ncomp = inp.component.iter().copied().max().map_or(0, |m| m + 1);
    if ncomp < 2 {
        return Bridges::default();
    }
    let f = block_factor(inp.sigma_min);
    let (w, h) = (fw.div_ceil(f), fh.div_ceil(f));
    let n = w * h;
    // Representative fine cell of every block.
    let mut rep = vec![u32::MAX; n];
    for fy in 0..fh {
        let row = fy * fw;
        let brow = (fy / f) * w;
        for fx in 0..fw {
            let c = row + fx;
            if !inp.reachable[c] {
                continue;
            }
            let b = brow + fx / f;
            if rep[b] == u32::MAX || inp.clearance[c] > inp.clearance[rep[b] as usize] {
                rep[b] = c as u32;
            }
        }
    }
    let mut members = vec![0usize; ncomp];
    for &c in inp.component {
        members[c] += 1;
    }
    let largest = (0..ncomp)
        .max_by_key(|&c| (members[c], std::cmp::Reverse(c)))
        .expect("components");
    // Clearance weight: 1 at sigma_min + ramp and beyond, up to 5 right at sigma_min.
    let ramp = (0.5 * inp.sigma_max / 3.0).max(1.0);
    let weight = |b: usize| {
        let d = inp.clearance[rep[b] as usize];
        1 + (4.0 * (1.0 - (d - inp.sigma_min) / ramp).clamp(0.0, 1.0) + 0.5) as u32
    };
    let mut dist = vec![u32::MAX; n];
    let mut src = vec![u32::MAX; n];
    let mut parent = vec![u8::MAX; n];
    // Dial's algorithm: step costs are at most 14 * 5.
    let buckets_len = 14 * 5 + 1;
    let mut buckets: Vec<Vec<u32>> = vec![Vec::new(); buckets_len];
    let mut pending = 0usize;
    for (i, &(x, y)) in inp.waypoints.iter().enumerate() {
        let b = (y / f) * w + x / f;
        if rep[b] == u32::MAX || dist[b] == 0 {
            continue;
        }
        dist[b] = 0;
        src[b] = i as u32;
        if inp.component[i] != largest {
            buckets[0].push(b as u32);
            pending += 1;
        }
    }
    let mut uf: Vec<usize> = (0..ncomp).collect();
    let mut sets = ncomp;
    let mut best: HashMap<(usize, usize), Candidate> = HashMap::new();
    let mut d = 0u32;
    while pending > 0 && sets > 1 {
        let slot = d as usize % buckets_len;
        while let Some(c) = buckets[slot].pop() {
            pending -= 1;
            let c = c as usize;
            if dist[c] != d {
                continue;
            }
            let (x, y) = ((c % w) as i64, (c / w) as i64);
            let comp_c = inp.component[src[c] as usize];
            for (k, &(dx, dy, base)) in DIRS.iter().enumerate() {
                let (nx, ny) = (x + dx, y + dy);
                if nx < 0 || ny < 0 || nx >= w as i64 || ny >= h as i64 {
                    continue;
                }
                let j = ny as usize * w + nx as usize;
                if rep[j] == u32::MAX {
                    continue;
                }
                let step = base * weight(j);
                if src[j] != u32::MAX {
                    let comp_j = inp.component[src[j] as usize];
                    if comp_j != comp_c {
                        // Two shortest paths meet here: a candidate bridge.
                        let cost = d as u64 + step as u64 + dist[j] as u64;
                        let key = (comp_c.min(comp_j), comp_c.max(comp_j));
                        let (a, b) = if comp_c < comp_j { (c, j) } else { (j, c) };
                        let e = best.entry(key).or_insert((u64::MAX, 0, 0));
                        if (cost, a, b) < *e {
                            *e = (cost, a, b);
                        }
                        if union(&mut uf, comp_c, comp_j) {
                            sets -= 1;
                        }
                        continue;
                    }
                }
                let nd = d + step;
                if nd < dist[j] {
                    dist[j] = nd;
                    src[j] = src[c];
                    parent[j] = k as u8;
                    buckets[nd as usize % buckets_len].push(j as u32);
                    pending += 1;
                }
            }
        }
        d += 1;
    }
    tracing::debug!(
        levels = d,
        pairs = best.len(),
        block = f,
        "bridge search done"
    );
    // Kruskal over the candidates.
    let mut candidates: Vec<((usize, usize), Candidate)> = best.into_iter().collect();
    candidates.sort_by_key(|&(key, (cost, a, b))| (cost, key, a, b));
    let mut uf: Vec<usize> = (0..ncomp).collect();
    let mut out = Bridges::default();
    let to_cell = |c: usize| (c % fw, c / fw);
    for ((ca, cb), (_, a, b)) in candidates {
        if !union(&mut uf, ca, cb) {
            continue;
        }
        let trace = |mut c: usize| {
            let mut blocks = vec![c];
            while parent[c] != u8::MAX {
                let (dx, dy, _) = DIRS[parent[c] as usize];
                let (x, y) = ((c % w) as i64 - dx, (c / w) as i64 - dy);
                c = y as usize * w + x as usize;
                blocks.push(c);
            }
            blocks
        };
        let (wa, wb) = (src[a] as usize, src[b] as usize);
        let mut cells = vec![inp.waypoints[wa]];
        let mut blocks = trace(a);
        blocks.reverse();
        blocks.extend(trace(b));
        cells.extend(blocks.iter().map(|&blk| to_cell(rep[blk] as usize)));
        cells.push(inp.waypoints[wb]);
        cells.dedup();
        out.new_waypoints.extend(place_along(&cells, inp));
        out.joined.push((wa, wb));
    }
    out
}

/// Greedy placement along a path from one waypoint (first cell) to another (last cell).
fn place_along(path: &[(usize, usize)], inp: &BridgeInput) -> Vec<(usize, usize)> {
    let within = |a: (usize, usize), b: (usize, usize)| {
        let d2 = (a.0 as f64 - b.0 as f64).powi(2) + (a.1 as f64 - b.1 as f64).powi(2);
        d2 <= (inp.sigma_max as f64).powi(2) && line_is_clear(inp.blocked, inp.width, a, b)
    };
    let last = path.len() - 1;
    let mut anchor = 0usize;
    let mut placed = Vec::new();
    // Consecutive path cells always see each other (touching blocks, see `block_factor`), so
    // every step advances.
    while !within(path[anchor], path[last]) {
        let mut next = anchor + 1;
        while next < last && within(path[anchor], path[next + 1]) {
            next += 1;
        }
        placed.push(path[next]);
        anchor = next;
    }
    placed
}
