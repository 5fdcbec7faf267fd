//! Benchmarks of map generation from sensors on the built-in hospital: one lidar scan, one
//! OG-SLAM step (scan matching and the log-odds update), one depth frame rendered, and one
//! frame integrated into the semantic map.

use criterion::{Criterion, criterion_group, criterion_main};
use mllm_search_map::floorplan::Environment;
use mllm_search_mapping::depth_camera::{CameraIntrinsics, DepthNoise, render};
use mllm_search_mapping::lidar::{LidarConfig, scan};
use mllm_search_mapping::og_slam::{OgSlam, SlamConfig};
use mllm_search_mapping::scene::Scene;
use mllm_search_mapping::semantic_map::{MAX_Z, SemanticMap, VOXEL_Z};
use mllm_search_sim::robot::Pose;
use rand::SeedableRng;
use rand::rngs::ChaCha8Rng;

fn benches(c: &mut Criterion) {
    let env = Environment::builtin("hospital").unwrap();
    let grid = env.rasterise(0.05);
    let scene = Scene::new(&grid, &env.objects);
    // In the main lobby, facing the nurses' station.
    let pose = Pose {
        x: 0.0,
        y: 10.0,
        theta: -1.57,
    };
    let lidar = LidarConfig::default();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    c.bench_function("lidar scan (360 beams, 12 m)", |b| {
        b.iter(|| scan(&scene, pose, &[], &lidar, &mut rng))
    });
    let s = scan(&scene, pose, &[], &lidar, &mut rng);
    let mut slam = OgSlam::new(grid.geometry, pose, SlamConfig::default());
    for _ in 0..5 {
        slam.update((0.0, 0.0, 0.0), &s);
    }
    c.bench_function("OG-SLAM step (match + update)", |b| {
        b.iter(|| slam.update((0.02, 0.0, 0.01), &s))
    });
    let k = CameraIntrinsics::default();
    let noise = DepthNoise::default();
    c.bench_function("depth frame render (160 x 120)", |b| {
        b.iter(|| render(&scene, pose, &[], &k, &noise, &mut rng))
    });
    let frame = render(&scene, pose, &[], &k, &noise, &mut rng);
    let mut map = SemanticMap::new(grid.geometry, scene.labels.clone(), VOXEL_Z, MAX_Z);
    c.bench_function("S-SLAM frame integration", |b| {
        b.iter(|| map.integrate(&frame, &k))
    });
}

criterion_group! {
    name = mapping;
    config = Criterion::default().sample_size(20);
    targets = benches
}
criterion_main!(mapping);
