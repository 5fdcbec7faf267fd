//! The built-in hospital and office: sizes and region counts as in the paper (section V-A),
//! connected waypoint graphs with a waypoint in every region, legible pictures.

mod common;

use mllm_search_map::floorplan::Environment;
use mllm_search_map::tmg::{TmgParams, build_waypoint_graph};
use mllm_search_map::wvpg::{RenderOptions, render_waypoint_map};

fn check(name: &str, regions: usize, size: (f64, f64)) {
    let env = Environment::builtin(name).unwrap();
    assert_eq!(env.regions.len(), regions, "{name}: region count");
    let [x0, y0, x1, y1] = env.outline.bbox();
    let (w, h) = ((x1 - x0).min(y1 - y0), (x1 - x0).max(y1 - y0));
    assert!(
        (w - size.0).abs() < 2.0 && (h - size.1).abs() < 3.0,
        "{name}: {w} x {h} m"
    );
    for r in &env.regions {
        assert!(
            !r.description.is_empty(),
            "{name}: region {} needs a description",
            r.id
        );
    }
    assert!(
        env.objects.len() >= 50,
        "{name}: only {} objects",
        env.objects.len()
    );
    let grid = env.rasterise(0.05);
    let graph = build_waypoint_graph(&grid, &env.regions, &TmgParams::default()).unwrap();
    common::check_invariants(&grid, &graph);
    let reachable = common::check_region_coverage(&grid, &graph);
    assert_eq!(reachable, regions, "{name}: every region must be reachable");
    let img = render_waypoint_map(&grid, &graph, &RenderOptions::default());
    assert_eq!(
        img.width().max(img.height()),
        1024,
        "{name}: image must be 1024 px on its longest side"
    );
}

#[test]
fn hospital() {
    check("hospital", 11, (25.0, 55.0));
}

#[test]
fn office() {
    check("office", 14, (22.0, 48.0));
}
