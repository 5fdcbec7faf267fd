//! The offline reasoner: the embedded default when no model endpoint is configured.
//!
//! It is not an LLM and never claims to be one: every result names it `offline-reasoner/1`. It
//! answers every request the planners send from the structured task they attach:
//!
//! - region scores (Fig. 3, [`score_regions`]): likelihood 0-10 by the rules of
//!   [`crate::evidence`] (schedule windows, event reports, closures, moves), else the TF-IDF
//!   similarity of query and context to the region's name, description and objects (0-3);
//!   proximity 0-5 by graph distance (nearest 5, farthest 0); recency 0-10 by minutes since the
//!   region was last searched (0 just now, 10 after [`RECENCY_MIN`]). Proximity has half the
//!   range on purpose: under eq. 7's plain sum it breaks ties between equally likely regions
//!   but never outweighs a schedule entry that places the person somewhere now. Only the
//!   requested scores are given; `direct` requests get the most likely region by name.
//! - paths (Fig. 4, [`rank_paths`]), single-stage plans ([`plan_single_stage`]), the
//!   baselines' user model ([`location_probabilities`]) and verification
//!   ([`verify_attributes`]).
//! - object detection for the OD-VLM ([`list_objects`]), from the simulator's ground truth.
//!
//! Token counts are estimates ([`estimate_tokens`]), so that the latency model and the reports
//! see the size of each decision.

use std::time::Instant;

use serde_json::{Value, json};

use crate::backend::Mllm;
use crate::error::MllmError;
pub use crate::evidence::minutes;
use crate::evidence::{region_evidence, times};
use crate::rag::{Index, RagConfig, tokens};
use crate::request::{MllmRequest, MllmResponse, Usage};
use crate::task::{
    Attributes, DETECT_OBJECTS, DetectTask, PathTask, ProbabilityTask, REGION_PROBABILITIES,
    REGION_SCORES, RegionScoringTask, SINGLE_STAGE, SingleStageTask, VERIFY_PERSON, VerifyTask,
    WAYPOINT_PATH,
};

/// Minutes after which a searched region's recency score is back to full.
pub const RECENCY_MIN: f64 = 30.0;

/// Name in every result.
pub const OFFLINE_NAME: &str = "offline-reasoner/1";

/// The deterministic rule-based stand-in for an MLLM.
#[derive(Clone, Debug, Default)]
pub struct OfflineReasoner;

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
    let mut direct: Vec<(f64, String, String)> = Vec::new();
    let region_names: Vec<String> = task.regions.iter().map(|r| r.name.clone()).collect();
    let evidence = region_evidence(&task.query, &task.context, &region_names, now);
    for (i, r) in task.regions.iter().enumerate() {
        let likelihood = evidence[i].as_ref().map(|e| (e.score, e.why.clone()));
        let (l, why_l) = likelihood.unwrap_or_else(|| {
            let s = if max_sem > 0.0 { 3.0 * sem_score(i) / max_sem } else { 0.0 };
            (s, format!("no database line names it; similarity of query and context to its name, description and objects gives {s:.1}"))
        });
        let p = if dmax > dmin {
            5.0 * (dmax - r.distance_m) / (dmax - dmin)
        } else {
            5.0
        };
        let last = task
            .history
            .iter()
            .rev()
            .find(|v| v.region == r.name)
            .and_then(|v| minutes(&v.time));
        let (rc, why_r) = match (last, now) {
            (Some(t), Some(n)) => {
                let ago = n.saturating_sub(t) as f64;
                (
                    10.0 * (ago / RECENCY_MIN).min(1.0),
                    format!("searched {ago:.0} min ago"),
                )
            }
            _ => (10.0_f64, "not searched yet".to_string()),
        };
        let want = |k: &str| task.scores.iter().any(|s| s == k);
        let mut entry = serde_json::Map::new();
        let mut reason = Vec::new();
        if want("likelihood") {
            entry.insert("likelihood".into(), json!(l.round() as u32));
            reason.push(format!("Likelihood: {why_l}."));
        }
        if want("proximity") {
            entry.insert("proximity".into(), json!(p.round() as u32));
            reason.push(format!("Proximity: {:.0} m away.", r.distance_m));
        }
        if want("recency") {
            entry.insert("recency".into(), json!(rc.round() as u32));
            reason.push(format!("Recency: {why_r}."));
        }
        entry.insert("reason".into(), json!(reason.join(" ")));
        direct.push((l.round(), r.name.clone(), why_l));
        out.insert(r.name.clone(), Value::Object(entry));
    }
    if task.direct {
        // Without scores the choice is the most likely region as the text suggests it, with no
        // weighing of distance or of what was searched already.
        let best = direct
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.0.total_cmp(&b.1.0).then(b.0.cmp(&a.0)))
            .map(|(_, d)| d.clone());
        return match best {
            Some((_, name, why)) => json!({"region": name, "reason": why}),
            None => json!({"region": "", "reason": "no regions"}),
        };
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
    // Without the spatial chain of thought the objects along a path go unconsidered and the
    // ranking is by length alone.
    let relevant = |label: &str| task.scot && tokens(label).iter().any(|t| words.contains(t));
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
    let ranking: Vec<Value> = ranking
        .iter()
        .map(|(n, s, why)| json!({"path_num": n, "score": s.round() as u32, "reason": why}))
        .collect();
    if task.scot {
        json!({"ranking": ranking, "waypoints": steps})
    } else {
        json!({"ranking": ranking, "path": path})
    }
}

/// The single-stage plan: the region scores of [`score_regions`], the argmax of their sum, and
/// the path to it ranked by [`rank_paths`], in one answer.
pub fn plan_single_stage(task: &SingleStageTask) -> Value {
    let scores = score_regions(&task.regions);
    let sum = |name: &str| {
        let e = &scores["regions"][name];
        ["likelihood", "proximity", "recency"]
            .iter()
            .map(|k| e[*k].as_f64().unwrap_or(0.0))
            .sum::<f64>()
    };
    let best = task
        .regions
        .regions
        .iter()
        .enumerate()
        .max_by(|a, b| {
            sum(&a.1.name)
                .total_cmp(&sum(&b.1.name))
                .then(b.0.cmp(&a.0))
        })
        .map(|(_, r)| r.name.clone())
        .unwrap_or_default();
    let paths = task
        .routes
        .iter()
        .find(|r| r.region == best)
        .map(|r| r.paths.clone())
        .unwrap_or_default();
    let r = &task.regions;
    let plan = rank_paths(&PathTask {
        time: r.time.clone(),
        query: r.query.clone(),
        context: r.context.clone(),
        current_waypoint: r.current_waypoint,
        destination: paths
            .first()
            .and_then(|p| p.waypoints.last().copied())
            .unwrap_or(r.current_waypoint),
        region: best.clone(),
        paths,
        waypoint_objects: task.waypoint_objects.clone(),
        scot: true,
    });
    // Already in the region: a one-step plan that stays put.
    let steps = match plan["waypoints"].as_array() {
        Some(a) if !a.is_empty() => plan["waypoints"].clone(),
        _ => {
            json!([{"coordinate": r.current_waypoint, "next_waypoints": [{"waypoint": r.current_waypoint, "objects": []}], "reason": "already in the region"}])
        }
    };
    json!({"regions": scores["regions"], "region": best, "ranking": plan["ranking"], "waypoints": steps})
}

/// The baselines' user model from the person's schedule alone (historical data, no reading of
/// events or context, as section V-F describes the MDP and HMM planners): each region's weight
/// is its evidence score from the schedule lines (10 now, 6 untimed, 3 other time) with 1 for
/// regions the schedule does not name, normalised; uniform without a schedule. `stay` is 0.9
/// while a schedule window holding the current time also holds the later time, else 0.5.
pub fn location_probabilities(task: &ProbabilityTask) -> Value {
    let schedule: Vec<String> = task
        .context
        .iter()
        .filter(|l| l.to_lowercase().contains("'s schedule:"))
        .cloned()
        .collect();
    let pdf = |time: &str| -> serde_json::Map<String, Value> {
        let ev = region_evidence("", &schedule, &task.regions, minutes(time));
        let w: Vec<f64> = ev
            .iter()
            .map(|e| e.as_ref().map_or(1.0, |e| e.score.max(0.0)))
            .collect();
        let total: f64 = w.iter().sum();
        let n = task.regions.len().max(1) as f64;
        task.regions
            .iter()
            .zip(&w)
            .map(|(r, &x)| {
                let p = if total > 0.0 { x / total } else { 1.0 / n };
                (r.clone(), json!((p * 1000.0).round() / 1000.0))
            })
            .collect()
    };
    let (now, later) = (minutes(&task.time), minutes(&task.later_time));
    let held = schedule.iter().any(|t| {
        times(t).0.iter().any(|&(a, b)| {
            now.is_some_and(|n| a <= n && n < b) && later.is_some_and(|l| a <= l && l < b)
        })
    });
    json!({
        "now": pdf(&task.time),
        "later": pdf(&task.later_time),
        "stay": if held { 0.9 } else { 0.5 },
        "reason": "schedule and database entries naming the person; uniform over regions nothing names",
    })
}

/// Verification by attributes: every attribute the camera recognised agrees with the
/// description and at least two agree (role, clothing, or an accessory); an accessory the
/// description has must be seen unless the clothing matched. Unrecognised attributes are no
/// evidence either way.
pub fn verify_attributes(task: &VerifyTask) -> Value {
    let (want, seen): (&Attributes, &Attributes) = (&task.description, &task.observed);
    let same = |a: &str, b: &str| a.trim().eq_ignore_ascii_case(b.trim());
    let mut agree = 0;
    let mut why = Vec::new();
    if !seen.role.is_empty() && seen.role != "person" {
        if !same(&seen.role, &want.role) {
            return json!({"match": false, "reason": format!("a {} is not the {} described", seen.role, want.role)});
        }
        agree += 1;
        why.push(format!("role {}", seen.role));
    }
    if !seen.clothing.is_empty() {
        if !same(&seen.clothing, &want.clothing) {
            return json!({"match": false, "reason": format!("wears {}, not {}", seen.clothing, want.clothing)});
        }
        agree += 1;
        why.push(seen.clothing.clone());
    }
    for a in &seen.accessories {
        if !want.accessories.iter().any(|w| same(w, a)) {
            return json!({"match": false, "reason": format!("has {a}, which the description does not mention")});
        }
        agree += 1;
        why.push(a.clone());
    }
    // From afar a missed accessory is no evidence; at conversation distance every described
    // accessory must show, which is what tells a look-alike from the person.
    let all_accessories = want
        .accessories
        .iter()
        .all(|w| seen.accessories.iter().any(|a| same(a, w)));
    if task.close && !all_accessories {
        return json!({"match": false, "reason": "close up, not every described accessory is there"});
    }
    let ok = agree >= 2
        && (want.accessories.is_empty()
            || !seen.accessories.is_empty()
            || same(&seen.clothing, &want.clothing));
    json!({
        "match": ok,
        "reason": if ok { format!("agrees on {}", why.join(", ")) } else { format!("too little seen to be sure ({})", if why.is_empty() { "nothing".to_string() } else { why.join(", ") }) },
    })
}

/// Object detection (the OD-VLM) from ground truth: the labels the simulator says are in view
/// that are in the vocabulary, lower-cased, sorted and deduplicated. A perfect detector, not a
/// model: it never sees the image.
pub fn list_objects(task: &DetectTask) -> Value {
    let norm = |s: &str| s.trim().to_lowercase();
    let vocabulary: Vec<String> = task.vocabulary.iter().map(|v| norm(v)).collect();
    let mut objects: Vec<String> = task
        .labels_in_view
        .iter()
        .map(|l| norm(l))
        .filter(|l| vocabulary.contains(l))
        .collect();
    objects.sort();
    objects.dedup();
    json!({ "objects": objects })
}

/// Token estimate for offline answers (about four characters per token), so that reports and
/// the latency model see the size of each decision even without a tokenizer.
pub fn estimate_tokens(text: &str) -> u64 {
    (text.chars().count() as u64).div_ceil(4)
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
            SINGLE_STAGE => {
                let t: SingleStageTask = serde_json::from_value(task.clone()).map_err(|e| {
                    MllmError::Config(format!("single-stage task is malformed: {e}"))
                })?;
                plan_single_stage(&t)
            }
            REGION_PROBABILITIES => {
                let t: ProbabilityTask = serde_json::from_value(task.clone()).map_err(|e| {
                    MllmError::Config(format!("probability task is malformed: {e}"))
                })?;
                location_probabilities(&t)
            }
            VERIFY_PERSON => {
                let t: VerifyTask = serde_json::from_value(task.clone()).map_err(|e| {
                    MllmError::Config(format!("verification task is malformed: {e}"))
                })?;
                verify_attributes(&t)
            }
            DETECT_OBJECTS => {
                let t: DetectTask = serde_json::from_value(task.clone())
                    .map_err(|e| MllmError::Config(format!("detection task is malformed: {e}")))?;
                list_objects(&t)
            }
            other => {
                return Err(MllmError::Config(format!(
                    "the offline reasoner does not answer {other:?} requests"
                )));
            }
        };
        let text = answer.to_string();
        let prompt = estimate_tokens(&request.system)
            + estimate_tokens(&request.user)
            + request
                .followups
                .iter()
                .map(|f| estimate_tokens(&f.assistant) + estimate_tokens(&f.user))
                .sum::<u64>();
        Ok(MllmResponse {
            usage: Usage {
                prompt_tokens: prompt,
                completion_tokens: estimate_tokens(&text),
            },
            text,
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
            scores: crate::task::all_scores(),
            direct: false,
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
        // Searched ten minutes ago: a third of the way back to full.
        assert_eq!(by_name(&v, "Patient Ward")["recency"], 3);
        assert_eq!(by_name(&v, "Main Lobby")["recency"], 10);
    }

    #[test]
    fn ablations_leave_scores_out_or_name_a_region() {
        let mut t = task();
        t.scores = vec!["proximity".into(), "recency".into()];
        let v = score_regions(&t);
        assert!(by_name(&v, "Main Lobby").get("likelihood").is_none());
        assert_eq!(by_name(&v, "Main Lobby")["proximity"], 5);
        t.direct = true;
        let v = score_regions(&t);
        assert_eq!(v["region"], "Operating Room", "{v}");
    }

    #[test]
    fn without_scot_paths_rank_by_length_and_come_as_a_list() {
        use crate::task::{CandidatePath, WaypointObjects};
        let mut t = PathTask {
            time: "10:30".into(),
            query: "Find the nurse at the bed.".into(),
            context: vec![],
            current_waypoint: 1,
            destination: 4,
            region: "Ward".into(),
            paths: vec![
                CandidatePath {
                    path_num: 1,
                    waypoints: vec![1, 2, 4],
                    length_m: 10.0,
                },
                CandidatePath {
                    path_num: 2,
                    waypoints: vec![1, 3, 4],
                    length_m: 11.0,
                },
            ],
            waypoint_objects: vec![WaypointObjects {
                waypoint: 3,
                objects: vec!["bed".into()],
            }],
            scot: true,
        };
        assert_eq!(
            rank_paths(&t)["waypoints"][0]["next_waypoints"][0]["waypoint"],
            3
        );
        t.scot = false;
        assert_eq!(rank_paths(&t)["path"], json!([1, 2, 4]));
    }

    #[test]
    fn baselines_read_only_the_schedule() {
        let t = ProbabilityTask {
            time: "10:30".into(),
            later_time: "10:45".into(),
            query: "Find Dr. Rivera.".into(),
            context: vec![
                "Dr. Rivera's schedule: 10:00-12:00 surgery in the Operating Room".into(),
                "10:05 code blue in the Main Lobby; Dr. Rivera responded.".into(),
            ],
            regions: vec![
                "Main Lobby".into(),
                "Operating Room".into(),
                "Patient Ward".into(),
            ],
        };
        let v = location_probabilities(&t);
        assert!(v["now"]["Operating Room"].as_f64().unwrap() > 0.8, "{v}");
        assert_eq!(v["stay"], 0.9);
        let none = ProbabilityTask {
            context: vec![],
            ..t
        };
        let v = location_probabilities(&none);
        assert!(
            (v["now"]["Main Lobby"].as_f64().unwrap() - 0.333).abs() < 1e-9,
            "{v}"
        );
    }

    #[test]
    fn verification_needs_agreement_and_no_contradiction() {
        let who = |role: &str, clothing: &str, acc: &[&str]| Attributes {
            role: role.into(),
            clothing: clothing.into(),
            accessories: acc.iter().map(|s| s.to_string()).collect(),
        };
        let want = who("nurse", "blue scrubs", &["glasses"]);
        let look = |seen: Attributes, close: bool| {
            verify_attributes(&VerifyTask {
                query: String::new(),
                description: want.clone(),
                observed: seen,
                close,
            })["match"]
                == json!(true)
        };
        let check = |seen: Attributes| look(seen, false);
        let close = |seen: Attributes| look(seen, true);
        assert!(check(who("nurse", "blue scrubs", &["glasses"])));
        assert!(check(who("nurse", "blue scrubs", &[])));
        assert!(!check(who("nurse", "blue scrubs", &["lanyard"])));
        assert!(!check(who("doctor", "blue scrubs", &["glasses"])));
        assert!(!check(who("person", "", &["glasses"])));
        assert!(close(who("nurse", "blue scrubs", &["glasses"])));
        assert!(
            !close(who("nurse", "blue scrubs", &[])),
            "close up, a look-alike without the glasses"
        );
        let close = |seen: Attributes| {
            verify_attributes(&VerifyTask {
                query: String::new(),
                description: want.clone(),
                observed: seen,
                close: true,
            })["match"]
                == json!(true)
        };
        assert!(close(who("nurse", "blue scrubs", &["glasses"])));
        assert!(
            !close(who("nurse", "blue scrubs", &[])),
            "a look-alike without the glasses"
        );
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
        let names: Vec<String> = t.regions.iter().map(|r| r.name.clone()).collect();
        assert_eq!(
            crate::evidence::person_names(&t.query, &names),
            vec!["rivera".to_string()]
        );
    }

    #[test]
    fn time_windows_parse() {
        assert_eq!(
            times("08:00-10:00 and 13:30 to 14:00").0,
            vec![(480, 600), (810, 840)]
        );
        assert_eq!(minutes("25:00"), None);
        assert_eq!(times("café: 07:15-07:45 é").0, vec![(435, 465)]);
    }

    #[test]
    fn detection_lists_labels_in_view_that_the_vocabulary_has() {
        let t = DetectTask {
            labels_in_view: vec!["Chair".into(), "wall".into(), "bed".into(), "chair".into()],
            vocabulary: vec!["bed".into(), "chair".into(), "sink".into()],
        };
        assert_eq!(list_objects(&t), json!({"objects": ["bed", "chair"]}));
    }
}
