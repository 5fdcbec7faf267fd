//! The offline reasoner: the embedded default when no model endpoint is configured.
//!
//! It is not an LLM and never claims to be one: every result names it `offline-reasoner/1`. It
//! answers region-scoring (Fig. 3) and waypoint-path (Fig. 4, see [`rank_paths`]) requests from
//! the structured task the planner attaches, with these rules for regions:
//!
//! - likelihood (0-10): a database line about the person (it names them; any line when the
//!   query names nobody) or the query itself that names the region and whose time window holds
//!   the current time gives 10; one whose window has passed or not begun gives 3;
//!   one with no time gives 6; a line saying the region is closed, cancelled or empty gives 0.
//!   Otherwise the TF-IDF cosine of query and context against the region's name, description and
//!   objects, scaled so the most similar region gets 3.
//! - proximity (0-5): 5 for the nearest region, falling linearly to 0 for the farthest.
//! - recency (0-5): 5 for regions not searched yet; the most recently searched gets 0, the one
//!   before 2.5, then 3.3, 3.75, ... (5 (1 - 1/k) for the k-th most recent).
//!
//! Proximity and recency use half the range on purpose: under eq. 7's plain sum they break ties
//! between equally likely regions and steer away from repeats, but never outweigh a schedule
//! entry that places the person somewhere now.

use std::time::Instant;

use serde_json::{Value, json};

use crate::backend::Mllm;
use crate::error::MllmError;
use crate::rag::{Index, RagConfig, tokens};
use crate::request::{MllmRequest, MllmResponse, Usage};
use crate::task::{PathTask, REGION_SCORES, RegionScoringTask, WAYPOINT_PATH};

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

/// Name tokens of the person sought: capitalised words of the query that are not titles,
/// imperatives or region words ("Find Dr. Maya Rivera" gives maya, rivera).
fn person_names(query: &str, regions: &[crate::task::RegionFacts]) -> Vec<String> {
    const NOT_NAMES: [&str; 14] = [
        "find", "tell", "please", "locate", "search", "look", "bring", "ask", "dr", "mr", "mrs",
        "ms", "prof", "nurse",
    ];
    let region_words: Vec<String> = regions.iter().flat_map(|r| tokens(&r.name)).collect();
    let mut out: Vec<String> = query
        .split(|c: char| !c.is_alphanumeric())
        .filter(|w| {
            w.chars().next().is_some_and(char::is_uppercase)
                && w.chars().skip(1).any(char::is_lowercase)
        })
        .map(str::to_lowercase)
        .filter(|w| !NOT_NAMES.contains(&w.as_str()) && !region_words.contains(w) && w.len() > 1)
        .collect();
    out.dedup();
    out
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
    let mut out = serde_json::Map::new();
    let names = person_names(&task.query, &task.regions);
    // A line is about the person if it names them (or if the query names nobody).
    let about = |t: &str| names.is_empty() || tokens(t).iter().any(|w| names.contains(w));
    for (i, r) in task.regions.iter().enumerate() {
        let mut likelihood: Option<(f64, String)> = None;
        for t in &texts {
            if !mentions(t, &r.name) {
                continue;
            }
            let lower = t.to_lowercase();
            let negative = NEGATIVE.iter().any(|n| lower.contains(n));
            if !negative && !about(t) {
                continue;
            }
            let (score, why) = if negative {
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
            let s = if max_sem > 0.0 { 3.0 * sem_score(i) / max_sem } else { 0.0 };
            (s, format!("no database line names it; similarity of query and context to its name, description and objects gives {s:.1}"))
        });
        let p = if dmax > dmin {
            5.0 * (dmax - r.distance_m) / (dmax - dmin)
        } else {
            5.0
        };
        let last = task.history.iter().rev().position(|v| v.region == r.name);
        let (rc, why_r) = match last {
            None => (5.0, "not searched yet".to_string()),
            Some(k) => (
                5.0 * (1.0 - 1.0 / (k as f64 + 1.0)),
                format!("searched {} visit(s) ago", k + 1),
            ),
        };
        out.insert(
            r.name.clone(),
            json!({
                "likelihood": l.round() as u32,
                "proximity": p.round() as u32,
                "recency": rc.round() as u32,
                "reason": format!("Likelihood: {why_l}. Proximity: {:.0} m away. Recency: {why_r}.", r.distance_m),
            }),
        );
    }
    json!({ "regions": out })
}

/// Ranks candidate paths (Fig. 4) and writes the best one as a step-by-step plan: a path scores
/// by the objects along it that the query and context mention (words shared with their labels),
/// 10 for the path passing the most such objects, less 5 per 100% of extra length over the
/// shortest; ties go to the shorter path.
pub fn rank_paths(task: &PathTask) -> Value {
    let mut words: Vec<String> = tokens(&task.query);
    for c in &task.context {
        words.extend(tokens(c));
    }
    let objects_at = |w: usize| -> Vec<String> {
        task.waypoint_objects
            .iter()
            .find(|o| o.waypoint == w)
            .map(|o| o.objects.clone())
            .unwrap_or_default()
    };
    let relevant = |label: &str| tokens(label).iter().any(|t| words.contains(t));
    let shortest = task
        .paths
        .iter()
        .map(|p| p.length_m)
        .fold(f64::INFINITY, f64::min)
        .max(1e-9);
    let hits: Vec<usize> = task
        .paths
        .iter()
        .map(|p| {
            p.waypoints
                .iter()
                .skip(1)
                .map(|&w| objects_at(w).iter().filter(|o| relevant(o)).count())
                .sum()
        })
        .collect();
    let max_hits = hits.iter().copied().max().unwrap_or(0);
    let mut ranking: Vec<(usize, f64, String)> = task
        .paths
        .iter()
        .zip(&hits)
        .map(|(p, &h)| {
            let rel = if max_hits > 0 { 10.0 * h as f64 / max_hits as f64 } else { 10.0 };
            let extra = (p.length_m / shortest - 1.0).max(0.0);
            let score = (rel - 5.0 * extra).clamp(0.0, 10.0);
            let why = format!("passes {h} object(s) the query or context mentions; {:.0}% longer than the shortest", extra * 100.0);
            (p.path_num, score, why)
        })
        .collect();
    ranking.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
    let best = ranking.first().map(|r| r.0);
    let path = task
        .paths
        .iter()
        .find(|p| Some(p.path_num) == best)
        .map(|p| p.waypoints.clone())
        .unwrap_or_default();
    let steps: Vec<Value> = path
        .windows(2)
        .map(|w| {
            let objs = objects_at(w[1]);
            json!({
                "coordinate": w[0],
                "next_waypoints": [{"waypoint": w[1], "objects": objs}],
                "reason": if objs.iter().any(|o| relevant(o)) { "the next waypoint is near objects the search is about" } else { "on the way to the destination" },
            })
        })
        .collect();
    json!({
        "ranking": ranking.iter().map(|(n, s, why)| json!({"path_num": n, "score": s.round() as u32, "reason": why})).collect::<Vec<_>>(),
        "waypoints": steps,
    })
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
            WAYPOINT_PATH => {
                let t: PathTask = serde_json::from_value(task.clone()).map_err(|e| {
                    MllmError::Config(format!("waypoint-path task is malformed: {e}"))
                })?;
                rank_paths(&t)
            }
            other => {
                return Err(MllmError::Config(format!(
                    "the offline reasoner does not answer {other:?} requests"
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
        v["regions"][n].clone()
    }

    #[test]
    fn schedule_at_the_current_time_wins() {
        let v = score_regions(&task());
        assert_eq!(by_name(&v, "Operating Room")["likelihood"], 10);
        assert_eq!(by_name(&v, "Patient Ward")["likelihood"], 3);
        assert_eq!(by_name(&v, "Staff Lounge")["likelihood"], 0);
        assert_eq!(by_name(&v, "Main Lobby")["proximity"], 5);
        assert_eq!(by_name(&v, "Operating Room")["proximity"], 0);
        assert_eq!(by_name(&v, "Patient Ward")["recency"], 0);
        assert_eq!(by_name(&v, "Main Lobby")["recency"], 5);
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
    fn other_peoples_bookings_do_not_count() {
        let mut t = task();
        t.context
            .push("Room booking: Main Lobby reserved 10:00-11:00 for Dr. Okafor.".into());
        let v = score_regions(&t);
        assert!(by_name(&v, "Main Lobby")["likelihood"].as_f64().unwrap() <= 3.0);
        assert_eq!(
            person_names(&t.query, &t.regions),
            vec!["rivera".to_string()]
        );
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
