//! The waypoint graph on every real map in ../shared/data: one connected graph over the
//! reachable space, the TMG invariants, and a waypoint in every region with reachable free space.

mod common;

use std::path::Path;

use mllm_search_map::regions::load_regions;
use mllm_search_map::ros::load_map;
use mllm_search_map::tmg::{TmgParams, build_waypoint_graph};

fn check(data: &Path, map: &str, regions: Option<&str>, min_regions: usize) {
    check_from(data, map, regions, min_regions, None)
}

fn check_from(
    data: &Path,
    map: &str,
    regions: Option<&str>,
    min_regions: usize,
    start: Option<[f64; 2]>,
) {
    let grid = load_map(&data.join(map)).unwrap_or_else(|e| panic!("{map}: {e}"));
    let regions = match regions {
        Some(r) => {
            load_regions(&data.join(r), &grid.geometry).unwrap_or_else(|e| panic!("{r}: {e}"))
        }
        None => Vec::new(),
    };
    let graph = build_waypoint_graph(
        &grid,
        &regions,
        &TmgParams {
            start,
            ..TmgParams::default()
        },
    )
    .unwrap();
    common::check_invariants(&grid, &graph);
    let reachable = common::check_region_coverage(&grid, &graph);
    assert!(
        reachable >= min_regions,
        "{map}: only {reachable} regions reachable"
    );
    let s = &graph.summary;
    println!(
        "{map}: {} waypoints, {} edges, {} components before bridging, {} bridges, {} pockets",
        s.waypoints, s.edges, s.components_before_bridging, s.bridges, s.pockets
    );
}

#[test]
fn aws_hospital() {
    let Some(d) = common::shared_data() else {
        return;
    };
    check(
        &d,
        "aws-robomaker-hospital-world/hospital.yaml",
        Some("aws-robomaker-hospital-world/regions.proposed.yaml"),
        11,
    );
}

#[test]
fn servicesim_office_trinary() {
    let Some(d) = common::shared_data() else {
        return;
    };
    check(
        &d,
        "osrf-servicesim-office/map_trinary.yaml",
        Some("osrf-servicesim-office/regions.proposed.yaml"),
        14,
    );
}

#[test]
fn servicesim_office_rgb_png() {
    let Some(d) = common::shared_data() else {
        return;
    };
    // The upstream PNG marks the outside of the building free too, so the largest free space is
    // the car park: the start (in the reception area) picks the building.
    check_from(
        &d,
        "osrf-servicesim-office/map.yaml",
        Some("osrf-servicesim-office/regions.proposed.yaml"),
        14,
        Some([-2.0, 2.0]),
    );
}

#[test]
fn aws_small_house() {
    let Some(d) = common::shared_data() else {
        return;
    };
    check(&d, "aws-robomaker-small-house-world/map.yaml", None, 0);
}

#[test]
fn willow_garage() {
    let Some(d) = common::shared_data() else {
        return;
    };
    check(
        &d,
        "willow-garage-2010/willow-2010-02-18-0.10.yaml",
        None,
        0,
    );
}

#[test]
fn utexas_gdc_floor3_with_bwi_locations() {
    let Some(d) = common::shared_data() else {
        return;
    };
    // 60 annotated rooms; a few were closed when the map was made and have no reachable floor.
    check(
        &d,
        "utexas-gdc-floor3/3.yaml",
        Some("utexas-gdc-floor3/locations.yaml"),
        50,
    );
}

#[test]
fn plain_reading_of_the_paper_leaves_the_hospital_in_pieces() {
    // Documents why bridging exists: the line-of-sight graph alone is disconnected.
    let Some(d) = common::shared_data() else {
        return;
    };
    let grid = load_map(&d.join("aws-robomaker-hospital-world/hospital.yaml")).unwrap();
    let graph = build_waypoint_graph(&grid, &[], &TmgParams::default()).unwrap();
    assert!(
        graph.summary.components_before_bridging > 5,
        "{:?}",
        graph.summary
    );
    assert_eq!(graph.summary.components, 1);
    assert!(graph.summary.bridge_waypoints > 0);
}
