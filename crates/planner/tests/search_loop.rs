//! The whole search offline: the offline reasoner reads the schedule, the region planner sends
//! the robot to the right ward, the waypoint planner plans the path, the robot finds the nurse
//! among look-alikes, and the episode counts as a success.

use mllm_search_map::bundle::GraphDocument;
use mllm_search_map::floorplan::Environment;
use mllm_search_map::tmg::{TmgParams, build_waypoint_graph};
use mllm_search_mllm::offline::OfflineReasoner;
use mllm_search_planner::region::MapView;
use mllm_search_planner::search::{SearchConfig, SearchInputs, run_search};
use mllm_search_sim::episode::{Episode, EpisodeSpec};
use mllm_search_sim::itinerary::{Itinerary, Stay};
use mllm_search_sim::person::{Appearance, Person};
use mllm_search_sim::robot::{Pose, SimRobot};
use mllm_search_sim::world::World;

fn stay(region: &str, from: u32, to: u32, near: Option<&str>) -> Stay {
    Stay {
        region: region.into(),
        from,
        to,
        activity: String::new(),
        near: near.map(String::from),
    }
}

#[test]
fn offline_search_finds_the_scheduled_person() {
    let env = Environment::builtin("hospital").unwrap();
    let grid = env.rasterise(0.05);
    let graph = build_waypoint_graph(&grid, &env.regions, &TmgParams::default()).unwrap();
    let doc = GraphDocument::new("hospital", &graph, &env.objects);
    let at = |region: &str| {
        let r = doc.regions.iter().find(|r| r.id == region).unwrap();
        let w = &doc.waypoints[r.waypoints[0] - 1];
        (w.x, w.y)
    };
    let target_look = Appearance {
        role: "nurse".into(),
        clothing: "blue scrubs".into(),
        accessories: vec!["glasses".into()],
    };
    let nurse = Person::new(
        "Nurse Ito",
        target_look.clone(),
        Itinerary(vec![stay("icu", 590, 700, Some("bed"))]),
        at("icu"),
    );
    let mut people = vec![nurse];
    for (k, region) in ["main_lobby", "patient_ward", "exam_rooms", "staff_lounge"]
        .iter()
        .enumerate()
    {
        let look = Appearance {
            role: "nurse".into(),
            clothing: "blue scrubs".into(),
            accessories: vec![],
        };
        people.push(Person::new(
            &format!("look-alike {k}"),
            look,
            Itinerary(vec![stay(region, 590, 700, None)]),
            at(region),
        ));
    }
    let world = World::new(&grid, doc.clone(), people, 595.0 * 60.0, 11);
    let start = at("main_lobby");
    let mut robot = SimRobot::new(
        world,
        &grid,
        Pose {
            x: start.0,
            y: start.1,
            theta: -1.57,
        },
        600.0 * 60.0 + 1200.0,
        3,
    );
    robot.world.run_until(600.0 * 60.0);
    let mut episode = Episode::new(
        EpisodeSpec {
            target: 0,
            start_s: 600.0 * 60.0,
            time_limit_s: 1200.0,
            success_distance_m: 3.0,
        },
        &robot,
    );
    let database = vec![
        "Nurse Ito schedule: 08:00-09:30 medication round in the Patient Ward.".to_string(),
        "Nurse Ito schedule: 09:50-11:30 monitoring patients in the ICU.".to_string(),
        "Cafeteria menu: pasta.".to_string(),
    ];
    let inputs = SearchInputs {
        doc: &doc,
        grid: &grid,
        query: "Find Nurse Ito, a nurse in blue scrubs with glasses, and ask her to come to the lobby.",
        appearance: &target_look,
        database: &database,
        image: None,
        view: MapView::Text,
    };
    let found = run_search(
        &mut robot,
        &mut episode,
        &OfflineReasoner,
        &inputs,
        &SearchConfig::default(),
    );
    assert_eq!(found.error, None);
    let trace = episode.finish(&robot, found.found);
    assert!(trace.result.success, "{:?}", trace.result);
    assert_eq!(
        trace.decisions[0]["chosen"], "ICU",
        "the schedule puts her in the ICU now: {}",
        trace.decisions[0]
    );
    assert!(trace.result.reasoning_calls >= 2);
    eprintln!("offline search: {:?}", trace.result);
}
