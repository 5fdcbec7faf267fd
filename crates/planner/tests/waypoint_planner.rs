//! The waypoint planner on the built-in hospital: Yen's candidate paths, O_w, the offline
//! reasoner's ranked plan, and the eq. 9 feasibility loop with answers that name a non-edge or
//! a waypoint that does not exist, down to the fallback to the shortest path.

use mllm_search_map::bundle::GraphDocument;
use mllm_search_map::floorplan::Environment;
use mllm_search_map::tmg::{TmgParams, WaypointGraph, build_waypoint_graph};
use mllm_search_mllm::offline::OfflineReasoner;
use mllm_search_planner::region::MapView;
use mllm_search_planner::waypoint::{
    WaypointInputs, candidate_paths, check_plan, object_waypoints, plan_path, plan_waypoints,
    waypoint_request,
};
use serde_json::json;

mod common;
use common::Scripted;

fn hospital() -> (
    mllm_search_map::grid::OccupancyGrid,
    WaypointGraph,
    GraphDocument,
) {
    let env = Environment::builtin("hospital").unwrap();
    let grid = env.rasterise(0.05);
    let graph = build_waypoint_graph(&grid, &env.regions, &TmgParams::default()).unwrap();
    let doc = GraphDocument::new("environment hospital", &graph, &env.objects);
    (grid, graph, doc)
}

fn plan_json(path: &[usize]) -> String {
    let steps: Vec<_> = path.windows(2).map(|w| json!({"coordinate": w[0], "next_waypoints": [{"waypoint": w[1], "objects": []}], "reason": "r"})).collect();
    json!({"ranking": [{"path_num": 1, "score": 5, "reason": "r"}], "waypoints": steps}).to_string()
}

#[test]
fn yen_gives_distinct_loopless_paths_shortest_first() {
    let (_, graph, doc) = hospital();
    let lobby = doc
        .regions
        .iter()
        .find(|r| r.name == "Main Lobby")
        .unwrap()
        .waypoints[0];
    let or = *doc
        .regions
        .iter()
        .find(|r| r.name == "Operating Room")
        .unwrap()
        .waypoints
        .last()
        .unwrap();
    let paths = candidate_paths(&graph, lobby, or, 4);
    assert_eq!(paths.len(), 4);
    for w in paths.windows(2) {
        assert!(w[0].length_m <= w[1].length_m + 1e-9);
        assert_ne!(w[0].waypoints, w[1].waypoints);
    }
    for p in &paths {
        assert_eq!(p.waypoints.first(), Some(&lobby));
        assert_eq!(p.waypoints.last(), Some(&or));
        let mut seen = p.waypoints.clone();
        seen.sort();
        seen.dedup();
        assert_eq!(seen.len(), p.waypoints.len(), "loopless");
        assert!(p.waypoints.windows(2).all(|w| graph.has_edge(w[0], w[1])));
    }
}

#[test]
fn objects_go_to_waypoints_that_see_them() {
    let (grid, _, doc) = hospital();
    let ow = object_waypoints(&doc, Some(&grid));
    let total: usize = ow.iter().map(|o| o.objects.len()).sum();
    assert_eq!(total, doc.objects.len(), "every object is assigned");
    // Most objects are seen from their waypoint: compare with the assignment that ignores walls.
    let plain = object_waypoints(&doc, None);
    let moved = ow
        .iter()
        .zip(&plain)
        .filter(|(a, b)| a.objects != b.objects)
        .count();
    assert!(moved > 0, "walls must change some assignments");
    let beds = ow
        .iter()
        .filter(|o| o.objects.iter().any(|l| l == "bed"))
        .count();
    assert!(beds >= 3);
}

#[test]
fn offline_plan_is_feasible_and_prefers_relevant_objects() {
    let (grid, graph, doc) = hospital();
    let ow = object_waypoints(&doc, Some(&grid));
    let from = doc
        .regions
        .iter()
        .find(|r| r.name == "Main Lobby")
        .unwrap()
        .waypoints[0];
    let to = *doc
        .regions
        .iter()
        .find(|r| r.name == "Patient Ward")
        .unwrap()
        .waypoints
        .last()
        .unwrap();
    let paths = candidate_paths(&graph, from, to, 5);
    let inp = WaypointInputs {
        doc: &doc,
        time: "10:00",
        query: "Find the nurse who is checking the beds and monitors.",
        context: &[],
        history: "none",
        current_waypoint: from,
        destination: to,
        region: "Patient Ward",
        paths: &paths,
        objects: &ow,
    };
    let req = waypoint_request(&inp, MapView::Text, None, true);
    assert!(req.user.contains("path 1:") && req.user.contains("step by step"));
    let no_scot = waypoint_request(&inp, MapView::Text, None, false);
    assert!(!no_scot.user.contains("step by step"));
    let d = plan_path(&OfflineReasoner, &req, &graph, &inp, 3).unwrap();
    assert!(!d.fell_back);
    assert_eq!(d.path.first(), Some(&from));
    assert_eq!(d.path.last(), Some(&to));
    assert!(d.path.windows(2).all(|w| graph.has_edge(w[0], w[1])));
}

#[test]
fn infeasible_plans_are_re_planned_then_fall_back() {
    let (_, graph, doc) = hospital();
    let from = 1;
    let paths = candidate_paths(&graph, from, 40, 3);
    let to = 40;
    let good = paths[1].waypoints.clone();
    let non_edge = vec![from, to];
    let missing = vec![from, 9999, to];
    let inp = WaypointInputs {
        doc: &doc,
        time: "10:00",
        query: "q",
        context: &[],
        history: "none",
        current_waypoint: from,
        destination: to,
        region: "Main Lobby",
        paths: &paths,
        objects: &[],
    };
    let req = waypoint_request(&inp, MapView::Text, None, true);
    let check = check_plan(&graph, from, to);
    let e = check(&serde_json::from_str(&plan_json(&non_edge)).unwrap()).unwrap_err();
    assert!(e.contains("not joined by an edge"), "{e}");
    let e = check(&serde_json::from_str(&plan_json(&missing)).unwrap()).unwrap_err();
    assert!(e.contains("9999") && e.contains("does not exist"), "{e}");
    // A non-edge, then a feasible plan: one re-plan.
    let m = Scripted::new(&[plan_json(&non_edge), plan_json(&good)]);
    let d = plan_path(&m, &req, &graph, &inp, 3).unwrap();
    assert!(!d.fell_back);
    assert_eq!(d.answer.as_ref().unwrap().reasks, 1);
    assert_eq!(d.path, good);
    // Never feasible: the shortest path after the bound, and it says so.
    let m = Scripted::new(&[plan_json(&missing)]);
    let d = plan_path(&m, &req, &graph, &inp, 2).unwrap();
    assert!(d.fell_back);
    assert_eq!(d.path, paths[0].waypoints);
    assert!(d.error.unwrap().contains("does not exist"));
    assert_eq!(
        plan_waypoints(&serde_json::from_str(&plan_json(&good)).unwrap()),
        good
    );
}

#[test]
fn malformed_plans_are_errors_not_panics() {
    let (_, graph, _) = hospital();
    let check = check_plan(&graph, 1, 40);
    for bad in [
        json!({}),
        json!({"waypoints": []}),
        json!({"waypoints": [{"coordinate": 1}, {"coordinate": 2, "next_waypoints": []}]}),
        json!({"waypoints": "x"}),
    ] {
        assert!(check(&bad).is_err(), "{bad}");
    }
}
