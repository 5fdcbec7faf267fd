//! Property tests of TMG on random floor plans: every waypoint has D >= sigma_min, every edge is
//! obstacle-free by Bresenham and no longer than sigma_max, the graph is connected, and the same
//! seed gives the same graph.

mod common;

use std::path::Path;

use mllm_search_map::floorplan::Environment;
use mllm_search_map::tmg::{TmgParams, build_waypoint_graph};
use proptest::prelude::*;

/// A row of `rooms` rooms along a corridor, each with a door at a random offset.
fn plan(rooms: usize, room_w: f64, depth: f64, doors: &[f64], furniture: &[(f64, f64)]) -> String {
    let total = rooms as f64 * room_w;
    let corridor = 2.0;
    let h = depth + corridor;
    let mut s = format!(
        "schema_version: 1\nname: random\noutline: [[0,0],[{total},0],[{total},{h}],[0,{h}]]\nwalls:\n  - points: [[0,0],[{total},0],[{total},{h}],[0,{h}],[0,0]]\n  - points: [[0,{depth}],[{total},{depth}]]\n"
    );
    for i in 1..rooms {
        let x = i as f64 * room_w;
        s += &format!("  - points: [[{x},0],[{x},{depth}]]\n");
    }
    s += "doors:\n";
    for (i, off) in doors.iter().enumerate().take(rooms) {
        let x = i as f64 * room_w + 0.6 + off * (room_w - 2.2);
        s += &format!("  - from: [{x},{depth}]\n    to: [{},{depth}]\n", x + 1.0);
    }
    s += "regions:\n";
    for i in 0..rooms {
        let (x0, x1) = (i as f64 * room_w, (i + 1) as f64 * room_w);
        s += &format!(
            "  - id: room_{i}\n    name: Room {i}\n    description: room\n    polygon: [[{x0},0],[{x1},0],[{x1},{depth}],[{x0},{depth}]]\n"
        );
    }
    s += if furniture.is_empty() {
        "objects: []\n"
    } else {
        "objects:\n"
    };
    for (i, (fx, fy)) in furniture.iter().enumerate() {
        let x = 0.8 + fx * (total - 1.6);
        let y = 0.8 + fy * (depth - 2.0);
        s += &format!(
            "  - label: table\n    name: t{i}\n    x: {x}\n    y: {y}\n    size: [0.8, 0.6]\n    height: 0.7\n    blocks: true\n"
        );
    }
    s
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn invariants_hold_on_random_plans(
        rooms in 2usize..6,
        room_w in 3.0f64..6.0,
        depth in 3.0f64..7.0,
        doors in proptest::collection::vec(0.0f64..1.0, 6),
        furniture in proptest::collection::vec((0.0f64..1.0, 0.0f64..1.0), 0..6),
        sigma_min in 0.2f64..0.45,
        sigma_max in 1.5f64..4.0,
        seed in 0u64..1000,
    ) {
        let text = plan(rooms, room_w, depth, &doors, &furniture);
        let env = Environment::parse(Path::new("random.yaml"), &text).unwrap();
        let grid = env.rasterise(0.1);
        let params = TmgParams { sigma_min, sigma_max, seed, ..TmgParams::default() };
        let graph = build_waypoint_graph(&grid, &env.regions, &params).unwrap();
        common::check_invariants(&grid, &graph);
        common::check_region_coverage(&grid, &graph);
        let again = build_waypoint_graph(&grid, &env.regions, &params).unwrap();
        prop_assert_eq!(&graph.waypoints, &again.waypoints);
        prop_assert_eq!(&graph.edges, &again.edges);
    }
}

#[test]
fn different_seeds_move_waypoints() {
    let env = Environment::builtin("hospital").unwrap();
    let grid = env.rasterise(0.1);
    let a = build_waypoint_graph(
        &grid,
        &env.regions,
        &TmgParams {
            seed: 1,
            ..TmgParams::default()
        },
    )
    .unwrap();
    let b = build_waypoint_graph(
        &grid,
        &env.regions,
        &TmgParams {
            seed: 2,
            ..TmgParams::default()
        },
    )
    .unwrap();
    assert_ne!(a.waypoints, b.waypoints, "the seed must matter");
}

#[test]
fn explicit_k_is_used() {
    let env = Environment::builtin("hospital").unwrap();
    let grid = env.rasterise(0.1);
    let g = build_waypoint_graph(
        &grid,
        &env.regions,
        &TmgParams {
            k: Some(40),
            ..TmgParams::default()
        },
    )
    .unwrap();
    assert_eq!(g.summary.k, 40);
    common::check_invariants(&grid, &g);
}

#[test]
fn start_picks_the_component() {
    // Two rooms with no door: the start decides which one gets waypoints.
    let text = "schema_version: 1\nname: two\noutline: [[0,0],[10,0],[10,4],[0,4]]\nwalls:\n  - points: [[0,0],[10,0],[10,4],[0,4],[0,0]]\n  - points: [[4,0],[4,4]]\nregions: []\n";
    let env = Environment::parse(Path::new("two.yaml"), text).unwrap();
    let grid = env.rasterise(0.05);
    let left = build_waypoint_graph(
        &grid,
        &[],
        &TmgParams {
            start: Some([1.0, 2.0]),
            ..TmgParams::default()
        },
    )
    .unwrap();
    let right = build_waypoint_graph(
        &grid,
        &[],
        &TmgParams {
            start: Some([8.0, 2.0]),
            ..TmgParams::default()
        },
    )
    .unwrap();
    assert!(left.waypoints.iter().all(|w| w.x < 4.0));
    assert!(right.waypoints.iter().all(|w| w.x > 4.0));
    assert_eq!(left.summary.pockets, 1);
    // Without a start the larger room wins.
    let big = build_waypoint_graph(&grid, &[], &TmgParams::default()).unwrap();
    assert!(big.waypoints.iter().all(|w| w.x > 4.0));
}
