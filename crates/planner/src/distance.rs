//! Travel distances on the waypoint graph (Dijkstra over edge lengths), for the proximity score.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use mllm_search_map::tmg::WaypointGraph;

#[derive(PartialEq)]
struct Entry(f64, usize);

impl Eq for Entry {}

impl PartialOrd for Entry {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

impl Ord for Entry {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
    }
}

/// Shortest travel distance in metres from waypoint `from` (id) to every waypoint, indexed by
/// id - 1; unreachable waypoints get infinity.
///
/// ```
/// use mllm_search_map::floorplan::Environment;
/// use mllm_search_map::tmg::{build_waypoint_graph, TmgParams};
/// use mllm_search_planner::distance::distances_from;
/// let env = Environment::builtin("hospital").unwrap();
/// let g = build_waypoint_graph(&env.rasterise(0.1), &env.regions, &TmgParams::default()).unwrap();
/// let d = distances_from(&g, 1);
/// assert_eq!(d[0], 0.0);
/// assert!(d.iter().all(|x| x.is_finite()));
/// ```
pub fn distances_from(graph: &WaypointGraph, from: usize) -> Vec<f64> {
    let n = graph.waypoints.len();
    let mut dist = vec![f64::INFINITY; n];
    let mut adj: Vec<Vec<(usize, f64)>> = vec![Vec::new(); n];
    for e in &graph.edges {
        adj[e.a - 1].push((e.b - 1, e.length));
        adj[e.b - 1].push((e.a - 1, e.length));
    }
    if from == 0 || from > n {
        return dist;
    }
    let mut heap = BinaryHeap::new();
    dist[from - 1] = 0.0;
    heap.push(Entry(0.0, from - 1));
    while let Some(Entry(d, u)) = heap.pop() {
        if d > dist[u] {
            continue;
        }
        for &(v, l) in &adj[u] {
            let nd = d + l;
            if nd < dist[v] {
                dist[v] = nd;
                heap.push(Entry(nd, v));
            }
        }
    }
    dist
}
