//! The MLLM region planner (Fig. 3, eq. 6-7): one request scoring every region for likelihood,
//! proximity and recency with step-by-step reasons, checked so that every region appears exactly
//! once with scores in range, and the argmax of the score sum.

use std::collections::HashSet;

use mllm_search_map::bundle::GraphDocument;
use mllm_search_mllm::task::{REGION_SCORES, RegionFacts, RegionScoringTask, Visit};
use mllm_search_mllm::{MllmRequest, PngImage};
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};

use crate::distance::distances_from;

/// The Fig. 3 text prompt, with `{placeholders}`.
pub const REGION_PROMPT: &str = include_str!("../../../prompts/region_planner.txt");

/// The ending of the prompt for the `no-scores` ablation, which asks for a region directly.
pub const REGION_DIRECT_PROMPT: &str = include_str!("../../../prompts/region_planner_direct.txt");

/// Which of eq. 6's scores the planner asks for: all three for MLLM-Search, fewer for the score
/// ablations, none (`direct`: name the region outright) for the `no-scores` ablation.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct RegionVariant {
    /// Scores asked for, among `likelihood`, `proximity`, `recency`.
    pub scores: Vec<String>,
    /// Ask for the region itself instead of scores.
    pub direct: bool,
}

impl RegionVariant {
    /// The paper's planner: all three scores, argmax of the sum.
    pub fn full() -> RegionVariant {
        RegionVariant {
            scores: mllm_search_mllm::task::all_scores(),
            direct: false,
        }
    }

    /// Every score but `left_out`.
    pub fn without(left_out: &str) -> RegionVariant {
        let mut v = RegionVariant::full();
        v.scores.retain(|s| s != left_out);
        v
    }

    /// No scores at all: the model names the region.
    pub fn direct() -> RegionVariant {
        RegionVariant {
            scores: Vec::new(),
            direct: true,
        }
    }

    fn wants(&self, score: &str) -> bool {
        self.scores.iter().any(|s| s == score)
    }

    /// The JSON format line of the prompt.
    fn answer_format(&self) -> String {
        if self.direct {
            return r#"{"region": "<region_name>", "reason": "<step_by_step_explanation>"}"#.into();
        }
        let fields: Vec<String> = self
            .scores
            .iter()
            .map(|s| format!(r#""{s}": <score>"#))
            .chain([r#""reason": "<step_by_step_explanation>""#.to_string()])
            .collect();
        format!(
            r#"{{"regions": {{"<region_name>": {{{}}}, ...}}}}"#,
            fields.join(", ")
        )
    }
}

/// The retrieved context Q'_db as the prompts write it.
pub(crate) fn context_text(context: &[String]) -> String {
    if context.is_empty() {
        "Relevant database entries: none.".to_string()
    } else {
        format!("Relevant database entries:\n- {}", context.join("\n- "))
    }
}

/// The search history H as the prompts write it.
pub(crate) fn history_text(history: &[Visit]) -> String {
    if history.is_empty() {
        "none yet".to_string()
    } else {
        history
            .iter()
            .map(|v| format!("{} at {}", v.region, v.time))
            .collect::<Vec<_>>()
            .join("; ")
    }
}

/// System prompt of the region planner.
pub const REGION_SYSTEM: &str = "You are the planning module of a mobile robot that searches a building for a person. Answer with JSON only.";

/// How the map reaches the model.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MapView {
    /// The waypoint-map picture (the paper's visual prompt).
    Image,
    /// The text rendering, for text-only models.
    Text,
    /// Both.
    Both,
}

/// Everything eq. 6 takes.
pub struct RegionInputs<'a> {
    /// The waypoint map M_wp (graph, regions, objects).
    pub doc: &'a GraphDocument,
    /// Current time, "HH:MM".
    pub time: &'a str,
    /// Search query q_s.
    pub query: &'a str,
    /// Retrieved context Q'_db.
    pub context: &'a [String],
    /// Robot's waypoint w_t (id).
    pub current_waypoint: usize,
    /// Search history H.
    pub history: &'a [Visit],
}

/// The structured task (also what the offline reasoner reads): regions with their objects and
/// graph distances from the robot.
pub fn region_task(inp: &RegionInputs, variant: &RegionVariant) -> RegionScoringTask {
    let graph = inp.doc.graph();
    let dist = distances_from(&graph, inp.current_waypoint);
    let regions = inp
        .doc
        .regions
        .iter()
        .map(|r| {
            let d = r
                .waypoints
                .iter()
                .map(|&w| dist[w - 1])
                .fold(f64::INFINITY, f64::min);
            let mut objects: Vec<String> = inp
                .doc
                .objects
                .iter()
                .filter(|o| o.region.as_deref() == Some(&r.id))
                .map(|o| o.object.label.clone())
                .collect();
            objects.sort();
            objects.dedup();
            RegionFacts {
                name: r.name.clone(),
                description: r.description.clone(),
                objects,
                distance_m: if d.is_finite() {
                    (d * 10.0).round() / 10.0
                } else {
                    1e6
                },
            }
        })
        .collect();
    RegionScoringTask {
        time: inp.time.into(),
        query: inp.query.into(),
        context: inp.context.to_vec(),
        current_waypoint: inp.current_waypoint,
        regions,
        history: inp.history.to_vec(),
        scores: variant.scores.clone(),
        direct: variant.direct,
    }
}

/// JSON Schema of the answer: an object keyed by region name, so that every region appears
/// exactly once even under grammar-constrained decoding (a list, as printed in Fig. 3, lets a
/// small model repeat or skip regions), with integer scores 0-10 as enums, which constrained
/// decoders enforce where they ignore `minimum`/`maximum`.
pub fn region_schema(names: &[String]) -> Value {
    region_schema_for(names, &RegionVariant::full())
}

/// [`region_schema`] for a variant: only the scores it asks for; for `direct`, one region name.
pub fn region_schema_for(names: &[String], variant: &RegionVariant) -> Value {
    if variant.direct {
        return json!({
            "type": "object",
            "required": ["region", "reason"],
            "properties": {"region": {"type": "string", "enum": names}, "reason": {"type": "string"}}
        });
    }
    let score = json!({"type": "integer", "enum": (0..=10).collect::<Vec<u32>>()});
    let mut required: Vec<String> = variant.scores.clone();
    required.push("reason".into());
    let mut properties = serde_json::Map::new();
    for s in &variant.scores {
        properties.insert(s.clone(), score.clone());
    }
    properties.insert("reason".into(), json!({"type": "string"}));
    let entry = json!({"type": "object", "required": required, "properties": properties});
    let props: serde_json::Map<String, Value> =
        names.iter().map(|n| (n.clone(), entry.clone())).collect();
    json!({
        "type": "object",
        "required": ["regions"],
        "properties": {"regions": {"type": "object", "required": names, "additionalProperties": false, "properties": props}}
    })
}

/// Builds the region-planner request; `image` is the waypoint-map PNG (needed for image views).
pub fn region_request(inp: &RegionInputs, view: MapView, image: Option<&[u8]>) -> MllmRequest {
    region_request_for(inp, view, image, &RegionVariant::full())
}

/// The prompt text for a variant: Fig. 3 as it is for the full planner; the strategy items of
/// left-out scores removed (and the rest renumbered) for the score ablations; the ending that
/// asks for one region for `direct`.
fn prompt_for(variant: &RegionVariant) -> String {
    let (head, tail) = REGION_PROMPT
        .split_once("Your search strategy should include:")
        .expect("the region prompt has a strategy section");
    if variant.direct {
        return format!("{head}{REGION_DIRECT_PROMPT}");
    }
    let mut out = format!("{head}Your search strategy should include:");
    let mut n = 0;
    for line in tail.split_inclusive('\n') {
        let item = ["likelihood", "proximity", "recency"]
            .iter()
            .find(|k| line.contains(&format!("{k} score")));
        match item {
            Some(k) if !variant.wants(k) => {}
            Some(_) => {
                n += 1;
                let text = line.split_once(". ").map_or(line, |(_, t)| t);
                out.push_str(&format!("{n}. {text}"));
            }
            None => out.push_str(line),
        }
    }
    out
}

/// [`region_request`] for a variant of the planner (the ablations of section V-D).
pub fn region_request_for(
    inp: &RegionInputs,
    view: MapView,
    image: Option<&[u8]>,
    variant: &RegionVariant,
) -> MllmRequest {
    let task = region_task(inp, variant);
    let names: Vec<String> = task.regions.iter().map(|r| r.name.clone()).collect();
    let context = context_text(inp.context);
    let history = history_text(inp.history);
    let objects = task
        .regions
        .iter()
        .map(|r| {
            format!(
                "{}: {}",
                r.name,
                if r.objects.is_empty() {
                    "nothing listed".into()
                } else {
                    r.objects.join(", ")
                }
            )
        })
        .collect::<Vec<_>>()
        .join("; ");
    // Text-only models get the facts the picture shows that matter for choosing a region: each
    // region with its travel distance on the waypoint graph. The full text map (every waypoint
    // and edge) is for the waypoint planner; here it would only cost tokens.
    let regions_text = task
        .regions
        .iter()
        .map(|r| {
            format!(
                "- {} ({:.0} m away): {}",
                r.name,
                r.distance_m,
                if r.description.is_empty() {
                    "no description"
                } else {
                    &r.description
                }
            )
        })
        .collect::<Vec<_>>()
        .join("\n");
    let map = match view {
        MapView::Image => {
            "The attached image is the waypoint map with numbered waypoints and region labels.\n"
                .to_string()
        }
        MapView::Text => {
            format!("The regions, with travel distances from your waypoint:\n{regions_text}\n")
        }
        MapView::Both => format!(
            "The attached image is the waypoint map. The regions, with travel distances from your waypoint:\n{regions_text}\n"
        ),
    };
    let user = prompt_for(variant)
        .replace("{answer_format}", &variant.answer_format())
        .replace("{time}", inp.time)
        .replace("{waypoint}", &inp.current_waypoint.to_string())
        .replace("{query}", inp.query)
        .replace("{context}", &context)
        .replace("{history}", &history)
        .replace("{objects}", &objects)
        .replace("{map}", &map)
        .replace(
            "{region_names}",
            &names
                .iter()
                .map(|n| format!("\"{n}\""))
                .collect::<Vec<_>>()
                .join(", "),
        );
    let mut req = MllmRequest::new(REGION_SCORES, REGION_SYSTEM, &user);
    if view != MapView::Text
        && let Some(png) = image
    {
        req.images.push(PngImage {
            label: "waypoint map".into(),
            bytes: png.to_vec(),
        });
    }
    req.schema = Some(region_schema_for(&names, variant));
    req.task = Some(serde_json::to_value(&task).expect("task serialises"));
    req.max_tokens = 2048;
    req
}

/// Domain check of an answer: every region exactly once, no unknown names, scores 0-10. Both the
/// keyed form of [`region_schema`] and the list form printed in Fig. 3 are understood.
pub fn check_region_answer(names: &[String]) -> impl Fn(&Value) -> Result<(), String> + '_ {
    check_region_answer_for(names, RegionVariant::full())
}

/// [`check_region_answer`] for a variant: the scores it asks for; for `direct`, one known name.
pub fn check_region_answer_for(
    names: &[String],
    variant: RegionVariant,
) -> impl Fn(&Value) -> Result<(), String> + '_ {
    move |v: &Value| {
        if variant.direct {
            let Some(n) = v["region"].as_str() else {
                return Err("the answer has no \"region\" string".into());
            };
            if !names.iter().any(|x| x == n) {
                return Err(format!(
                    "the answer names {n:?}, which is not a region of this map; the regions are {}",
                    names.join(", ")
                ));
            }
            return Ok(());
        }
        let items = entries(v).ok_or("the answer has no \"regions\" object")?;
        let mut seen = HashSet::new();
        for (n, it) in &items {
            if !names.iter().any(|x| x == n) {
                return Err(format!(
                    "the answer names {n:?}, which is not a region of this map; the regions are {}",
                    names.join(", ")
                ));
            }
            if !seen.insert(n.to_string()) {
                return Err(format!(
                    "region {n:?} appears more than once; give each region exactly once"
                ));
            }
            for k in variant.scores.iter().map(String::as_str) {
                if !it[k].as_f64().is_some_and(|x| (0.0..=10.0).contains(&x)) {
                    return Err(format!(
                        "{n}: {k} must be a number from 0 to 10, got {}",
                        it[k]
                    ));
                }
            }
        }
        let missing: Vec<&String> = names
            .iter()
            .filter(|n| !seen.contains(n.as_str()))
            .collect();
        if !missing.is_empty() {
            return Err(format!(
                "the answer leaves out {}; score every region",
                missing
                    .iter()
                    .map(|s| format!("{s:?}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        }
        Ok(())
    }
}

/// (name, scores) pairs of either answer form, in answer order.
fn entries(v: &Value) -> Option<Vec<(String, Value)>> {
    match &v["regions"] {
        Value::Object(m) => Some(m.iter().map(|(k, x)| (k.clone(), x.clone())).collect()),
        Value::Array(a) => Some(
            a.iter()
                .map(|x| (x["region"].as_str().unwrap_or("").to_string(), x.clone()))
                .collect(),
        ),
        _ => None,
    }
}

/// One region's scores from an answer.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RegionScore {
    /// Region name.
    pub region: String,
    /// s_l.
    pub likelihood: f64,
    /// s_p.
    pub proximity: f64,
    /// s_r.
    pub recency: f64,
    /// The model's step-by-step reason.
    pub reason: String,
}

impl RegionScore {
    /// s_l + s_p + s_r.
    pub fn sum(&self) -> f64 {
        self.likelihood + self.proximity + self.recency
    }
}

/// The scores of a checked answer, in answer order.
pub fn region_scores(v: &Value) -> Vec<RegionScore> {
    entries(v)
        .unwrap_or_default()
        .into_iter()
        .map(|(region, it)| RegionScore {
            region,
            likelihood: it["likelihood"].as_f64().unwrap_or(0.0),
            proximity: it["proximity"].as_f64().unwrap_or(0.0),
            recency: it["recency"].as_f64().unwrap_or(0.0),
            reason: it["reason"].as_str().unwrap_or("").into(),
        })
        .collect()
}

/// Eq. 7: the region with the highest score sum (ties: the first in the map's region order).
pub fn pick_region<'a>(
    scores: &'a [RegionScore],
    region_order: &[String],
) -> Option<&'a RegionScore> {
    let rank = |s: &RegionScore| {
        region_order
            .iter()
            .position(|n| *n == s.region)
            .unwrap_or(usize::MAX)
    };
    scores
        .iter()
        .max_by(|a, b| a.sum().total_cmp(&b.sum()).then(rank(b).cmp(&rank(a))))
}
