//! The offline reasoner: the embedded default when no model endpoint is configured.
//!
//! It is not an LLM and never claims to be one: every result names it `offline-reasoner/1`. It
//! answers region-scoring requests (Fig. 3) from the structured task the planner attaches, with
//! documented rules (`docs/offline-reasoner.md`):
//!
//! - likelihood (0-10): a database line or the query that names the region and whose time
//!   window holds the current time gives 10; one whose window has passed or not begun gives 3;
//!   one with no time gives 6; a line saying the region is closed, cancelled or empty gives 0.
//!   Otherwise the TF-IDF cosine of query and context against the region's name, description and
//!   objects, scaled to 0-5.
//! - proximity (0-10): 10 for the nearest region, falling linearly to 0 for the farthest.
//! - recency (0-10): 10 for regions not searched yet; the most recently searched gets 0, the one
//!   before 5, then 6.7, 7.5, ... (10 (1 - 1/k) for the k-th most recent).

use std::time::Instant;

use serde_json::{Value, json};

use crate::backend::Mllm;
use crate::error::MllmError;
use crate::rag::{Index, RagConfig, tokens};
use crate::request::{MllmRequest, MllmResponse, Usage};
use crate::task::{REGION_SCORES, RegionScoringTask};

/// Name in every result.
pub const OFFLINE_NAME: &str = "offline-reasoner/1";

/// The deterministic rule-based stand-in for an MLLM.
#[derive(Clone, Debug, Default)]
pub struct OfflineReasoner;

/// Minutes since midnight of "HH:MM".
pub fn minutes(t: &str) -> Option<u32> {
    let (h, m) = t.trim().split_once(':')?;
    let (h, m) = (
        h.trim().parse::<u32>().ok()?,
        m.get(..2).unwrap_or(m).trim().parse::<u32>().ok()?,
    );
    (h < 24 && m < 60).then_some(h * 60 + m)
}

/// Time windows "HH:MM-HH:MM" (or "HH:MM to HH:MM") in a text, as minutes.
fn windows(text: &str) -> Vec<(u32, u32)> {
    let t = text.replace(" to ", "-").replace('\u{2013}', "-");
    let b = t.as_bytes();
    // Matches on ASCII bytes only, so every slice below falls on character boundaries.
    let clock = |k: usize| {
        k + 5 <= b.len()
            && b[k].is_ascii_digit()
            && b[k + 1].is_ascii_digit()
            && b[k + 2] == b':'
            && b[k + 3].is_ascii_digit()
            && b[k + 4].is_ascii_digit()
    };
    let mut out = Vec::new();
    let mut i = 0;
    while i + 11 <= b.len() {
        if clock(i)
            && b[i + 5] == b'-'
            && clock(i + 6)
            && let (Some(a), Some(c)) = (minutes(&t[i..i + 5]), minutes(&t[i + 6..i + 11]))
        {
            out.push((a, c));
            i += 11;
            continue;
        }
        i += 1;
    }
    out
}

fn mentions(text: &str, name: &str) -> bool {
    let t = text.to_lowercase();
    let n = name.to_lowercase();
    if t.contains(&n) {
        return true;
    }
    // "Patient Ward (West)" is mentioned by "west patient ward": all of its words appear.
    let words: Vec<String> = tokens(&n);
    !words.is_empty() && words.iter().all(|w| tokens(&t).contains(w))
}

const NEGATIVE: [&str; 7] = [
    "closed",
    "cancelled",
    "canceled",
    "renovation",
    "out of service",
    "not in",
    "empty",
];

/// Scores every region of a task, with a reason per region.
pub fn score_regions(task: &RegionScoringTask) -> Value {
    let now = minutes(&task.time);
    let mut texts: Vec<String> = vec![task.query.clone()];
    texts.extend(task.context.iter().cloned());
    // Semantic fallback: region documents against query + context.
    let docs: Vec<String> = task
        .regions
        .iter()
        .map(|r| format!("{} {} {}", r.name, r.description, r.objects.join(" ")))
        .collect();
    let index = Index::lexical(docs);
    let sem = index
        .retrieve(
            &texts.join(" "),
            &RagConfig {
                top_k: task.regions.len(),
                threshold: 0.0,
                max_chunk_words: 1000,
            },
            None,
        )
        .unwrap_or_default();
    let sem_score = |i: usize| {
        sem.iter()
            .find(|r| r.index == i)
            .map_or(0.0, |r| r.score as f64)
    };
    let max_sem = (0..task.regions.len()).map(sem_score).fold(0.0, f64::max);
    let dmax = task
        .regions
        .iter()
        .map(|r| r.distance_m)
        .fold(0.0, f64::max);
    let dmin = task
        .regions
        .iter()
        .map(|r| r.distance_m)
        .fold(f64::INFINITY, f64::min);
    let mut out = Vec::new();
    for (i, r) in task.regions.iter().enumerate() {
        let mut likelihood: Option<(f64, String)> = None;
        for t in &texts {
            if !mentions(t, &r.name) {
                continue;
            }
            let lower = t.to_lowercase();
            let (score, why) = if NEGATIVE.iter().any(|n| lower.contains(n)) {
                (0.0, format!("the database rules it out: \"{t}\""))
            } else {
                match (now, windows(t).as_slice()) {
                    (Some(n), ws) if ws.iter().any(|&(a, b)| a <= n && n < b) => (
                        10.0,
                        format!("\"{t}\" places the person here now ({})", task.time),
                    ),
                    (_, ws) if !ws.is_empty() => {
                        (3.0, format!("\"{t}\" names it, but not for {}", task.time))
                    }
                    _ => (6.0, format!("\"{t}\" names it without a time")),
                }
            };
            // A rule-out wins over a mention; otherwise the strongest mention counts.
            let replace = match &likelihood {
                None => true,
                Some((s, _)) => (score == 0.0) || (*s != 0.0 && score > *s),
            };
            if replace {
                likelihood = Some((score, why));
            }
        }
        let (l, why_l) = likelihood.unwrap_or_else(|| {
            let s = if max_sem > 0.0 { 5.0 * sem_score(i) / max_sem } else { 0.0 };
            (s, format!("no database line names it; similarity of query and context to its name, description and objects gives {s:.1}"))
        });
        let p = if dmax > dmin {
            10.0 * (dmax - r.distance_m) / (dmax - dmin)
        } else {
            10.0
        };
        let last = task.history.iter().rev().position(|v| v.region == r.name);
        let (rc, why_r) = match last {
            None => (10.0, "not searched yet".to_string()),
            Some(k) => (
                10.0 * (1.0 - 1.0 / (k as f64 + 1.0)),
                format!("searched {} visit(s) ago", k + 1),
            ),
        };
        out.push(json!({
            "region": r.name,
            "likelihood": round1(l),
            "proximity": round1(p),
            "recency": round1(rc),
            "reason": format!("Likelihood: {why_l}. Proximity: {:.0} m away. Recency: {why_r}.", r.distance_m),
        }));
    }
    json!({ "regions": out })
}

fn round1(x: f64) -> f64 {
    (x * 10.0).round() / 10.0
}

impl Mllm for OfflineReasoner {
    fn name(&self) -> String {
        OFFLINE_NAME.into()
    }

    fn takes_images(&self) -> bool {
        false
    }

    fn complete(&self, request: &MllmRequest) -> Result<MllmResponse, MllmError> {
        let t0 = Instant::now();
        let task = request.task.as_ref().ok_or_else(|| {
            MllmError::Config(format!("the offline reasoner needs the structured task of the {} request; prose alone is not enough", request.purpose))
        })?;
        let answer = match request.purpose.as_str() {
            REGION_SCORES => {
                let t: RegionScoringTask = serde_json::from_value(task.clone()).map_err(|e| {
                    MllmError::Config(format!("region-scoring task is malformed: {e}"))
                })?;
                score_regions(&t)
            }
            other => {
                return Err(MllmError::Config(format!(
                    "the offline reasoner does not answer {other:?} requests yet"
                )));
            }
        };
        Ok(MllmResponse {
            text: answer.to_string(),
            usage: Usage::default(),
            latency_ms: t0.elapsed().as_secs_f64() * 1e3,
            model: OFFLINE_NAME.into(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::task::{RegionFacts, Visit};

    fn task() -> RegionScoringTask {
        let region = |name: &str, d: f64, desc: &str| RegionFacts {
            name: name.into(),
            description: desc.into(),
            objects: vec![],
            distance_m: d,
        };
        RegionScoringTask {
            time: "10:30".into(),
            query: "Find Dr. Rivera, a surgeon with glasses.".into(),
            context: vec![
                "Dr. Rivera: 08:00-10:00 ward round in the Patient Ward.".into(),
                "Dr. Rivera: 10:00-12:00 surgery in the Operating Room.".into(),
                "Staff Lounge closed for renovation today.".into(),
            ],
            current_waypoint: 1,
            regions: vec![
                region("Main Lobby", 5.0, "reception desk and waiting chairs"),
                region(
                    "Operating Room",
                    30.0,
                    "operating table, anesthesia machine",
                ),
                region("Patient Ward", 20.0, "beds"),
                region("Staff Lounge", 10.0, "sofa, kitchen"),
            ],
            history: vec![Visit {
                region: "Patient Ward".into(),
                time: "10:20".into(),
            }],
        }
    }

    fn by_name(v: &Value, n: &str) -> Value {
        v["regions"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| r["region"] == n)
            .unwrap()
            .clone()
    }

    #[test]
    fn schedule_at_the_current_time_wins() {
        let v = score_regions(&task());
        assert_eq!(by_name(&v, "Operating Room")["likelihood"], 10.0);
        assert_eq!(by_name(&v, "Patient Ward")["likelihood"], 3.0);
        assert_eq!(by_name(&v, "Staff Lounge")["likelihood"], 0.0);
        assert_eq!(by_name(&v, "Main Lobby")["proximity"], 10.0);
        assert_eq!(by_name(&v, "Operating Room")["proximity"], 0.0);
        assert_eq!(by_name(&v, "Patient Ward")["recency"], 0.0);
        assert_eq!(by_name(&v, "Main Lobby")["recency"], 10.0);
    }

    #[test]
    fn answers_through_the_interface_and_is_deterministic() {
        let mut req = MllmRequest::new(REGION_SCORES, "s", "u");
        req.task = Some(serde_json::to_value(task()).unwrap());
        let a = OfflineReasoner.complete(&req).unwrap();
        let b = OfflineReasoner.complete(&req).unwrap();
        assert_eq!(a.text, b.text);
        assert_eq!(a.model, OFFLINE_NAME);
        let e = OfflineReasoner
            .complete(&MllmRequest::new(REGION_SCORES, "s", "u"))
            .unwrap_err();
        assert!(e.to_string().contains("structured task"));
    }

    #[test]
    fn time_windows_parse() {
        assert_eq!(
            windows("08:00-10:00 and 13:30 to 14:00"),
            vec![(480, 600), (810, 840)]
        );
        assert_eq!(minutes("25:00"), None);
        assert_eq!(windows("café: 07:15-07:45 é"), vec![(435, 465)]);
    }
}
