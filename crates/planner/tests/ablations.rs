//! The ablation variants of section V-D on the built-in hospital: the region prompt and schema
//! without a score or without scores, the plain waypoint prompt, the single-stage plan with its
//! checks, and the method names.

use mllm_search_map::bundle::GraphDocument;
use mllm_search_map::floorplan::Environment;
use mllm_search_map::tmg::{TmgParams, WaypointGraph, build_waypoint_graph};
use mllm_search_mllm::MllmError;
use mllm_search_mllm::ask::ask;
use mllm_search_mllm::offline::OfflineReasoner;
use mllm_search_mllm::task::{RegionRoute, Visit};
use mllm_search_planner::method::Method;
use mllm_search_planner::region::{
    MapView, RegionInputs, RegionVariant, check_region_answer_for, region_request,
    region_request_for,
};
use mllm_search_planner::single_stage::{check_single_stage, single_stage_request};
use mllm_search_planner::waypoint::{
    WaypointInputs, candidate_paths, object_waypoints, waypoint_request,
};
use serde_json::json;

mod common;
use common::Scripted;

fn hospital() -> (WaypointGraph, GraphDocument) {
    let env = Environment::builtin("hospital").unwrap();
    let graph =
        build_waypoint_graph(&env.rasterise(0.05), &env.regions, &TmgParams::default()).unwrap();
    let doc = GraphDocument::new("hospital", &graph, &env.objects);
    (graph, doc)
}

fn names(doc: &GraphDocument) -> Vec<String> {
    doc.regions.iter().map(|r| r.name.clone()).collect()
}

const CONTEXT: [&str; 2] = [
    "Dr. Rivera's schedule: 09:00-11:00 surgery in the Operating Room",
    "Staff Lounge closed for cleaning until 12:00.",
];

fn inputs<'a>(
    doc: &'a GraphDocument,
    context: &'a [String],
    history: &'a [Visit],
) -> RegionInputs<'a> {
    RegionInputs {
        doc,
        time: "10:00",
        query: "Find Dr. Rivera, a surgeon in green scrubs.",
        context,
        current_waypoint: 1,
        history,
    }
}

#[test]
fn method_names_round_trip_and_typos_list_the_methods() {
    for m in Method::ALL {
        assert_eq!(m.name().parse::<Method>().unwrap(), m);
        assert!(!m.summary().is_empty() && !m.label().is_empty());
    }
    assert_eq!("No_Recency".parse::<Method>().unwrap(), Method::NoRecency);
    let e = "mllm-serch".parse::<Method>().unwrap_err();
    assert!(
        e.contains("mllm-search") && e.contains("random-walk"),
        "{e}"
    );
    assert_eq!(Method::ALL.iter().filter(|m| m.is_baseline()).count(), 3);
}

#[test]
fn the_full_prompt_keeps_fig3_and_ablations_drop_their_score() {
    let (_, doc) = hospital();
    let context: Vec<String> = CONTEXT.iter().map(|s| s.to_string()).collect();
    let inp = inputs(&doc, &context, &[]);
    let full = region_request(&inp, MapView::Text, None);
    for item in [
        "1. A likelihood score",
        "2. A proximity score",
        "3. A recency score",
    ] {
        assert!(full.user.contains(item), "{item} missing:\n{}", full.user);
    }
    assert!(
        full.user
            .contains(r#""likelihood": <score>, "proximity": <score>, "recency": <score>"#)
    );
    let no_p = region_request_for(
        &inp,
        MapView::Text,
        None,
        &RegionVariant::without("proximity"),
    );
    assert!(!no_p.user.contains("proximity score"), "{}", no_p.user);
    assert!(
        no_p.user.contains("1. A likelihood score") && no_p.user.contains("2. A recency score")
    );
    let required =
        &no_p.schema.as_ref().unwrap()["properties"]["regions"]["properties"]["ICU"]["required"];
    assert_eq!(required, &json!(["likelihood", "recency", "reason"]));
    let direct = region_request_for(&inp, MapView::Text, None, &RegionVariant::direct());
    assert!(
        !direct.user.contains("likelihood score")
            && direct.user.contains(r#"{"region": "<region_name>""#)
    );
    // The offline reasoner answers each variant in its own shape, and the checks accept it.
    let n = names(&doc);
    for v in [
        RegionVariant::without("likelihood"),
        RegionVariant::without("recency"),
        RegionVariant::direct(),
    ] {
        let req = region_request_for(&inp, MapView::Text, None, &v);
        let a = ask(
            &OfflineReasoner,
            &req,
            &check_region_answer_for(&n, v.clone()),
            0,
        )
        .unwrap();
        if v.direct {
            assert_eq!(a.json["region"], "Operating Room");
        } else {
            assert!(
                a.json["regions"]["ICU"]
                    .get(v.scores.first().unwrap().as_str())
                    .is_some()
            );
        }
    }
}

#[test]
fn a_direct_answer_naming_no_region_is_re_asked() {
    let (_, doc) = hospital();
    let context: Vec<String> = vec![];
    let inp = inputs(&doc, &context, &[]);
    let v = RegionVariant::direct();
    let req = region_request_for(&inp, MapView::Text, None, &v);
    let n = names(&doc);
    let fake = Scripted::new(&[
        json!({"region": "Cafeteria", "reason": "hungry"}).to_string(),
        json!({"region": "ICU", "reason": "emergency"}).to_string(),
    ]);
    let a = ask(&fake, &req, &check_region_answer_for(&n, v), 3).unwrap();
    assert_eq!((a.json["region"].as_str(), a.reasks), (Some("ICU"), 1));
}

#[test]
fn the_plain_waypoint_prompt_asks_for_a_list() {
    let (graph, doc) = hospital();
    let objects = object_waypoints(&doc, None);
    let dest = doc.waypoints.len();
    let paths = candidate_paths(&graph, 1, dest, 3);
    let win = WaypointInputs {
        doc: &doc,
        time: "10:00",
        query: "Find Dr. Rivera.",
        context: &[],
        history: "",
        current_waypoint: 1,
        destination: dest,
        region: "ICU",
        paths: &paths,
        objects: &objects,
    };
    let scot = waypoint_request(&win, MapView::Text, None, true);
    let plain = waypoint_request(&win, MapView::Text, None, false);
    assert!(scot.user.contains("next_waypoints") && scot.user.contains("Think spatially"));
    assert!(!plain.user.contains("next_waypoints") && !plain.user.contains("Think spatially"));
    assert!(
        plain.user.contains(r#""path": [<waypoint>"#),
        "{}",
        plain.user
    );
    assert!(
        plain.schema.as_ref().unwrap()["required"]
            .to_string()
            .contains("path")
    );
}

#[test]
fn single_stage_plans_region_and_path_in_one_checked_answer() {
    let (graph, doc) = hospital();
    let context: Vec<String> = CONTEXT.iter().map(|s| s.to_string()).collect();
    let inp = inputs(&doc, &context, &[]);
    let n = names(&doc);
    let dist = mllm_search_planner::distance::distances_from(&graph, 1);
    let routes: Vec<RegionRoute> = doc
        .regions
        .iter()
        .map(|r| {
            let dest = *r
                .waypoints
                .iter()
                .min_by(|&&a, &&b| dist[a - 1].total_cmp(&dist[b - 1]))
                .unwrap();
            RegionRoute {
                region: r.name.clone(),
                paths: candidate_paths(&graph, 1, dest, 2),
            }
        })
        .collect();
    let objects = object_waypoints(&doc, None);
    let req = single_stage_request(&inp, &routes, &objects, MapView::Text, None);
    assert!(req.user.contains("likelihood score") && req.user.contains("Operating Room: 1 ->"));
    let rw: Vec<Vec<usize>> = doc.regions.iter().map(|r| r.waypoints.clone()).collect();
    let check = check_single_stage(&n, &rw, &graph, 1);
    let a = ask(&OfflineReasoner, &req, &check, 0).unwrap();
    assert_eq!(a.json["region"], "Operating Room");
    let k = n.iter().position(|x| x == "Operating Room").unwrap();
    let last =
        a.json["waypoints"].as_array().unwrap().last().unwrap()["next_waypoints"][0]["waypoint"]
            .as_u64()
            .unwrap() as usize;
    assert!(rw[k].contains(&last));
    // A plan that ends outside the chosen region, or jumps along a non-edge, is named.
    let mut wrong = a.json.clone();
    wrong["region"] = json!("ICU");
    let e = check(&wrong).unwrap_err();
    assert!(e.contains("not in ICU"), "{e}");
    let mut jump = a.json.clone();
    let steps = jump["waypoints"].as_array_mut().unwrap();
    let far = *rw[k].last().unwrap();
    steps.truncate(1);
    steps[0]["next_waypoints"][0]["waypoint"] = json!(far);
    if !graph.has_edge(1, far) {
        let e = check(&jump).unwrap_err();
        assert!(e.contains("not joined by an edge"), "{e}");
    }
    // A model that never gets it right costs the bounded number of calls.
    let fake = Scripted::new(&[wrong.to_string()]);
    let err = ask(&fake, &req, &check, 2).unwrap_err();
    assert!(
        matches!(err, MllmError::InvalidAnswer { attempts: 3, .. }),
        "{err}"
    );
    assert_eq!(fake.calls(), 3);
}
