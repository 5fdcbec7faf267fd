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

fn run(seed: u64) -> (mllm_search_sim::episode::EpisodeTrace, image::RgbImage) {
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
            accessories: vec!["glasses".into()],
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
    // Distractors with their own errands, looking alike in part.
    let mut people = vec![nurse];
    let errands = [
        ("main_lobby", "exam_rooms"),
        ("icu", "staff_lounge"),
        ("elevator_lobby", "recovery_ward"),
        ("patient_rooms_west", "doctors_offices"),
        ("patient_ward", "main_lobby"),
        ("operating_room", "icu"),
    ];
    for (k, (a, b)) in errands.iter().enumerate() {
        let start = wp(a, k);
        let it = Itinerary(vec![
            Stay {
                region: a.to_string(),
                from: 600,
                to: 602 + k as u32,
                activity: String::new(),
                near: None,
            },
            Stay {
                region: b.to_string(),
                from: 602 + k as u32,
                to: 700,
                activity: String::new(),
                near: None,
            },
        ]);
        let look = Appearance {
            role: if k % 2 == 0 {
                "nurse".into()
            } else {
                "visitor".into()
            },
            clothing: "blue scrubs".into(),
            accessories: vec![],
        };
        people.push(Person::new(&format!("distractor {k}"), look, it, start));
    }
    let world = World::new(&grid, doc.clone(), people, 600.0 * 60.0, seed);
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
            // Attribute check against the target's description (a nurse in blue scrubs with
            // glasses): only the real target wears glasses here.
            let is_target = |d: &mllm_search_sim::robot::Detection| {
                d.appearance.accessories.iter().any(|a| a == "glasses")
            };
            // Stop for people on the way; if it is not her, drive on without stopping.
            if let DriveOutcome::PersonSeen(d) = robot.drive_to(w.x, w.y, true) {
                if let Some(t) = d.iter().find(|d| is_target(d)) {
                    found = Some((t.x, t.y));
                    break 'search;
                }
                robot.drive_to(w.x, w.y, false);
            }
            let around = robot.look_around();
            if let Some(t) = around.iter().find(|d| is_target(d)) {
                found = Some((t.x, t.y));
                break 'search;
            }
        }
    }
    let found = found.unwrap_or_else(|| {
        panic!(
            "the nurse was not found; robot at {:?} t={:.0}, nurse at {:?}",
            robot.pose(),
            robot.time_s() - 36000.0,
            robot.world.people[0].body.pos
        )
    });
    // Approach the verified person, as the search loop does before it reports success.
    robot.drive_to(found.0, found.1, false);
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
        other_paths: robot.world.trails[1..].to_vec(),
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
    (trace, img)
}

#[test]
fn scripted_episode_picture_and_replay() {
    let (trace, img) = run(1);
    let out = std::env::temp_dir().join("mllm-search-episode.png");
    img.save(&out).unwrap();
    // The same seed replays the same episode, bit for bit.
    let (again, img2) = run(1);
    assert_eq!(
        serde_json::to_string(&trace).unwrap(),
        serde_json::to_string(&again).unwrap()
    );
    assert_eq!(img, img2);
    // Red and green paths are on the picture.
    let reds = img.pixels().filter(|p| p.0 == [220, 20, 30]).count();
    let greens = img.pixels().filter(|p| p.0 == [20, 150, 40]).count();
    assert!(reds > 200 && greens > 50, "reds {reds} greens {greens}");
}
