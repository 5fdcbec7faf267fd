//! The baselines' user model (section V-E: "GPT-4o is used to generate transition and user
//! location probabilities"): one request for the user-location PDF now and a little later and
//! the probability of staying put, checked and normalised.

use mllm_search_mllm::task::{ProbabilityTask, REGION_PROBABILITIES};
use mllm_search_mllm::{MllmRequest, PngImage};
use serde_json::{Value, json};

use crate::region::{MapView, REGION_SYSTEM, context_text};

/// The prompt text, with `{placeholders}`.
pub const PROBABILITY_PROMPT: &str = include_str!("../../../prompts/probabilities.txt");

/// Minutes between "now" and "later".
pub const LATER_MIN: u32 = 15;

/// A checked user model.
#[derive(Clone, Debug, PartialEq)]
pub struct UserModel {
    /// P(person in region i) now, in region order, sums to 1.
    pub now: Vec<f64>,
    /// The same, [`LATER_MIN`] minutes later.
    pub later: Vec<f64>,
    /// Probability of staying in the same region between decisions.
    pub stay: f64,
}

/// The request; `regions` in map order, times "HH:MM".
pub fn probability_request(
    time: &str,
    later_time: &str,
    query: &str,
    context: &[String],
    regions: &[String],
    view: MapView,
    image: Option<&[u8]>,
) -> MllmRequest {
    let ctx = context_text(context);
    let user = PROBABILITY_PROMPT
        .replace("{time}", time)
        .replace("{later_time}", later_time)
        .replace("{query}", query)
        .replace("{context}", &ctx)
        .replace(
            "{region_names}",
            &regions
                .iter()
                .map(|n| format!("\"{n}\""))
                .collect::<Vec<_>>()
                .join(", "),
        );
    let mut req = MllmRequest::new(REGION_PROBABILITIES, REGION_SYSTEM, &user);
    if view != MapView::Text
        && let Some(png) = image
    {
        req.images.push(PngImage {
            label: "waypoint map".into(),
            bytes: png.to_vec(),
        });
    }
    let p = json!({"type": "number", "minimum": 0, "maximum": 1});
    let pdf = json!({"type": "object", "required": regions, "properties": regions.iter().map(|r| (r.clone(), p.clone())).collect::<serde_json::Map<_, _>>()});
    req.schema = Some(json!({
        "type": "object",
        "required": ["now", "later", "stay"],
        "properties": {"now": pdf, "later": pdf, "stay": p, "reason": {"type": "string"}}
    }));
    let task = ProbabilityTask {
        time: time.into(),
        later_time: later_time.into(),
        query: query.into(),
        context: context.to_vec(),
        regions: regions.to_vec(),
    };
    req.task = Some(serde_json::to_value(&task).expect("task serialises"));
    req.max_tokens = 1024;
    req
}

/// Domain check: both PDFs name every region (and nothing else) with a probability in [0, 1]
/// and some mass; `stay` is in [0, 1].
pub fn check_probabilities(regions: &[String]) -> impl Fn(&Value) -> Result<(), String> + '_ {
    move |v: &Value| {
        for key in ["now", "later"] {
            let m = v[key]
                .as_object()
                .ok_or_else(|| format!("\"{key}\" must be an object keyed by region name"))?;
            for k in m.keys() {
                if !regions.contains(k) {
                    return Err(format!(
                        "\"{key}\" names {k:?}, which is not a region; the regions are {}",
                        regions.join(", ")
                    ));
                }
            }
            let mut total = 0.0;
            for r in regions {
                let p = m.get(r).and_then(Value::as_f64).ok_or_else(|| {
                    format!("\"{key}\" leaves out {r:?}; give every region a probability")
                })?;
                if !(0.0..=1.0).contains(&p) {
                    return Err(format!("\"{key}\".{r}: {p} is not a probability"));
                }
                total += p;
            }
            if total <= 0.0 {
                return Err(format!("\"{key}\" puts no probability anywhere"));
            }
        }
        match v["stay"].as_f64() {
            Some(s) if (0.0..=1.0).contains(&s) => Ok(()),
            _ => Err("\"stay\" must be a probability from 0 to 1".into()),
        }
    }
}

/// The normalised model of a checked answer.
pub fn user_model(v: &Value, regions: &[String]) -> UserModel {
    let pdf = |key: &str| {
        let raw: Vec<f64> = regions
            .iter()
            .map(|r| v[key][r].as_f64().unwrap_or(0.0).max(0.0))
            .collect();
        let t: f64 = raw.iter().sum();
        let n = regions.len().max(1) as f64;
        raw.iter()
            .map(|x| if t > 0.0 { x / t } else { 1.0 / n })
            .collect()
    };
    UserModel {
        now: pdf("now"),
        later: pdf("later"),
        stay: v["stay"].as_f64().unwrap_or(0.5).clamp(0.0, 1.0),
    }
}
