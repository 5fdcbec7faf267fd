//! Benchmarks of the Map Generation Subsystem: the exact distance transform and the whole
//! waypoint-graph build, on the built-in hospital (0.05 m), the real AWS hospital map when
//! ../shared is present, and a synthetic 4000 x 4000 floor plan (200 m x 200 m at 0.05 m).

use std::fmt::Write;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use mllm_search_map::edt::distance_transform;
use mllm_search_map::floorplan::Environment;
use mllm_search_map::grid::OccupancyGrid;
use mllm_search_map::regions::Region;
use mllm_search_map::tmg::{TmgParams, build_waypoint_graph};

/// A 200 m x 200 m office floor: a 14 x 18 grid of 10 m x 8 m rooms with 2.6 m corridors, one door
/// per room, and a few blocking tables in each room.
fn synthetic_plan() -> Environment {
    let (rooms_x, rooms_y, room_w, room_h, corridor) = (14, 18, 11.7, 8.5, 2.6);
    let total_w = rooms_x as f64 * (room_w + corridor) + corridor;
    let total_h = rooms_y as f64 * (room_h + corridor) + corridor;
    let mut s = format!(
        "schema_version: 1\nname: synthetic\noutline: [[0,0],[{total_w},0],[{total_w},{total_h}],[0,{total_h}]]\nwalls:\n  - points: [[0,0],[{total_w},0],[{total_w},{total_h}],[0,{total_h}],[0,0]]\n"
    );
    let mut doors = String::from("doors:\n");
    let mut regions = String::from("regions:\n");
    let mut objects = String::from("objects:\n");
    for j in 0..rooms_y {
        for i in 0..rooms_x {
            let x0 = corridor + i as f64 * (room_w + corridor);
            let y0 = corridor + j as f64 * (room_h + corridor);
            let (x1, y1) = (x0 + room_w, y0 + room_h);
            writeln!(
                s,
                "  - points: [[{x0},{y0}],[{x1},{y0}],[{x1},{y1}],[{x0},{y1}],[{x0},{y0}]]"
            )
            .unwrap();
            let dx = x0 + 1.0 + ((i * 7 + j * 3) % 8) as f64;
            writeln!(doors, "  - from: [{dx},{y0}]\n    to: [{},{y0}]", dx + 1.1).unwrap();
            writeln!(regions, "  - id: room_{i}_{j}\n    name: Room {i}-{j}\n    description: an office\n    polygon: [[{x0},{y0}],[{x1},{y0}],[{x1},{y1}],[{x0},{y1}]]").unwrap();
            for t in 0..3 {
                let (tx, ty) = (x0 + 2.5 + 3.0 * t as f64, y0 + room_h - 2.0);
                writeln!(objects, "  - label: table\n    x: {tx}\n    y: {ty}\n    size: [1.6, 0.8]\n    height: 0.75\n    blocks: true").unwrap();
            }
        }
    }
    s.push_str(&doors);
    s.push_str(&regions);
    s.push_str(&objects);
    Environment::parse(Path::new("synthetic.yaml"), &s).expect("synthetic plan parses")
}

fn cases() -> Vec<(String, OccupancyGrid, Vec<Region>)> {
    let mut out = Vec::new();
    let hospital = Environment::builtin("hospital").unwrap();
    out.push((
        "builtin-hospital".to_string(),
        hospital.rasterise(0.05),
        hospital.regions.clone(),
    ));
    let shared = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/data/aws-robomaker-hospital-world");
    if shared.is_dir() {
        let grid = mllm_search_map::ros::load_map(&shared.join("hospital.yaml")).unwrap();
        let regions = mllm_search_map::regions::load_regions(
            &shared.join("regions.proposed.yaml"),
            &grid.geometry,
        )
        .unwrap();
        out.push(("aws-hospital".to_string(), grid, regions));
    } else {
        eprintln!("../shared not found: skipping the aws-hospital case");
    }
    let synth = synthetic_plan();
    let grid = synth.rasterise(0.05);
    let grid = crop_to(grid, 4000, 4000);
    out.push((
        "synthetic-4000x4000".to_string(),
        grid,
        synth.regions.clone(),
    ));
    out
}

/// Pads or crops to exactly w x h cells (unknown padding).
fn crop_to(grid: OccupancyGrid, w: usize, h: usize) -> OccupancyGrid {
    let mut out = OccupancyGrid::new(w, h, grid.resolution(), grid.geometry.origin);
    for y in 0..h.min(grid.height()) {
        for x in 0..w.min(grid.width()) {
            out.set(x, y, grid.value(x, y));
        }
    }
    out
}

fn bench(c: &mut Criterion) {
    for (name, grid, regions) in cases() {
        let mut g = c.benchmark_group(name.as_str());
        g.sample_size(10);
        let mask = grid.obstacle_mask();
        g.bench_function("distance_transform", |b| {
            b.iter(|| distance_transform(std::hint::black_box(&mask), grid.width(), grid.height()))
        });
        g.bench_function("waypoint_graph", |b| {
            b.iter(|| {
                build_waypoint_graph(std::hint::black_box(&grid), &regions, &TmgParams::default())
                    .unwrap()
            })
        });
        g.finish();
        let graph = build_waypoint_graph(&grid, &regions, &TmgParams::default()).unwrap();
        let s = &graph.summary;
        eprintln!(
            "{name}: {} x {} cells, {} waypoints ({} bridge), {} edges, {} -> {} components",
            grid.width(),
            grid.height(),
            s.waypoints,
            s.bridge_waypoints,
            s.edges,
            s.components_before_bridging,
            s.components
        );
        eprintln!("{name}: stages (ms since start) {:?}", s.stage_ms);
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
