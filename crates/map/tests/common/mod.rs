//! Shared helpers of the integration tests.
#![allow(dead_code)]

use std::path::PathBuf;

use mllm_search_map::bresenham::line_is_clear;
use mllm_search_map::components::label_components;
use mllm_search_map::edt::distance_transform;
use mllm_search_map::grid::OccupancyGrid;
use mllm_search_map::tmg::WaypointGraph;

/// Folder of the shared data sets (`../shared/data` beside the repository), or a clear failure
/// saying how to point at it or skip it: never a silent pass.
pub fn shared_data() -> Option<PathBuf> {
    let dir = std::env::var_os("MLLM_SEARCH_SHARED")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared"))
        .join("data");
    if dir.is_dir() {
        return Some(dir);
    }
    if std::env::var_os("MLLM_SEARCH_SKIP_SHARED").is_some() {
        eprintln!(
            "SKIPPED: shared data not found at {} (MLLM_SEARCH_SKIP_SHARED is set)",
            dir.display()
        );
        return None;
    }
    panic!(
        "shared data not found at {}: these tests read the real maps in ../shared/data. \
         Set MLLM_SEARCH_SHARED=/path/to/shared, or MLLM_SEARCH_SKIP_SHARED=1 to skip them.",
        dir.display()
    );
}

/// Checks the TMG invariants on a built graph: clearance, edge length and line of sight, one
/// component, ids in order.
pub fn check_invariants(grid: &OccupancyGrid, graph: &WaypointGraph) {
    let g = grid.geometry;
    let blocked = grid.obstacle_mask();
    let d = distance_transform(&blocked, g.width, g.height);
    let smin = graph.params.sigma_min;
    for (i, w) in graph.waypoints.iter().enumerate() {
        assert_eq!(w.id, i + 1);
        let [cx, cy] = w.cell;
        let clearance = d[g.index(cx, cy)] as f64 * g.resolution;
        assert!(
            clearance + 1e-9 >= smin,
            "waypoint {} has D = {clearance} < sigma_min = {smin}",
            w.id
        );
        assert!(
            grid.is_free(cx, cy),
            "waypoint {} is not on a free cell",
            w.id
        );
    }
    for e in &graph.edges {
        assert!(e.a < e.b);
        let (a, b) = (&graph.waypoints[e.a - 1], &graph.waypoints[e.b - 1]);
        assert!(
            e.length <= graph.params.sigma_max + 1e-9,
            "edge {}-{} is {} m long",
            e.a,
            e.b,
            e.length
        );
        let ac = (a.cell[0], a.cell[1]);
        let bc = (b.cell[0], b.cell[1]);
        assert!(
            line_is_clear(&blocked, g.width, ac, bc),
            "edge {}-{} crosses an obstacle",
            e.a,
            e.b
        );
    }
    assert_eq!(graph.component_count(), 1, "graph is not connected");
}

/// Every region polygon that contains a cell of the reachable safe space (recomputed here from
/// the grid) must contain a waypoint. Returns how many regions were reachable.
pub fn check_region_coverage(grid: &OccupancyGrid, graph: &WaypointGraph) -> usize {
    let g = grid.geometry;
    let blocked = grid.obstacle_mask();
    let d = distance_transform(&blocked, g.width, g.height);
    let smin = (graph.params.sigma_min / g.resolution) as f32;
    let safe: Vec<bool> = blocked
        .iter()
        .zip(&d)
        .map(|(&b, &d)| !b && d >= smin)
        .collect();
    let (labels, _) = label_components(&safe, g.width, g.height);
    let w0 = &graph.waypoints[0];
    let reach = labels[g.index(w0.cell[0], w0.cell[1])];
    let mut reachable_regions = 0;
    for r in &graph.regions {
        let mut any = false;
        for p in &r.polygons {
            let mut reachable = false;
            p.for_each_cell(&g, |x, y| reachable |= labels[g.index(x, y)] == reach);
            if reachable {
                any = true;
                let has = graph.waypoints.iter().any(|w| p.contains(w.x, w.y));
                assert!(
                    has,
                    "region {} has reachable free space but a polygon of it has no waypoint",
                    r.id
                );
            }
        }
        reachable_regions += usize::from(any);
    }
    reachable_regions
}
