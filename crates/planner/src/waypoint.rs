//! The MLLM waypoint planner (Fig. 4, eq. 8-9): candidate paths by Yen's k-shortest paths on the
//! waypoint graph, waypoint-to-object assignments O_w, the spatial chain-of-thought (SCoT)
//! prompt, the feasibility check of eq. 9 with re-planning, and the fallback to the shortest path
//! when the model never gives a feasible plan.

use std::collections::HashSet;

use mllm_search_map::bundle::GraphDocument;
use mllm_search_map::grid::OccupancyGrid;
use mllm_search_map::tmg::WaypointGraph;
use mllm_search_mllm::ask::{Answer, ask};
use mllm_search_mllm::task::{CandidatePath, PathTask, WAYPOINT_PATH, WaypointObjects};
use mllm_search_mllm::{Mllm, MllmError, MllmRequest, PngImage};
use serde_json::{Value, json};

use crate::region::{MapView, REGION_SYSTEM, context_text};

/// The Fig. 4 text prompt, with `{placeholders}`.
pub const WAYPOINT_PROMPT: &str = include_str!("../../../prompts/waypoint_planner.txt");

/// The spatial chain-of-thought instruction (left out by the `no-scot` ablation).
pub const SCOT: &str = "Think spatially, step by step: walk the chosen path one waypoint at a time; at each step name the next waypoint and the objects at it, and say why the person might be there.";

/// O_w: every object goes to its closest waypoint that sees it (when a grid is given), else to
/// its closest waypoint. "Sees" means the Bresenham line from the waypoint towards the object's
/// centre reaches the centre, or first hits an obstacle cell within 0.25 m of the object's
/// footprint (objects are obstacles themselves, and wall-mounted ones sit in walls).
pub fn object_waypoints(doc: &GraphDocument, grid: Option<&OccupancyGrid>) -> Vec<WaypointObjects> {
    let mut out: Vec<WaypointObjects> = doc
        .waypoints
        .iter()
        .map(|w| WaypointObjects {
            waypoint: w.id,
            objects: Vec::new(),
        })
        .collect();
    let blocked = grid.map(|g| g.obstacle_mask());
    for o in &doc.objects {
        let ob = &o.object;
        let footprint = ob.footprint();
        let near_footprint = |x: f64, y: f64| {
            footprint.contains(x, y)
                || footprint
                    .points
                    .iter()
                    .zip(footprint.points.iter().cycle().skip(1))
                    .any(|(a, b)| {
                        mllm_search_map::floorplan::point_segment_distance((x, y), *a, *b) <= 0.25
                    })
        };
        let sees = |w: &mllm_search_map::tmg::Waypoint| -> bool {
            let (Some(g), Some(mask)) = (grid, &blocked) else {
                return true;
            };
            let Some(oc) = g.geometry.world_to_cell(ob.x, ob.y) else {
                return false;
            };
            let mut first_hit: Option<(usize, usize)> = None;
            mllm_search_map::bresenham::line(
                (w.cell[0] as i64, w.cell[1] as i64),
                (oc.0 as i64, oc.1 as i64),
                |x, y| {
                    let (x, y) = (x as usize, y as usize);
                    if mask[g.geometry.index(x, y)] {
                        first_hit = Some((x, y));
                        return false;
                    }
                    true
                },
            );
            match first_hit {
                None => true,
                Some((x, y)) => {
                    let (wx, wy) = g.geometry.cell_to_world(x, y);
                    near_footprint(wx, wy)
                }
            }
        };
        let mut by_distance: Vec<(f64, &mllm_search_map::tmg::Waypoint)> = doc
            .waypoints
            .iter()
            .map(|w| ((w.x - ob.x).hypot(w.y - ob.y), w))
            .collect();
        by_distance.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.id.cmp(&b.1.id)));
        let chosen = by_distance
            .iter()
            .find(|(_, w)| sees(w))
            .or(by_distance.first());
        if let Some((_, w)) = chosen {
            out[w.id - 1].objects.push(ob.label.clone());
        }
    }
    out
}

/// Up to `k` loopless shortest paths from `from` to `to` (ids), shortest first (Yen's algorithm
/// with Dijkstra on edge lengths).
pub fn candidate_paths(
    graph: &WaypointGraph,
    from: usize,
    to: usize,
    k: usize,
) -> Vec<CandidatePath> {
    let adj = graph.adjacency();
    let lengths: std::collections::HashMap<(usize, usize), u64> = graph
        .edges
        .iter()
        .flat_map(|e| {
            [
                ((e.a, e.b), (e.length * 1000.0) as u64),
                ((e.b, e.a), (e.length * 1000.0) as u64),
            ]
        })
        .collect();
    let paths = pathfinding::prelude::yen(
        &from,
        |&n| {
            adj[n - 1]
                .iter()
                .map(|&m| (m + 1, lengths[&(n, m + 1)]))
                .collect::<Vec<_>>()
        },
        |&n| n == to,
        k,
    );
    paths
        .into_iter()
        .enumerate()
        .map(|(i, (p, c))| CandidatePath {
            path_num: i + 1,
            waypoints: p,
            length_m: c as f64 / 1000.0,
        })
        .collect()
}

/// Everything eq. 8 takes.
pub struct WaypointInputs<'a> {
    /// The waypoint map.
    pub doc: &'a GraphDocument,
    /// Current time, "HH:MM".
    pub time: &'a str,
    /// Search query q_s.
    pub query: &'a str,
    /// Retrieved context Q'_db.
    pub context: &'a [String],
    /// Search history as text.
    pub history: &'a str,
    /// Robot's waypoint w_t.
    pub current_waypoint: usize,
    /// Destination waypoint w_{t+1}.
    pub destination: usize,
    /// Region r_{t+1}.
    pub region: &'a str,
    /// Candidate paths p_i.
    pub paths: &'a [CandidatePath],
    /// O_w.
    pub objects: &'a [WaypointObjects],
}

/// JSON Schema of the plan.
pub fn waypoint_schema() -> Value {
    let id = json!({"type": "integer", "minimum": 1});
    json!({
        "type": "object",
        "required": ["ranking", "waypoints"],
        "properties": {
            "ranking": {"type": "array", "items": {"type": "object", "required": ["path_num", "score"], "properties": {
                "path_num": id, "score": {"type": "integer", "enum": (0..=10).collect::<Vec<u32>>()}, "reason": {"type": "string"}}}},
            "waypoints": {"type": "array", "minItems": 1, "items": {"type": "object", "required": ["coordinate", "next_waypoints"], "properties": {
                "coordinate": id,
                "next_waypoints": {"type": "array", "minItems": 1, "items": {"type": "object", "required": ["waypoint"], "properties": {
                    "waypoint": id, "objects": {"type": "array", "items": {"type": "string"}}}}},
                "reason": {"type": "string"}}}}
        }
    })
}

/// JSON Schema of the plain plan of the `no-scot` ablation: the ranking and the waypoint list.
pub fn waypoint_schema_plain() -> Value {
    let id = json!({"type": "integer", "minimum": 1});
    json!({
        "type": "object",
        "required": ["ranking", "path"],
        "properties": {
            "ranking": {"type": "array", "items": {"type": "object", "required": ["path_num", "score"], "properties": {
                "path_num": id, "score": {"type": "integer", "enum": (0..=10).collect::<Vec<u32>>()}, "reason": {"type": "string"}}}},
            "path": {"type": "array", "minItems": 1, "items": id}
        }
    })
}

/// The answer format the plain (`no-scot`) prompt asks for instead of Fig. 4's step list.
const PLAIN_FORMAT: &str = r#"{"ranking": [{"path_num": <n>, "score": <score>, "reason": "<reason>"}, ...], "path": [<waypoint>, <waypoint>, ...]}"#;

/// Builds the waypoint-planner request; `scot: false` is the `no-scot` ablation.
pub fn waypoint_request(
    inp: &WaypointInputs,
    view: MapView,
    image: Option<&[u8]>,
    scot: bool,
) -> MllmRequest {
    let on_paths: HashSet<usize> = inp
        .paths
        .iter()
        .flat_map(|p| p.waypoints.iter().copied())
        .collect();
    let mut objects: Vec<&WaypointObjects> = inp
        .objects
        .iter()
        .filter(|o| on_paths.contains(&o.waypoint) && !o.objects.is_empty())
        .collect();
    objects.sort_by_key(|o| o.waypoint);
    let objects_text = if objects.is_empty() {
        "none".to_string()
    } else {
        objects
            .iter()
            .map(|o| format!("{}: {}", o.waypoint, o.objects.join(", ")))
            .collect::<Vec<_>>()
            .join("; ")
    };
    let paths_text = inp
        .paths
        .iter()
        .map(|p| {
            format!(
                "path {}: {} ({:.1} m)",
                p.path_num,
                p.waypoints
                    .iter()
                    .map(|w| w.to_string())
                    .collect::<Vec<_>>()
                    .join(" -> "),
                p.length_m
            )
        })
        .collect::<Vec<_>>()
        .join("\n");
    let context = context_text(inp.context);
    let map = match view {
        MapView::Image => {
            "The attached image is the waypoint map with numbered waypoints and region labels.\n"
                .to_string()
        }
        MapView::Text | MapView::Both => {
            let edges: Vec<String> = inp
                .doc
                .edges
                .iter()
                .filter(|e| on_paths.contains(&e.a) || on_paths.contains(&e.b))
                .map(|e| format!("{}-{}", e.a, e.b))
                .collect();
            let lead = if view == MapView::Both {
                "The attached image is the waypoint map. "
            } else {
                ""
            };
            format!(
                "{lead}Edges of the waypoint map near these paths: {}\n",
                edges.join(" ")
            )
        }
    };
    let user = WAYPOINT_PROMPT
        .replace("{time}", inp.time)
        .replace("{waypoint}", &inp.current_waypoint.to_string())
        .replace("{destination}", &inp.destination.to_string())
        .replace("{region}", inp.region)
        .replace("{query}", inp.query)
        .replace("{context}", &context)
        .replace("{history}", inp.history)
        .replace("{objects}", &objects_text)
        .replace("{paths}", &paths_text)
        .replace("{map}", &map)
        .replace("{scot}", if scot { SCOT } else { "" });
    // The plain prompt asks for the waypoint list, not the step-by-step walk of Fig. 4.
    let user = if scot {
        user
    } else {
        match (
            user.find("in this JSON format: "),
            user.find(". The plan must start"),
        ) {
            (Some(a), Some(b)) if a < b => format!(
                "{}in this JSON format: {PLAIN_FORMAT}{}",
                &user[..a],
                &user[b..]
            ),
            _ => user,
        }
    };
    let mut req = MllmRequest::new(WAYPOINT_PATH, REGION_SYSTEM, &user);
    if view != MapView::Text
        && let Some(png) = image
    {
        req.images.push(PngImage {
            label: "waypoint map".into(),
            bytes: png.to_vec(),
        });
    }
    req.schema = Some(if scot {
        waypoint_schema()
    } else {
        waypoint_schema_plain()
    });
    let task = PathTask {
        time: inp.time.into(),
        query: inp.query.into(),
        context: inp.context.to_vec(),
        current_waypoint: inp.current_waypoint,
        destination: inp.destination,
        region: inp.region.into(),
        paths: inp.paths.to_vec(),
        waypoint_objects: objects.into_iter().cloned().collect(),
        scot,
    };
    req.task = Some(serde_json::to_value(&task).expect("task serialises"));
    req.max_tokens = 2048;
    req
}

/// The waypoint sequence of a plan: the first step's coordinate, then every step's first next
/// waypoint.
pub fn plan_waypoints(v: &Value) -> Vec<usize> {
    if let Some(path) = v["path"].as_array() {
        return path
            .iter()
            .map(|w| w.as_u64().map_or(0, |w| w as usize))
            .collect();
    }
    let steps = v["waypoints"].as_array().cloned().unwrap_or_default();
    let mut out = Vec::new();
    if let Some(first) = steps.first().and_then(|s| s["coordinate"].as_u64()) {
        out.push(first as usize);
    }
    for s in &steps {
        if let Some(n) = s["next_waypoints"][0]["waypoint"].as_u64() {
            out.push(n as usize);
        }
    }
    out
}

/// Eq. 9 and the endpoints: every waypoint exists, the plan runs from `from` to `to`, and every
/// consecutive pair is an edge of the graph.
pub fn check_plan(
    graph: &WaypointGraph,
    from: usize,
    to: usize,
) -> impl Fn(&Value) -> Result<(), String> + '_ {
    move |v: &Value| {
        let path = plan_waypoints(v);
        let n = graph.waypoints.len();
        if let Some(&bad) = path.iter().find(|&&w| w == 0 || w > n) {
            return Err(format!(
                "waypoint {bad} does not exist; waypoints are numbered 1 to {n}"
            ));
        }
        if path.first() != Some(&from) {
            return Err(format!(
                "the plan must start at waypoint {from}, not {:?}",
                path.first()
            ));
        }
        if path.last() != Some(&to) {
            return Err(format!(
                "the plan must end at waypoint {to}, not {:?}",
                path.last()
            ));
        }
        for w in path.windows(2) {
            if w[0] != w[1] && !graph.has_edge(w[0], w[1]) {
                return Err(format!(
                    "waypoints {} and {} are not joined by an edge of the waypoint map; pick a next waypoint that is",
                    w[0], w[1]
                ));
            }
        }
        for (i, s) in v["waypoints"]
            .as_array()
            .into_iter()
            .flatten()
            .enumerate()
            .skip(1)
        {
            let Some(&prev) = path.get(i) else {
                return Err(format!("step {} has no next waypoint", i));
            };
            if s["coordinate"].as_u64().map(|c| c as usize) != Some(prev) {
                return Err(format!(
                    "step {} starts at {} but the previous step went to {prev}",
                    i + 1,
                    s["coordinate"]
                ));
            }
        }
        Ok(())
    }
}

/// A planned path and how it came about.
#[derive(Clone, Debug, PartialEq)]
pub struct PathDecision {
    /// Waypoint ids from w_t to w_{t+1}.
    pub path: Vec<usize>,
    /// True when the model never gave a feasible plan and the shortest path was used.
    pub fell_back: bool,
    /// The accepted answer, if there was one.
    pub answer: Option<Answer>,
    /// Why the model's plans were rejected, when it fell back.
    pub error: Option<String>,
}

/// Asks for a plan, re-plans on infeasible answers at most `max_reasks` times, and falls back to
/// the shortest candidate path after that (counted in `fell_back`). Transport errors are returned.
pub fn plan_path(
    mllm: &dyn Mllm,
    request: &MllmRequest,
    graph: &WaypointGraph,
    inp: &WaypointInputs,
    max_reasks: u32,
) -> Result<PathDecision, MllmError> {
    let check = check_plan(graph, inp.current_waypoint, inp.destination);
    match ask(mllm, request, &check, max_reasks) {
        Ok(answer) => Ok(PathDecision {
            path: plan_waypoints(&answer.json),
            fell_back: false,
            answer: Some(answer),
            error: None,
        }),
        Err(MllmError::InvalidAnswer { last_error, .. }) => {
            let path = inp
                .paths
                .first()
                .map(|p| p.waypoints.clone())
                .unwrap_or_else(|| vec![inp.current_waypoint]);
            Ok(PathDecision {
                path,
                fell_back: true,
                answer: None,
                error: Some(last_error),
            })
        }
        Err(e) => Err(e),
    }
}
