//! Topological Map Generation (TMG): the waypoint graph M_top = (V, E) of section IV-A-2.
//!
//! 1. Distance transform D (eq. 3) of the occupancy grid; occupied and unknown cells and the
//!    map border are obstacles.
//! 2. Safe points: free cells with D >= sigma_min. The robot's reachable space is the
//!    8-connected component of the safe set holding the start (or the largest one); other
//!    components are pockets the robot cannot reach, reported in the summary.
//! 3. k-means (k-means++ initialisation, seeded) over the reachable safe points.
//! 4. Every centre with D < sigma_min, or outside the reachable space, moves to the nearest
//!    reachable safe point (eq. 4).
//! 5. Every region polygon that has reachable safe cells but no waypoint gets one at its
//!    point of largest clearance, so that every room can be searched.
//! 6. Edges: neighbours within sigma_max from a KD-tree, kept when the Bresenham line between
//!    them crosses no occupied or unknown cell.
//! 7. If the graph is in pieces, bridging waypoints are placed along clearance-weighted
//!    geodesics through doors and narrow passages (see [`crate::bridge`]).
//! 8. Waypoints are tagged with the region containing them and numbered 1..N in reading order
//!    (top to bottom in 3 m bands, then left to right) so numbers are easy to find on the image.

use std::time::Instant;

use kiddo::{ImmutableKdTree, SquaredEuclidean};
use serde::{Deserialize, Serialize};

use crate::bresenham::line_is_clear;
use crate::bridge::{BridgeInput, bridge_components};
use crate::components::label_components;
use crate::edt::distance_transform;
use crate::error::MapError;
use crate::grid::{GridGeometry, OccupancyGrid};
use crate::kmeans::kmeans;
use crate::nearest_cell::nearest_cell;
use crate::regions::{Region, region_at};
use crate::union_find::{find, union};

/// Parameters of the waypoint-graph build; every field has a default, so a config file may
/// give only the ones it changes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TmgParams {
    /// sigma_min: least clearance of a waypoint, metres (about the robot's circumscribed
    /// radius; a Jackal is 0.51 m x 0.43 m, so 0.35 m).
    pub sigma_min: f64,
    /// sigma_max: longest edge, metres.
    pub sigma_max: f64,
    /// Number of k-means waypoints; `None` derives it from the reachable safe area.
    pub k: Option<usize>,
    /// Safe area per waypoint when `k` is derived, square metres.
    pub area_per_waypoint: f64,
    /// Seed of k-means++.
    pub seed: u64,
    /// Cap on Lloyd iterations.
    pub max_iterations: usize,
    /// Cap on the number of safe points k-means sees; above it, safe cells are taken on a
    /// regular lattice (every s-th cell in x and y), which keeps large maps fast.
    pub max_samples: usize,
    /// A world point in the space the robot must reach (its start); `None` takes the largest
    /// connected part of the safe set.
    pub start: Option<[f64; 2]>,
    /// Waypoints closer than this (metres) are thinned where the graph stays connected and every
    /// region keeps a waypoint, so that numbered markers do not sit on top of each other.
    pub min_spacing: f64,
}

impl Default for TmgParams {
    fn default() -> TmgParams {
        TmgParams {
            sigma_min: 0.35,
            sigma_max: 3.0,
            k: None,
            area_per_waypoint: 5.0,
            seed: 0,
            max_iterations: 30,
            max_samples: 100_000,
            start: None,
            min_spacing: 1.0,
        }
    }
}

/// How a waypoint came to be, so users can see what the fixes added.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WaypointSource {
    /// A k-means centre that was already safe.
    Kmeans,
    /// A k-means centre moved to the nearest safe point (eq. 4).
    Snapped,
    /// Added so that a region polygon has a waypoint.
    Region,
    /// Added on a bridge path through a door or narrow passage.
    Bridge,
}

/// A node w_i of the waypoint graph.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Waypoint {
    /// Number shown on the map ("1", "2", ...), 1-based.
    pub id: usize,
    /// World x, metres.
    pub x: f64,
    /// World y, metres.
    pub y: f64,
    /// Grid cell `[column, row]`, row 0 at the bottom.
    pub cell: [usize; 2],
    /// Id of the region containing it, if any (corridors have none).
    pub region: Option<String>,
    /// Clearance D, metres.
    pub clearance: f64,
    /// Where it came from.
    pub source: WaypointSource,
}

/// An undirected edge of the waypoint graph.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Edge {
    /// Smaller waypoint id.
    pub a: usize,
    /// Larger waypoint id.
    pub b: usize,
    /// Straight-line length, metres.
    pub length: f64,
}

/// What the build did, for the summary a user reads and the tests check.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BuildSummary {
    /// Free area of the map, m^2.
    pub free_area_m2: f64,
    /// Area of all safe cells, m^2.
    pub safe_area_m2: f64,
    /// Area of the reachable safe space the waypoints cover, m^2.
    pub reachable_area_m2: f64,
    /// Connected parts of the safe set the robot cannot reach (no waypoints there).
    pub pockets: usize,
    /// Their total area, m^2.
    pub pocket_area_m2: f64,
    /// k used for k-means.
    pub k: usize,
    /// Safe points given to k-means.
    pub kmeans_samples: usize,
    /// Lloyd iterations run.
    pub kmeans_iterations: usize,
    /// Centres moved by eq. 4.
    pub snapped: usize,
    /// Waypoints added for regions without one.
    pub region_waypoints: usize,
    /// Waypoints added on bridges.
    pub bridge_waypoints: usize,
    /// Bridges built.
    pub bridges: usize,
    /// Connected components of the plain line-of-sight graph, before bridging.
    pub components_before_bridging: usize,
    /// Waypoints removed for standing closer than `min_spacing` to another.
    pub thinned: usize,
    /// Connected components of the final graph (1 unless something is badly wrong).
    pub components: usize,
    /// Total waypoints.
    pub waypoints: usize,
    /// Total edges.
    pub edges: usize,
    /// Regions with no reachable safe cell (and so no waypoint).
    pub unreachable_regions: Vec<String>,
    /// Wall-clock milliseconds of the build (informational).
    pub build_ms: f64,
    /// Milliseconds since the start at the end of each stage (informational).
    pub stage_ms: Vec<(String, f64)>,
}

/// The topological waypoint map M_top with its regions: what planners and the renderer use.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WaypointGraph {
    /// Geometry of the grid the graph was built on.
    pub geometry: GridGeometry,
    /// Parameters used.
    pub params: TmgParams,
    /// Search regions.
    pub regions: Vec<Region>,
    /// Nodes, index i holds id i + 1.
    pub waypoints: Vec<Waypoint>,
    /// Edges.
    pub edges: Vec<Edge>,
    /// What the build did.
    pub summary: BuildSummary,
}

impl WaypointGraph {
    /// Waypoint by its 1-based id.
    pub fn waypoint(&self, id: usize) -> Option<&Waypoint> {
        id.checked_sub(1).and_then(|i| self.waypoints.get(i))
    }

    /// Adjacency lists by index (id - 1).
    pub fn adjacency(&self) -> Vec<Vec<usize>> {
        let mut adj = vec![Vec::new(); self.waypoints.len()];
        for e in &self.edges {
            adj[e.a - 1].push(e.b - 1);
            adj[e.b - 1].push(e.a - 1);
        }
        adj
    }

    /// Number of connected components.
    pub fn component_count(&self) -> usize {
        let (_, n) = graph_components(
            self.waypoints.len(),
            self.edges.iter().map(|e| (e.a - 1, e.b - 1)),
        );
        n
    }

    /// True if `a` and `b` (ids) are joined by an edge: eq. 9's feasibility test.
    pub fn has_edge(&self, a: usize, b: usize) -> bool {
        let (a, b) = (a.min(b), a.max(b));
        self.edges.iter().any(|e| e.a == a && e.b == b)
    }
}

/// Connected components of an undirected graph by union-find: component index per node and
/// the number of components.
pub fn graph_components(
    n: usize,
    edges: impl IntoIterator<Item = (usize, usize)>,
) -> (Vec<usize>, usize) {
    let mut uf: Vec<usize> = (0..n).collect();
    for (a, b) in edges {
        union(&mut uf, a, b);
    }
    let mut label = vec![usize::MAX; n];
    let mut comp = vec![0; n];
    let mut count = 0;
    for (i, c) in comp.iter_mut().enumerate() {
        let r = find(&mut uf, i);
        if label[r] == usize::MAX {
            label[r] = count;
            count += 1;
        }
        *c = label[r];
    }
    (comp, count)
}

/// Builds the waypoint graph of `grid` with `regions` (may be empty).
pub fn build_waypoint_graph(
    grid: &OccupancyGrid,
    regions: &[Region],
    params: &TmgParams,
) -> Result<WaypointGraph, MapError> {
    let t0 = Instant::now();
    let mut stages: Vec<(String, f64)> = Vec::new();
    check_params(params)?;
    let g = grid.geometry;
    let (w, h) = (g.width, g.height);
    let res = g.resolution;
    let cell_area = res * res;
    let blocked = grid.obstacle_mask();
    let free_cells = blocked.iter().filter(|b| !**b).count();
    if free_cells == 0 {
        return Err(MapError::Build("the map has no free cell: nothing to build a waypoint graph on (is the image inverted? try `negate: 1`)".into()));
    }
    let clearance = distance_transform(&blocked, w, h);
    summary_stage(&mut stages, "edt", t0);
    let smin_cells = (params.sigma_min / res) as f32;
    let safe: Vec<bool> = blocked
        .iter()
        .zip(&clearance)
        .map(|(&b, &d)| !b && d >= smin_cells)
        .collect();
    let safe_cells = safe.iter().filter(|s| **s).count();
    if safe_cells == 0 {
        let best = clearance.iter().cloned().fold(0.0f32, f32::max) as f64 * res;
        return Err(MapError::Build(format!(
            "no cell is sigma_min = {} m away from obstacles (the largest clearance on this map is {best:.2} m); lower sigma_min",
            params.sigma_min
        )));
    }
    // Reachable space: the safe component holding the start, or the largest.
    let (labels, sizes) = label_components(&safe, w, h);
    let chosen = match params.start {
        Some([sx, sy]) => {
            let (fx, fy) = g.world_to_cell_f(sx, sy);
            let (cx, cy) = nearest_cell(w, h, (fx, fy), |x, y| safe[y * w + x])
                .expect("safe set is not empty");
            labels[cy * w + cx]
        }
        None => (1..sizes.len())
            .max_by_key(|&l| (sizes[l], std::cmp::Reverse(l)))
            .expect("one component") as u32,
    };
    let reachable: Vec<bool> = labels.iter().map(|&l| l == chosen).collect();
    summary_stage(&mut stages, "components", t0);
    let reach_cells = sizes[chosen as usize];
    let mut summary = BuildSummary {
        free_area_m2: free_cells as f64 * cell_area,
        safe_area_m2: safe_cells as f64 * cell_area,
        reachable_area_m2: reach_cells as f64 * cell_area,
        pockets: sizes.len() - 2,
        pocket_area_m2: (safe_cells - reach_cells) as f64 * cell_area,
        ..BuildSummary::default()
    };
    // k-means over reachable safe points (on a lattice if there are very many).
    let k = match params.k {
        Some(k) => k,
        None => ((summary.reachable_area_m2 / params.area_per_waypoint).round() as usize).max(1),
    };
    if k > reach_cells {
        return Err(MapError::Build(format!(
            "k = {k} is larger than the number of reachable safe points ({reach_cells}); lower k or sigma_min"
        )));
    }
    // About a dozen lattice samples per cluster place a centre within a fraction of a waypoint
    // spacing of where all safe cells would.
    let target = (10 * k).clamp(2_000, params.max_samples.max(2_000));
    let mut stride = ((reach_cells as f64 / target as f64).sqrt().floor() as usize).max(1);
    let samples = loop {
        let mut pts = Vec::new();
        for y in (0..h).step_by(stride) {
            for x in (0..w).step_by(stride) {
                if reachable[y * w + x] {
                    let (wx, wy) = g.cell_to_world(x, y);
                    pts.push([wx, wy]);
                }
            }
        }
        if pts.len() >= k || stride == 1 {
            break pts;
        }
        stride = (stride / 2).max(1);
    };
    summary.k = k;
    summary.kmeans_samples = samples.len();
    let km = kmeans(&samples, k, params.seed, params.max_iterations);
    summary_stage(&mut stages, "kmeans", t0);
    summary.kmeans_iterations = km.iterations;
    // Eq. 4: snap unsafe centres to the nearest reachable safe point.
    let mut cells: Vec<((usize, usize), WaypointSource)> = Vec::with_capacity(k);
    for c in &km.centroids {
        let (fx, fy) = g.world_to_cell_f(c[0], c[1]);
        let here = g
            .world_to_cell(c[0], c[1])
            .filter(|&(x, y)| reachable[y * w + x]);
        let (cell, source) = match here {
            Some(cell) => (cell, WaypointSource::Kmeans),
            None => {
                summary.snapped += 1;
                let cell = nearest_cell(w, h, (fx, fy), |x, y| reachable[y * w + x])
                    .expect("reachable set is not empty");
                (cell, WaypointSource::Snapped)
            }
        };
        cells.push((cell, source));
    }
    cells.sort_by_key(|&((x, y), _)| (y, x));
    cells.dedup_by_key(|&mut (c, _)| c);
    // Every region polygon with reachable safe space gets a waypoint.
    let mut unreachable = Vec::new();
    for r in regions {
        let mut any = false;
        for poly in &r.polygons {
            let has_wp = cells.iter().any(|&((x, y), _)| {
                let (wx, wy) = g.cell_to_world(x, y);
                poly.contains(wx, wy)
            });
            let mut best: Option<((usize, usize), f32)> = None;
            poly.for_each_cell(&g, |x, y| {
                let i = y * w + x;
                if reachable[i] && best.is_none_or(|(_, d)| clearance[i] > d) {
                    best = Some(((x, y), clearance[i]));
                }
            });
            if let Some((cell, _)) = best {
                any = true;
                if !has_wp {
                    cells.push((cell, WaypointSource::Region));
                    summary.region_waypoints += 1;
                }
            }
        }
        if !any {
            unreachable.push(r.id.clone());
        }
    }
    summary.unreachable_regions = unreachable;
    summary_stage(&mut stages, "regions", t0);
    // Edges, then bridges until connected.
    let smax_cells = params.sigma_max / res;
    let mut edges = line_of_sight_edges(
        &cells.iter().map(|c| c.0).collect::<Vec<_>>(),
        &blocked,
        w,
        smax_cells,
    );
    let (mut comp, mut ncomp) =
        graph_components(cells.len(), edges.iter().map(|&(a, b, _)| (a, b)));
    summary.components_before_bridging = ncomp;
    summary_stage(&mut stages, "edges", t0);
    for _round in 0..4 {
        if ncomp <= 1 {
            break;
        }
        let wp_cells: Vec<(usize, usize)> = cells.iter().map(|c| c.0).collect();
        let bridges = bridge_components(&BridgeInput {
            width: w,
            height: h,
            reachable: &reachable,
            blocked: &blocked,
            clearance: &clearance,
            sigma_min: smin_cells,
            sigma_max: smax_cells as f32,
            waypoints: &wp_cells,
            component: &comp,
        });
        tracing::debug!(
            round = _round,
            ms = t0.elapsed().as_secs_f64() * 1e3,
            joined = bridges.joined.len(),
            new = bridges.new_waypoints.len(),
            "bridged"
        );
        summary.bridges += bridges.joined.len();
        summary.bridge_waypoints += bridges.new_waypoints.len();
        for c in bridges.new_waypoints {
            if !cells.iter().any(|&(e, _)| e == c) {
                cells.push((c, WaypointSource::Bridge));
            }
        }
        edges = line_of_sight_edges(
            &cells.iter().map(|c| c.0).collect::<Vec<_>>(),
            &blocked,
            w,
            smax_cells,
        );
        (comp, ncomp) = graph_components(cells.len(), edges.iter().map(|&(a, b, _)| (a, b)));
        tracing::debug!(
            round = _round,
            ms = t0.elapsed().as_secs_f64() * 1e3,
            ncomp,
            "edges after bridging"
        );
    }
    summary_stage(&mut stages, "bridging", t0);
    if ncomp == 1 && params.min_spacing > 0.0 {
        let keep = thin(&cells, &edges, regions, &g, params.min_spacing / res);
        summary.thinned = cells.len() - keep.iter().filter(|k| **k).count();
        if summary.thinned > 0 {
            let mut remap = vec![usize::MAX; cells.len()];
            let mut kept = Vec::with_capacity(cells.len());
            for (i, c) in cells.iter().enumerate() {
                if keep[i] {
                    remap[i] = kept.len();
                    kept.push(*c);
                }
            }
            cells = kept;
            edges = edges
                .into_iter()
                .filter(|&(a, b, _)| keep[a] && keep[b])
                .map(|(a, b, l)| (remap[a], remap[b], l))
                .collect();
            (_, ncomp) = graph_components(cells.len(), edges.iter().map(|&(a, b, _)| (a, b)));
        }
        summary_stage(&mut stages, "thinning", t0);
    }
    summary.components = ncomp;
    // Number in reading order.
    let ymax = g.cell_to_world(0, h - 1).1;
    let band = 3.0;
    let mut order: Vec<usize> = (0..cells.len()).collect();
    let key = |i: usize| {
        let (x, y) = g.cell_to_world(cells[i].0.0, cells[i].0.1);
        (
            ((ymax - y) / band).floor() as i64,
            (x / res).round() as i64,
            cells[i].0.1,
        )
    };
    order.sort_by_key(|&i| key(i));
    let mut new_index = vec![0; cells.len()];
    for (rank, &i) in order.iter().enumerate() {
        new_index[i] = rank;
    }
    let waypoints: Vec<Waypoint> = order
        .iter()
        .enumerate()
        .map(|(rank, &i)| {
            let ((cx, cy), source) = cells[i];
            let (x, y) = g.cell_to_world(cx, cy);
            Waypoint {
                id: rank + 1,
                x,
                y,
                cell: [cx, cy],
                region: region_at(regions, x, y).map(|r| regions[r].id.clone()),
                clearance: clearance[cy * w + cx] as f64 * res,
                source,
            }
        })
        .collect();
    let mut edges: Vec<Edge> = edges
        .into_iter()
        .map(|(a, b, len)| {
            let (a, b) = (new_index[a] + 1, new_index[b] + 1);
            Edge {
                a: a.min(b),
                b: a.max(b),
                length: len * res,
            }
        })
        .collect();
    edges.sort_by_key(|e| (e.a, e.b));
    summary.waypoints = waypoints.len();
    summary.edges = edges.len();
    summary.build_ms = t0.elapsed().as_secs_f64() * 1e3;
    summary.stage_ms = stages;
    Ok(WaypointGraph {
        geometry: g,
        params: params.clone(),
        regions: regions.to_vec(),
        waypoints,
        edges,
        summary,
    })
}

/// Which waypoints to keep when thinning pairs closer than `min_cells`: the closest pairs first,
/// dropping the less fundamental one (bridge, then snapped, then k-means, then region waypoints)
/// when the rest stays connected and every region polygon that had a waypoint still has one.
fn thin(
    cells: &[((usize, usize), WaypointSource)],
    edges: &[(usize, usize, f64)],
    regions: &[Region],
    g: &GridGeometry,
    min_cells: f64,
) -> Vec<bool> {
    let n = cells.len();
    let mut keep = vec![true; n];
    let pts: Vec<(usize, usize)> = cells.iter().map(|c| c.0).collect();
    let mut close: Vec<(f64, usize, usize)> = Vec::new();
    if n >= 2 {
        let fp: Vec<[f64; 2]> = pts.iter().map(|&(x, y)| [x as f64, y as f64]).collect();
        let tree: ImmutableKdTree<f64, 2> =
            ImmutableKdTree::new_from_slice(&fp).expect("finite points");
        for (i, p) in fp.iter().enumerate() {
            for nn in tree
                .query(p)
                .within::<SquaredEuclidean<f64>>(min_cells * min_cells)
                .execute()
            {
                let j = nn.item as usize;
                if j > i && nn.distance < min_cells * min_cells {
                    close.push((nn.distance.sqrt(), i, j));
                }
            }
        }
    }
    if close.is_empty() {
        return keep;
    }
    close.sort_by(|a, b| a.0.total_cmp(&b.0).then((a.1, a.2).cmp(&(b.1, b.2))));
    // Polygons each waypoint is inside, to keep region coverage.
    let polys: Vec<&crate::polygon::Polygon> =
        regions.iter().flat_map(|r| r.polygons.iter()).collect();
    let inside: Vec<Vec<usize>> = pts
        .iter()
        .map(|&(x, y)| {
            let (wx, wy) = g.cell_to_world(x, y);
            polys
                .iter()
                .enumerate()
                .filter(|(_, p)| p.contains(wx, wy))
                .map(|(k, _)| k)
                .collect()
        })
        .collect();
    let mut per_poly = vec![0usize; polys.len()];
    for v in &inside {
        for &k in v {
            per_poly[k] += 1;
        }
    }
    let rank = |s: WaypointSource| match s {
        WaypointSource::Bridge => 0,
        WaypointSource::Snapped => 1,
        WaypointSource::Kmeans => 2,
        WaypointSource::Region => 3,
    };
    for (_, i, j) in close {
        if !keep[i] || !keep[j] {
            continue;
        }
        let (first, second) = if rank(cells[j].1) < rank(cells[i].1) {
            (j, i)
        } else {
            (i, j)
        };
        for victim in [first, second] {
            if inside[victim].iter().any(|&k| per_poly[k] <= 1) {
                continue;
            }
            keep[victim] = false;
            let alive = edges
                .iter()
                .filter(|&&(a, b, _)| keep[a] && keep[b])
                .map(|&(a, b, _)| (a, b));
            let (comp, _) = graph_components(n, alive);
            let root = (0..n).find(|&v| keep[v]).map(|v| comp[v]);
            if (0..n).all(|v| !keep[v] || Some(comp[v]) == root) {
                for &k in &inside[victim] {
                    per_poly[k] -= 1;
                }
                break;
            }
            keep[victim] = true;
        }
    }
    keep
}

fn summary_stage(stages: &mut Vec<(String, f64)>, name: &str, t0: Instant) {
    let ms = t0.elapsed().as_secs_f64() * 1e3;
    tracing::debug!(stage = name, ms);
    stages.push((name.to_string(), ms));
}

fn check_params(p: &TmgParams) -> Result<(), MapError> {
    let bad = |m: String| Err(MapError::Build(m));
    if !(p.sigma_min.is_finite() && p.sigma_min > 0.0) {
        return bad(format!(
            "sigma_min must be a positive number of metres, got {}",
            p.sigma_min
        ));
    }
    if !(p.sigma_max.is_finite() && p.sigma_max > p.sigma_min) {
        return bad(format!(
            "sigma_min ({}) must be smaller than sigma_max ({}): edges are at most sigma_max long and waypoints at least sigma_min from walls",
            p.sigma_min, p.sigma_max
        ));
    }
    if p.k == Some(0) {
        return bad("k must be at least 1".into());
    }
    if !(p.area_per_waypoint.is_finite() && p.area_per_waypoint > 0.0) {
        return bad(format!(
            "area_per_waypoint must be positive, got {}",
            p.area_per_waypoint
        ));
    }
    if p.max_samples == 0 {
        return bad("max_samples must be at least 1".into());
    }
    Ok(())
}

/// Edges between waypoint cells within `max_len` cells whose Bresenham line is clear:
/// `(i, j, length_in_cells)` with i < j.
pub fn line_of_sight_edges(
    cells: &[(usize, usize)],
    blocked: &[bool],
    width: usize,
    max_len: f64,
) -> Vec<(usize, usize, f64)> {
    if cells.len() < 2 {
        return Vec::new();
    }
    let pts: Vec<[f64; 2]> = cells.iter().map(|&(x, y)| [x as f64, y as f64]).collect();
    let tree: ImmutableKdTree<f64, 2> =
        ImmutableKdTree::new_from_slice(&pts).expect("finite points");
    let mut out = Vec::new();
    for (i, p) in pts.iter().enumerate() {
        let near = tree
            .query(p)
            .within::<SquaredEuclidean<f64>>(max_len * max_len)
            .execute();
        for nn in near {
            let j = nn.item as usize;
            if j > i && line_is_clear(blocked, width, cells[i], cells[j]) {
                out.push((i, j, nn.distance.sqrt()));
            }
        }
    }
    out.sort_by_key(|&(a, b, _)| (a, b));
    out
}

/// Parses build parameters from YAML (a config file); unknown keys are errors so typos show.
pub fn parse_params(path: &std::path::Path, text: &str) -> Result<TmgParams, MapError> {
    crate::error::parse_yaml(path, text)
}
