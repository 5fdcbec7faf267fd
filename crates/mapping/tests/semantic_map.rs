//! The simulated depth camera and S-SLAM: exact depths in a hand-built room, object instances
//! of the built-in hospital against its ground-truth objects, and a person who walks away
//! vanishing from the map.

use std::time::Instant;

use mllm_search_map::bundle::GraphDocument;
use mllm_search_map::floorplan::{EnvObject, Environment};
use mllm_search_map::tmg::{TmgParams, build_waypoint_graph};
use mllm_search_map::{OccupancyGrid, Origin};
use mllm_search_mapping::depth_camera::{
    CAMERA_HEIGHT, CameraIntrinsics, DepthNoise, Frame, render, to_rgb,
};
use mllm_search_mapping::object_eval::{Point, score, truth};
use mllm_search_mapping::scene::{NONE, PERSON, Scene, WALL};
use mllm_search_mapping::semantic_map::{MAX_Z, MIN_INSTANCE_CELLS, SemanticMap, VOXEL_Z};
use mllm_search_sim::robot::Pose;
use rand::SeedableRng;
use rand::rngs::ChaCha8Rng;

/// 6 m x 10 m of free floor at 0.05 m, a wall filling x in [5.0, 5.2), and one table: a 1 m x
/// 1 m box 0.5 m tall centred at (3, 5), so its front face is at x = 2.5.
fn room() -> (OccupancyGrid, Vec<EnvObject>) {
    let (w, h) = (120, 200);
    let mut g = OccupancyGrid::new(
        w,
        h,
        0.05,
        Origin {
            x: 0.0,
            y: 0.0,
            yaw: 0.0,
        },
    );
    for cy in 0..h {
        for cx in 0..w {
            g.set(cx, cy, if (100..104).contains(&cx) { 100 } else { 0 });
        }
    }
    let table = EnvObject {
        label: "table".into(),
        name: None,
        x: 3.0,
        y: 5.0,
        yaw_deg: 0.0,
        size: [1.0, 1.0],
        height: 0.5,
        blocks: true,
    };
    (g, vec![table])
}

/// The row whose pixel centre has normalised image y closest to `yn` (on the centre column).
fn row_for(k: &CameraIntrinsics, yn: f64) -> usize {
    (k.cy + yn * k.fy - 0.5).round() as usize
}

#[test]
fn depth_and_labels_match_the_geometry_of_a_known_room() {
    let (grid, objects) = room();
    let scene = Scene::new(&grid, &objects);
    let table = scene.labels.iter().position(|l| l == "table").unwrap() as u16;
    let k = CameraIntrinsics::default();
    assert_eq!((k.width, k.height, k.cx, k.cy), (160, 120, 80.0, 60.0));
    assert!((k.fx - 80.0).abs() < 1e-9 && (k.fy - 80.0).abs() < 1e-9);
    let pose = Pose {
        x: 1.0,
        y: 5.0,
        theta: 0.0,
    };
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let f = render(&scene, pose, &[], &k, &DepthNoise::none(), &mut rng);
    let (u0, v0) = (k.width / 2, k.height / 2);
    // The centre pixel looks (almost) level over the table at the wall 4 m ahead.
    assert_eq!(f.label_at(u0, v0), WALL);
    assert!(
        (f.depth_at(u0, v0) as f64 - 4.0).abs() < 0.03,
        "centre depth {}",
        f.depth_at(u0, v0)
    );
    // z-depth, not range: every column that sees the wall over the table reads 4 m, even at
    // the image edge (41 degrees off axis, 5.3 m away along the ray).
    for u in [0, 10, 40, 120, 159] {
        assert_eq!(f.label_at(u, v0), WALL, "column {u}");
        assert!(
            (f.depth_at(u, v0) as f64 - 4.0).abs() < 0.03,
            "column {u}: {}",
            f.depth_at(u, v0)
        );
    }
    // A ray 0.5 down per metre meets the table's front face (x = 2.5) at 0.25 m.
    let v = row_for(&k, 0.5);
    assert_eq!(f.label_at(u0, v), table);
    assert!(
        (f.depth_at(u0, v) as f64 - 1.5).abs() < 0.03,
        "front face {}",
        f.depth_at(u0, v)
    );
    // A ray 0.25 down per metre passes over the front edge and comes down on the top (0.5 m)
    // at 2 m.
    let v = row_for(&k, 0.25);
    let (_, yn) = k.normalised(u0, v);
    let expect = (CAMERA_HEIGHT - 0.5) / yn;
    assert_eq!(f.label_at(u0, v), table);
    assert!(
        (f.depth_at(u0, v) as f64 - expect).abs() < 0.01,
        "top {} vs {expect}",
        f.depth_at(u0, v)
    );
    // The bottom row sees the floor 1.34 m ahead, before the table.
    let (_, yn) = k.normalised(u0, k.height - 1);
    assert_eq!(f.label_at(u0, k.height - 1), NONE);
    assert!((f.depth_at(u0, k.height - 1) as f64 - CAMERA_HEIGHT / yn).abs() < 1e-3);
    // The top row meets the ceiling (on top of the 2.5 m walls) before the wall.
    let (_, yn) = k.normalised(u0, 0);
    assert_eq!(f.label_at(u0, 0), NONE);
    assert!((f.depth_at(u0, 0) as f64 - (2.5 - CAMERA_HEIGHT) / -yn).abs() < 1e-3);
    // Turned to face +y: floor, ceiling and the wall at the right edge of the image; the table
    // is behind the camera's right shoulder.
    let f2 = render(
        &scene,
        Pose {
            x: 1.0,
            y: 5.0,
            theta: std::f64::consts::FRAC_PI_2,
        },
        &[],
        &k,
        &DepthNoise::none(),
        &mut rng,
    );
    assert!(f2.labels.iter().all(|&l| l == NONE || l == WALL));
    // A person 2 m ahead hides the table; the camera sees the body's front at 1.7 m.
    let fp = render(
        &scene,
        pose,
        &[(3.0, 5.0)],
        &k,
        &DepthNoise::none(),
        &mut rng,
    );
    assert_eq!(fp.label_at(u0, v0), PERSON);
    assert!((fp.depth_at(u0, v0) as f64 - 1.7).abs() < 0.01);
    // The stand-in RGB image has the frame's size; the far wall is shaded darker than the
    // near floor.
    let rgb = to_rgb(&f, &scene);
    assert_eq!(rgb.dimensions(), (160, 120));
    let sum = |p: [u8; 3]| p.iter().map(|&c| c as u32).sum::<u32>();
    let wall_px = rgb.get_pixel(u0 as u32, v0 as u32).0;
    let floor_px = rgb.get_pixel(u0 as u32, k.height as u32 - 1).0;
    assert!(sum(wall_px) > 0 && sum(wall_px) < sum(floor_px));

    // Back-projection: the table's top and front land on its footprint, one instance. One
    // frame samples the far half of the top in rows 0.1 m apart, so nine frames 0.05 m apart
    // along x; without noise one point is evidence enough.
    let mut map = SemanticMap::new(grid.geometry, scene.labels.clone(), VOXEL_Z, MAX_Z);
    map.min_evidence = 1.0;
    for i in 0..9 {
        let p = Pose {
            x: 0.8 + 0.05 * i as f64,
            y: 5.0,
            theta: 0.0,
        };
        map.integrate(
            &render(&scene, p, &[], &k, &DepthNoise::none(), &mut rng),
            &k,
        );
    }
    let inst = map.instances(4);
    assert_eq!(inst.len(), 1, "{inst:?}");
    let t = &inst[0];
    assert_eq!(t.label, "table");
    assert!(
        (t.centroid.0 - 3.0).abs() < 0.1 && (t.centroid.1 - 5.0).abs() < 0.1,
        "{t:?}"
    );
    assert!((t.height - 0.5).abs() < 0.01, "{t:?}");
    assert!(t.bbox[0] > 2.4 && t.bbox[2] < 3.6, "{t:?}");
    // The wall is in the label map at x = 5.0.
    let lm = map.label_map();
    let g = grid.geometry;
    assert_eq!(lm[g.index(100, 100)], WALL);
    let json = map.to_json();
    assert_eq!(json["instances"][0]["label"], "table");
    let png = map.render_png();
    assert_eq!(&png[1..4], b"PNG");
}

/// Smallest instance kept, cells (the map's default).
const MIN_CELLS: usize = MIN_INSTANCE_CELLS;

#[test]
fn hospital_instances_match_the_ground_truth_objects_in_view() {
    let env = Environment::builtin("hospital").unwrap();
    let grid = env.rasterise(env.resolution);
    let scene = Scene::new(&grid, &env.objects);
    let graph = build_waypoint_graph(&grid, &env.regions, &TmgParams::default()).unwrap();
    let doc = GraphDocument::new("hospital", &graph, &env.objects);
    let k = CameraIntrinsics::default();
    let noise = DepthNoise::default();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut map = SemanticMap::new(grid.geometry, scene.labels.clone(), VOXEL_Z, MAX_Z);
    let mut raw = map.clone();
    raw.clear_free_space = false;
    let mut t_raw = 0.0;
    let t0 = Instant::now();
    let mut frames = 0;
    let (mut t_render, mut t_integrate) = (0.0, 0.0);
    // Every other waypoint, looking around in eight headings.
    for w in doc.waypoints.iter().step_by(STEP) {
        for h in 0..8 {
            let pose = Pose {
                x: w.x,
                y: w.y,
                theta: h as f64 * std::f64::consts::FRAC_PI_4,
            };
            let t = Instant::now();
            let f: Frame = render(&scene, pose, &[], &k, &noise, &mut rng);
            t_render += t.elapsed().as_secs_f64();
            let t = Instant::now();
            map.integrate(&f, &k);
            t_integrate += t.elapsed().as_secs_f64();
            let t = Instant::now();
            raw.integrate(&f, &k);
            t_raw += t.elapsed().as_secs_f64();
            frames += 1;
        }
    }
    let elapsed = t0.elapsed().as_secs_f64() - t_raw;
    let t = Instant::now();
    let instances = map.instances(MIN_CELLS);
    let t_instances = t.elapsed().as_secs_f64();
    let truth = truth(&scene, &raw);
    let in_view = truth.in_view.iter().filter(|&&v| v).count();
    eprintln!(
        "hospital S-SLAM: {frames} frames from {} of {} waypoints in {elapsed:.2} s \
         ({:.1} ms/frame: render {:.1}, integrate {:.1}); instances in {:.0} ms: {}; \
         objects in view {in_view} of {}",
        doc.waypoints.len().div_ceil(STEP),
        doc.waypoints.len(),
        1e3 * elapsed / frames as f64,
        1e3 * t_render / frames as f64,
        1e3 * t_integrate / frames as f64,
        1e3 * t_instances,
        instances.len(),
        env.objects.len(),
    );
    let mut result = (0.0, 0.0);
    let variants: [(&str, Vec<&[Point]>); 3] = [
        ("object centres", vec![&truth.centre]),
        ("centroids of the visible parts", vec![&truth.visible]),
        (
            "centroids of the visible parts or of their groups",
            vec![&truth.visible, &truth.group],
        ),
    ];
    for (v, (name, refs)) in variants.iter().enumerate() {
        let (p, r, unmatched, missed) = score(&instances, &scene, &truth.in_view, refs, 0.5);
        eprintln!("  against the {name}: precision {p:.3}, recall {r:.3}");
        if v == 2 {
            result = (p, r);
            for &i in &unmatched {
                let i = &instances[i];
                eprintln!(
                    "    unmatched instance {} at ({:.2}, {:.2}), {} cells",
                    i.label, i.centroid.0, i.centroid.1, i.cells
                );
            }
            for &o in &missed {
                let ob = &env.objects[o];
                eprintln!(
                    "    missed object {} at ({:.2}, {:.2})",
                    ob.display_name(),
                    ob.x,
                    ob.y
                );
            }
        }
    }
    std::fs::write(
        std::env::temp_dir().join("semantic_map_hospital.png"),
        map.render_png(),
    )
    .unwrap();
    let (precision, recall) = result;
    assert!(precision >= 0.9, "precision {precision:.3}");
    assert!(recall >= 0.9, "recall {recall:.3}");
}

/// Waypoint stride of the hospital tour.
const STEP: usize = 2;

#[test]
fn a_person_who_walks_away_leaves_no_evidence() {
    let (grid, objects) = room();
    let scene = Scene::new(&grid, &objects);
    let g = grid.geometry;
    let k = CameraIntrinsics::default();
    let noise = DepthNoise::default();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut map = SemanticMap::new(g, scene.labels.clone(), VOXEL_Z, MAX_Z);
    // The person stands at (2, 7.5), seen from a few poses west and south-west, the wall behind.
    let spot = (2.0, 7.5);
    let poses = [
        Pose {
            x: 0.5,
            y: 7.5,
            theta: 0.0,
        },
        Pose {
            x: 0.5,
            y: 7.0,
            theta: 0.3,
        },
        Pose {
            x: 0.5,
            y: 8.0,
            theta: -0.3,
        },
        Pose {
            x: 0.6,
            y: 6.3,
            theta: 0.7,
        },
        // Sees the table, not the person.
        Pose {
            x: 0.5,
            y: 5.0,
            theta: 0.0,
        },
    ];
    let near: Vec<usize> = (0..g.len())
        .filter(|&c| {
            let (x, y) = g.cell_to_world(c % g.width, c / g.width);
            (x - spot.0).hypot(y - spot.1) <= 0.6
        })
        .collect();
    let person_evidence = |m: &SemanticMap| -> f32 {
        let layer = m.layer(PERSON);
        near.iter().map(|&c| layer[c]).sum()
    };
    for _ in 0..3 {
        for &p in &poses {
            map.integrate(&render(&scene, p, &[spot], &k, &noise, &mut rng), &k);
        }
    }
    let before = person_evidence(&map);
    let lm = map.label_map();
    assert!(before > 100.0, "person evidence {before}");
    assert!(near.iter().any(|&c| lm[c] == PERSON));
    // Gone: the same views now see the floor and the wall through where the person stood.
    for _ in 0..3 {
        for &p in &poses {
            map.integrate(&render(&scene, p, &[], &k, &noise, &mut rng), &k);
        }
    }
    let after = person_evidence(&map);
    eprintln!("person evidence near the old spot: {before} before, {after} after leaving");
    assert_eq!(after, 0.0);
    assert!(map.label_map().iter().all(|&l| l != PERSON));
    // The table and the wall are still there.
    assert!(map.instances(4).iter().any(|i| i.label == "table"));
    assert!(map.layer(WALL).iter().sum::<f32>() > 1000.0);
}
