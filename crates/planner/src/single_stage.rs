//! The single-stage ablation (MLLM-Search w/ SS, section V-D): one MLLM call scores the regions
//! (Fig. 3) and plans the path to the chosen one (Fig. 4) together, with the candidate paths to
//! every region in the prompt. The same checks apply: every region scored once, the chosen
//! region exists, the plan is feasible on the graph (eq. 9) and ends in that region.

use std::collections::HashSet;

use mllm_search_map::tmg::WaypointGraph;
use mllm_search_mllm::task::{
    CandidatePath, RegionRoute, SINGLE_STAGE, SingleStageTask, WaypointObjects,
};
use mllm_search_mllm::{MllmRequest, PngImage};
use serde_json::{Value, json};

use crate::region::{
    MapView, REGION_SYSTEM, RegionInputs, RegionVariant, check_region_answer, context_text,
    history_text, region_schema, region_task,
};
use crate::waypoint::{check_plan, plan_waypoints, waypoint_schema};

/// The prompt text, with `{placeholders}`.
pub const SINGLE_STAGE_PROMPT: &str = include_str!("../../../prompts/single_stage.txt");

/// The single-stage request: `routes` are the candidate paths to each region (in map order),
/// `objects` O_w.
pub fn single_stage_request(
    inp: &RegionInputs,
    routes: &[RegionRoute],
    objects: &[WaypointObjects],
    view: MapView,
    image: Option<&[u8]>,
) -> MllmRequest {
    let regions = region_task(inp, &RegionVariant::full());
    let names: Vec<String> = regions.regions.iter().map(|r| r.name.clone()).collect();
    let on_paths: HashSet<usize> = routes
        .iter()
        .flat_map(|r| r.paths.iter().flat_map(|p| p.waypoints.iter().copied()))
        .collect();
    let w_objects: Vec<WaypointObjects> = objects
        .iter()
        .filter(|o| on_paths.contains(&o.waypoint) && !o.objects.is_empty())
        .cloned()
        .collect();
    let context = context_text(inp.context);
    let history = history_text(inp.history);
    let objects_text = regions
        .regions
        .iter()
        .map(|r| format!("{}: {}", r.name, r.objects.join(", ")))
        .collect::<Vec<_>>()
        .join("; ");
    let path_line = |p: &CandidatePath| {
        p.waypoints
            .iter()
            .map(|w| w.to_string())
            .collect::<Vec<_>>()
            .join(" -> ")
    };
    let paths_text = routes
        .iter()
        .map(|r| {
            let ps: Vec<String> = r
                .paths
                .iter()
                .map(|p| format!("{} ({:.1} m)", path_line(p), p.length_m))
                .collect();
            format!("- {}: {}", r.region, ps.join(" | "))
        })
        .collect::<Vec<_>>()
        .join("\n");
    let wo_text = w_objects
        .iter()
        .map(|o| format!("{}: {}", o.waypoint, o.objects.join(", ")))
        .collect::<Vec<_>>()
        .join("; ");
    let map = match view {
        MapView::Image => {
            "The attached image is the waypoint map with numbered waypoints and region labels.\n"
                .to_string()
        }
        MapView::Text | MapView::Both => {
            let regions_text = regions
                .regions
                .iter()
                .map(|r| {
                    format!(
                        "- {} ({:.0} m away): {}",
                        r.name, r.distance_m, r.description
                    )
                })
                .collect::<Vec<_>>()
                .join("\n");
            let lead = if view == MapView::Both {
                "The attached image is the waypoint map. "
            } else {
                ""
            };
            format!(
                "{lead}The regions, with travel distances from your waypoint:\n{regions_text}\n"
            )
        }
    };
    let user = SINGLE_STAGE_PROMPT
        .replace("{time}", inp.time)
        .replace("{waypoint}", &inp.current_waypoint.to_string())
        .replace("{query}", inp.query)
        .replace("{context}", &context)
        .replace("{history}", &history)
        .replace("{objects}", &objects_text)
        .replace("{map}", &map)
        .replace("{paths}", &paths_text)
        .replace(
            "{waypoint_objects}",
            if wo_text.is_empty() { "none" } else { &wo_text },
        )
        .replace(
            "{region_names}",
            &names
                .iter()
                .map(|n| format!("\"{n}\""))
                .collect::<Vec<_>>()
                .join(", "),
        );
    let mut req = MllmRequest::new(SINGLE_STAGE, REGION_SYSTEM, &user);
    if view != MapView::Text
        && let Some(png) = image
    {
        req.images.push(PngImage {
            label: "waypoint map".into(),
            bytes: png.to_vec(),
        });
    }
    let mut schema = region_schema(&names);
    let plan = waypoint_schema();
    schema["required"] = json!(["regions", "region", "waypoints"]);
    schema["properties"]["region"] = json!({"type": "string", "enum": names});
    schema["properties"]["waypoints"] = plan["properties"]["waypoints"].clone();
    req.schema = Some(schema);
    let task = SingleStageTask {
        regions,
        routes: routes.to_vec(),
        waypoint_objects: w_objects,
    };
    req.task = Some(serde_json::to_value(&task).expect("task serialises"));
    req.max_tokens = 3072;
    req
}

/// Domain check: the region scores as [`check_region_answer`], a known chosen region, and a
/// feasible plan from `from` that ends at one of that region's waypoints.
pub fn check_single_stage<'a>(
    names: &'a [String],
    region_waypoints: &'a [Vec<usize>],
    graph: &'a WaypointGraph,
    from: usize,
) -> impl Fn(&Value) -> Result<(), String> + 'a {
    move |v: &Value| {
        check_region_answer(names)(v)?;
        let chosen = v["region"]
            .as_str()
            .ok_or("the answer has no \"region\" string")?;
        let k = names.iter().position(|n| n == chosen).ok_or_else(|| {
            format!(
                "the chosen region {chosen:?} is not a region of this map; the regions are {}",
                names.join(", ")
            )
        })?;
        let path = plan_waypoints(v);
        let last = *path.last().ok_or("the plan has no waypoints")?;
        if !region_waypoints[k].contains(&last) {
            return Err(format!(
                "the plan ends at waypoint {last}, which is not in {chosen}; end at one of {:?}",
                region_waypoints[k]
            ));
        }
        check_plan(graph, from, last)(v)
    }
}
