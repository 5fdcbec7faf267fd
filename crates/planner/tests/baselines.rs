//! The comparison baselines of section V-E in a small hospital episode: with a complete
//! schedule and a person who stays put, the HMM and MDP planners go to the scheduled region
//! first and find them; the random walk is reproducible by seed; the user-model answer is
//! checked like every other.

use mllm_search_map::bundle::GraphDocument;
use mllm_search_map::floorplan::Environment;
use mllm_search_map::grid::OccupancyGrid;
use mllm_search_map::tmg::{TmgParams, build_waypoint_graph};
use mllm_search_mllm::offline::OfflineReasoner;
use mllm_search_planner::method::Method;
use mllm_search_planner::probabilities::{check_probabilities, user_model};
use mllm_search_planner::region::MapView;
use mllm_search_planner::search::{SearchConfig, SearchInputs, run_search};
use mllm_search_sim::episode::{Episode, EpisodeSpec, EpisodeTrace};
use mllm_search_sim::itinerary::{Itinerary, Stay};
use mllm_search_sim::person::{Appearance, Person};
use mllm_search_sim::robot::{Pose, SimRobot};
use mllm_search_sim::world::World;
use serde_json::json;

fn site() -> (OccupancyGrid, GraphDocument) {
    let env = Environment::builtin("hospital").unwrap();
    let grid = env.rasterise(0.05);
    let graph = build_waypoint_graph(&grid, &env.regions, &TmgParams::default()).unwrap();
    let doc = GraphDocument::new("hospital", &graph, &env.objects);
    (grid, doc)
}

fn episode(grid: &OccupancyGrid, doc: &GraphDocument, method: Method, seed: u64) -> EpisodeTrace {
    let at = |region: &str| {
        let r = doc.regions.iter().find(|r| r.id == region).unwrap();
        let w = &doc.waypoints[r.waypoints[0] - 1];
        (w.x, w.y)
    };
    let look = Appearance {
        role: "doctor".into(),
        clothing: "white coat".into(),
        accessories: vec!["stethoscope".into()],
    };
    let stay = |region: &str| Stay {
        region: region.into(),
        from: 540,
        to: 720,
        activity: String::new(),
        near: None,
    };
    let people = vec![
        Person::new(
            "Dr. Rivera",
            look.clone(),
            Itinerary(vec![stay("recovery_ward")]),
            at("recovery_ward"),
        ),
        Person::new(
            "Dr. Haddad",
            Appearance {
                accessories: vec!["glasses".into()],
                ..look.clone()
            },
            Itinerary(vec![stay("exam_rooms")]),
            at("exam_rooms"),
        ),
    ];
    let world = World::new(grid, doc.clone(), people, 600.0 * 60.0 - 20.0, 5);
    let start = at("main_lobby");
    let mut robot = SimRobot::new(
        world,
        grid,
        Pose {
            x: start.0,
            y: start.1,
            theta: 0.0,
        },
        600.0 * 60.0 + 1800.0,
        9,
    );
    robot.world.run_until(600.0 * 60.0);
    let mut ep = Episode::new(
        EpisodeSpec {
            target: 0,
            start_s: 600.0 * 60.0,
            time_limit_s: 1800.0,
            success_distance_m: 3.0,
        },
        &robot,
    );
    let database = vec![
        "Dr. Maya Rivera's schedule: 09:00-12:00 post-op reviews in the Recovery Ward".to_string(),
        "Cafeteria menu: soup.".to_string(),
    ];
    let inputs = SearchInputs {
        doc,
        grid,
        query: "Find Dr. Maya Rivera, a doctor in a white coat with a stethoscope.",
        appearance: &look,
        database: &database,
        image: None,
        view: MapView::Text,
    };
    let cfg = SearchConfig {
        method,
        seed,
        ..SearchConfig::default()
    };
    let out = run_search(&mut robot, &mut ep, &OfflineReasoner, &inputs, &cfg);
    assert_eq!(out.error, None);
    ep.finish(&robot, out.found)
}

fn regions_chosen(t: &EpisodeTrace) -> Vec<String> {
    t.decisions
        .iter()
        .filter(|d| d["kind"] == "region")
        .map(|d| d["chosen"].as_str().unwrap().to_string())
        .collect()
}

#[test]
fn hmm_and_mdp_go_to_the_scheduled_region_first_and_find_a_static_person() {
    let (grid, doc) = site();
    for m in [Method::Hmm, Method::Mdp] {
        let t = episode(&grid, &doc, m, 0);
        let chosen = regions_chosen(&t);
        assert_eq!(
            chosen.first().map(String::as_str),
            Some("Recovery Ward"),
            "{m}: {chosen:?}"
        );
        assert!(t.result.success, "{m}: {:?}", t.result);
        // The user model was asked for and logged with its tokens.
        let model = t
            .decisions
            .iter()
            .find(|d| d["kind"] == "probabilities")
            .unwrap();
        assert!(
            model["now"]["Recovery Ward"].as_f64().unwrap() > 0.4,
            "{model}"
        );
        assert!(model["cost"]["prompt_tokens"].as_u64().unwrap() > 100);
        // The look-alike in the Exam Rooms never passed the close look.
        assert!(
            t.decisions
                .iter()
                .filter(|d| d["kind"] == "verify" && d["match"] == true)
                .all(|d| d["track"] == 0)
        );
    }
}

#[test]
fn the_random_walk_is_reproducible_by_seed() {
    let (grid, doc) = site();
    let a = episode(&grid, &doc, Method::RandomWalk, 1);
    let b = episode(&grid, &doc, Method::RandomWalk, 1);
    assert_eq!(regions_chosen(&a), regions_chosen(&b));
    assert_eq!(a.robot_path, b.robot_path);
    let others: Vec<Vec<String>> = (2..6)
        .map(|s| regions_chosen(&episode(&grid, &doc, Method::RandomWalk, s)))
        .collect();
    assert!(
        others.iter().any(|o| *o != regions_chosen(&a)),
        "seeds change the walk"
    );
    // No model call picks its regions.
    assert!(
        a.decisions
            .iter()
            .filter(|d| d["kind"] == "region")
            .all(|d| d.get("cost").is_none())
    );
}

#[test]
fn a_user_model_answer_must_cover_every_region() {
    let names = vec!["ICU".to_string(), "Main Lobby".to_string()];
    let check = check_probabilities(&names);
    let good = json!({"now": {"ICU": 0.6, "Main Lobby": 0.2}, "later": {"ICU": 0.5, "Main Lobby": 0.5}, "stay": 0.8});
    check(&good).unwrap();
    let m = user_model(&good, &names);
    assert!((m.now[0] - 0.75).abs() < 1e-12, "normalised: {:?}", m.now);
    let missing =
        json!({"now": {"ICU": 1.0}, "later": {"ICU": 0.5, "Main Lobby": 0.5}, "stay": 0.8});
    assert!(
        check(&missing)
            .unwrap_err()
            .contains("leaves out \"Main Lobby\"")
    );
    let unknown = json!({"now": {"ICU": 0.5, "Main Lobby": 0.5, "Cafeteria": 0.1}, "later": {"ICU": 0.5, "Main Lobby": 0.5}, "stay": 0.8});
    assert!(check(&unknown).unwrap_err().contains("Cafeteria"));
    let bad = json!({"now": {"ICU": 0.5, "Main Lobby": 0.5}, "later": {"ICU": 0.5, "Main Lobby": 0.5}, "stay": 2});
    assert!(check(&bad).unwrap_err().contains("stay"));
}
