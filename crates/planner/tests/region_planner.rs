//! The region planner end to end on the built-in hospital with the offline reasoner, and the
//! answer checks with hand-made bad answers.

use mllm_search_map::bundle::GraphDocument;
use mllm_search_map::floorplan::Environment;
use mllm_search_map::tmg::{TmgParams, build_waypoint_graph};
use mllm_search_mllm::ask::ask;
use mllm_search_mllm::offline::OfflineReasoner;
use mllm_search_mllm::task::Visit;
use mllm_search_planner::region::{
    MapView, RegionInputs, check_region_answer, pick_region, region_request, region_scores,
};
use serde_json::json;

fn hospital() -> GraphDocument {
    let env = Environment::builtin("hospital").unwrap();
    let graph =
        build_waypoint_graph(&env.rasterise(0.05), &env.regions, &TmgParams::default()).unwrap();
    GraphDocument::new("environment hospital", &graph, &env.objects)
}

#[test]
fn offline_reasoner_follows_the_schedule() {
    let doc = hospital();
    let context = vec![
        "Dr. Rivera: 09:00-11:00 surgery in the Operating Room.".to_string(),
        "Staff Lounge closed for cleaning until 12:00.".to_string(),
    ];
    let history = vec![Visit {
        region: "Main Lobby".into(),
        time: "09:50".into(),
    }];
    let inp = RegionInputs {
        doc: &doc,
        time: "10:00",
        query: "Find Dr. Rivera, a surgeon in green scrubs.",
        context: &context,
        current_waypoint: 40,
        history: &history,
    };
    let req = region_request(&inp, MapView::Text, None);
    assert!(req.user.contains("Dr. Rivera") && req.user.contains("m away)"));
    let names: Vec<String> = doc.regions.iter().map(|r| r.name.clone()).collect();
    let answer = ask(&OfflineReasoner, &req, &check_region_answer(&names), 3).unwrap();
    assert_eq!(answer.reasks, 0);
    let scores = region_scores(&answer.json);
    assert_eq!(scores.len(), 11);
    assert_eq!(
        pick_region(&scores, &names).unwrap().region,
        "Operating Room"
    );
    let lounge = scores.iter().find(|s| s.region == "Staff Lounge").unwrap();
    assert_eq!(lounge.likelihood, 0.0);
    let lobby = scores.iter().find(|s| s.region == "Main Lobby").unwrap();
    // Searched ten minutes ago: a third of the way back to the full 10.
    assert_eq!(lobby.recency, 3.0);
}

#[test]
fn bad_answers_are_named() {
    let names = vec!["Main Lobby".to_string(), "ICU".to_string()];
    let check = check_region_answer(&names);
    let ok = json!({"regions": [
        {"region": "Main Lobby", "likelihood": 1, "proximity": 2, "recency": 3, "reason": "r"},
        {"region": "ICU", "likelihood": 9, "proximity": 2, "recency": 3, "reason": "r"}]});
    assert!(check(&ok).is_ok());
    let keyed = json!({"regions": {"Main Lobby": {"likelihood": 1, "proximity": 2, "recency": 3, "reason": "r"},
        "ICU": {"likelihood": 9, "proximity": 2, "recency": 3, "reason": "r"}}});
    assert!(check(&keyed).is_ok());
    assert!(
        mllm_search_mllm::schema::validate(
            &keyed,
            &mllm_search_planner::region::region_schema(&names)
        )
        .is_ok()
    );
    let out_of_range = json!({"regions": {"Main Lobby": {"likelihood": 1, "proximity": 20, "recency": 3, "reason": "r"},
        "ICU": {"likelihood": 9, "proximity": 2, "recency": 3, "reason": "r"}}});
    assert!(check(&out_of_range).unwrap_err().contains("proximity"));
    let missing = json!({"regions": [{"region": "ICU", "likelihood": 9, "proximity": 2, "recency": 3, "reason": "r"}]});
    assert!(
        check(&missing)
            .unwrap_err()
            .contains("leaves out \"Main Lobby\"")
    );
    let unknown = json!({"regions": [{"region": "Cafeteria", "likelihood": 9, "proximity": 2, "recency": 3, "reason": "r"}]});
    assert!(check(&unknown).unwrap_err().contains("Cafeteria"));
    let twice = json!({"regions": [
        {"region": "ICU", "likelihood": 9, "proximity": 2, "recency": 3, "reason": "r"},
        {"region": "ICU", "likelihood": 1, "proximity": 2, "recency": 3, "reason": "r"}]});
    assert!(check(&twice).unwrap_err().contains("more than once"));
    let scores = region_scores(&ok);
    assert_eq!(pick_region(&scores, &names).unwrap().region, "ICU");
}

#[test]
fn image_view_attaches_the_map() {
    let doc = hospital();
    let inp = RegionInputs {
        doc: &doc,
        time: "08:00",
        query: "Find the nurse.",
        context: &[],
        current_waypoint: 1,
        history: &[],
    };
    let req = region_request(&inp, MapView::Image, Some(&[1, 2, 3]));
    assert_eq!(req.images.len(), 1);
    assert!(!req.user.contains("m away)"));
    let both = region_request(&inp, MapView::Both, Some(&[1, 2, 3]));
    assert!(both.user.contains("m away)") && both.images.len() == 1);
}
