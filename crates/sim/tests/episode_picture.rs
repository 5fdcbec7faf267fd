//! A scripted search in the hospital rendered like the paper's Fig. 7: the robot visits two
//! regions and finds a nurse walking to the ward; the picture shows both paths.

use mllm_search_map::bundle::GraphDocument;
use mllm_search_map::floorplan::Environment;
use mllm_search_map::tmg::{TmgParams, build_waypoint_graph};
use mllm_search_map::wvpg::{EpisodeOverlay, RenderOptions, render_episode};
use mllm_search_sim::episode::{Episode, EpisodeSpec, LatencyModel};
use mllm_search_sim::itinerary::{Itinerary, Stay};
use mllm_search_sim::metrics::aggregate;
use mllm_search_sim::person::{Appearance, Person};
use mllm_search_sim::robot::{DriveOutcome, Pose, Robot, SimRobot};
use mllm_search_sim::world::World;

#[test]
fn scripted_episode_picture() {
    let env = Environment::builtin("hospital").unwrap();
    let grid = env.rasterise(0.05);
    let graph = build_waypoint_graph(&grid, &env.regions, &TmgParams::default()).unwrap();
    let doc = GraphDocument::new("hospital", &graph, &env.objects);
    let wp = |region: &str, k: usize| {
        let r = doc.regions.iter().find(|r| r.id == region).unwrap();
        let w = &doc.waypoints[r.waypoints[k.min(r.waypoints.len() - 1)] - 1];
        (w.x, w.y)
    };
    let nurse = Person::new(
        "Nurse Ito",
        Appearance {
            role: "nurse".into(),
            clothing: "blue scrubs".into(),
            accessories: vec![],
        },
        Itinerary(vec![Stay {
            region: "patient_ward".into(),
            from: 600,
            to: 700,
            activity: "rounds".into(),
            near: Some("bed".into()),
        }]),
        wp("recovery_ward", 3),
    );
    let world = World::new(&grid, doc.clone(), vec![nurse], 600.0 * 60.0, 1);
    let start = wp("main_lobby", 0);
    let mut robot = SimRobot::new(
        world,
        &grid,
        Pose {
            x: start.0,
            y: start.1,
            theta: -1.57,
        },
        600.0 * 60.0 + 900.0,
        2,
    );
    let mut episode = Episode::new(
        EpisodeSpec {
            target: 0,
            start_s: 600.0 * 60.0,
            time_limit_s: 900.0,
            success_distance_m: 3.0,
        },
        &robot,
    );
    let mut visited = Vec::new();
    let mut found = None;
    'search: for region in ["doctors_offices", "patient_ward"] {
        visited.push(
            doc.regions
                .iter()
                .find(|r| r.id == region)
                .unwrap()
                .name
                .clone(),
        );
        let r = doc.regions.iter().find(|r| r.id == region).unwrap();
        let think = LatencyModel::default().seconds(2000, 300);
        episode.decide(
            &mut robot,
            serde_json::json!({"kind": "region", "region": region, "reasoning_s": think}),
            1,
            think,
        );
        for &id in &r.waypoints {
            let w = &doc.waypoints[id - 1];
            if let DriveOutcome::PersonSeen(d) = robot.drive_to(w.x, w.y, true) {
                found = Some((d[0].x, d[0].y));
                break 'search;
            }
            if let Some(d) = robot.look_around().first() {
                found = Some((d.x, d.y));
                break 'search;
            }
        }
    }
    let found = found.expect("the nurse is seen on the way to or in the ward");
    let search_time = robot.time_s() - 600.0 * 60.0;
    let trace = episode.finish(&robot, Some(found));
    assert!(trace.result.success, "{:?}", trace.result);
    assert_eq!(trace.decisions.len(), 2);
    assert!(
        trace.result.shortest_path_m > 5.0
            && trace.result.shortest_path_m <= trace.result.path_length_m + 1e-6,
        "{:?}",
        trace.result
    );
    assert!((trace.result.search_time_s - search_time).abs() < 1e-9);
    assert!(
        trace.result.search_time_s > 2.0 * LatencyModel::default().seconds(2000, 300),
        "reasoning time counts"
    );
    let agg = aggregate(std::slice::from_ref(&trace.result));
    assert_eq!(agg.sr, 1.0);
    assert!(agg.spl > 0.0 && agg.spl <= 1.0);
    let json = serde_json::to_string(&trace).unwrap();
    let back: mllm_search_sim::episode::EpisodeTrace = serde_json::from_str(&json).unwrap();
    assert_eq!(back.result, trace.result);
    let overlay = EpisodeOverlay {
        robot_path: robot.trail.clone(),
        target_path: robot.world.trails[0].clone(),
        visited,
        found_at: Some(found),
        caption: format!(
            "scripted search: found after {:.0} s, {:.1} m",
            robot.time_s() - 600.0 * 60.0,
            robot.odometry_m()
        ),
    };
    let img = render_episode(
        &grid,
        &graph,
        &overlay,
        &RenderOptions {
            title: "hospital: episode".into(),
            ..RenderOptions::default()
        },
    );
    let out = std::env::temp_dir().join("mllm-search-episode.png");
    img.save(&out).unwrap();
    // Red and green paths are on the picture.
    let reds = img.pixels().filter(|p| p.0 == [220, 20, 30]).count();
    let greens = img.pixels().filter(|p| p.0 == [20, 150, 40]).count();
    assert!(reds > 200 && greens > 50, "reds {reds} greens {greens}");
}
