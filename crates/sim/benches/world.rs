//! Simulation speed: 30 people following itineraries in the built-in hospital, one simulated
//! minute (1200 steps of 0.05 s) per iteration. Real-time factor = 60 s / time per iteration.

use criterion::{Criterion, criterion_group, criterion_main};
use mllm_search_map::bundle::GraphDocument;
use mllm_search_map::floorplan::Environment;
use mllm_search_map::tmg::{TmgParams, build_waypoint_graph};
use mllm_search_sim::itinerary::{Itinerary, Stay};
use mllm_search_sim::person::{Appearance, Person};
use mllm_search_sim::world::World;

fn hospital_world(people: usize) -> World {
    let env = Environment::builtin("hospital").unwrap();
    let grid = env.rasterise(0.05);
    let graph = build_waypoint_graph(&grid, &env.regions, &TmgParams::default()).unwrap();
    let doc = GraphDocument::new("hospital", &graph, &env.objects);
    let regions: Vec<String> = doc.regions.iter().map(|r| r.id.clone()).collect();
    let mut list = Vec::new();
    for i in 0..people {
        // Each person moves to a new region every 4-9 minutes.
        let mut stays = Vec::new();
        let mut t = 480;
        for k in 0..12 {
            let len = 4 + (i * 7 + k * 3) % 6;
            stays.push(Stay {
                region: regions[(i * 5 + k * 3) % regions.len()].clone(),
                from: t,
                to: t + len as u32,
                activity: String::new(),
                near: None,
            });
            t += len as u32;
        }
        let w = &doc.waypoints[(i * 37) % doc.waypoints.len()];
        list.push(Person::new(
            &format!("p{i}"),
            Appearance::default(),
            Itinerary(stays),
            (w.x, w.y),
        ));
    }
    World::new(&grid, doc, list, 480.0 * 60.0, 1)
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("hospital-30-people");
    g.sample_size(10);
    let mut world = hospital_world(30);
    world.run_until(world.time_s + 60.0);
    g.bench_function("one_simulated_minute", |b| {
        b.iter(|| {
            let until = world.time_s + 60.0;
            world.run_until(until);
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
