//! The search loop of MLLM-Search (section IV-B): choose a region (Fig. 3), plan the path to it
//! (Fig. 4), drive it while watching for people, verify anyone seen against the description q_a,
//! search the region (look around at each of its waypoints), remember the visit, and re-plan
//! when the region is exhausted, until found or out of time.

use mllm_search_map::bundle::GraphDocument;
use mllm_search_mllm::ask::ask;
use mllm_search_mllm::rag::{Index, RagConfig, chunk};
use mllm_search_mllm::task::Visit;
use mllm_search_mllm::{Mllm, MllmError};
use mllm_search_sim::episode::{Episode, LatencyModel};
use mllm_search_sim::itinerary::clock;
use mllm_search_sim::person::Appearance;
use mllm_search_sim::robot::{Detection, DriveOutcome, Robot, SimRobot};
use serde_json::json;

use crate::distance::distances_from;
use crate::region::{
    MapView, RegionInputs, check_region_answer, pick_region, region_request, region_scores,
};
use crate::waypoint::{
    WaypointInputs, candidate_paths, object_waypoints, plan_path, waypoint_request,
};

/// What the search is given.
pub struct SearchInputs<'a> {
    /// The waypoint map.
    pub doc: &'a GraphDocument,
    /// The grid (for O_w line of sight).
    pub grid: &'a mllm_search_map::grid::OccupancyGrid,
    /// Search query q_s.
    pub query: &'a str,
    /// Appearance description q_a.
    pub appearance: &'a Appearance,
    /// Information database Q_db (schedule entries, records).
    pub database: &'a [String],
    /// The waypoint-map PNG, for image views.
    pub image: Option<&'a [u8]>,
    /// How the map is shown.
    pub view: MapView,
}

/// Search settings.
#[derive(Clone, Debug)]
pub struct SearchConfig {
    /// Re-asks per decision.
    pub max_reasks: u32,
    /// Reasoning time when a backend reports no latency (offline, replay).
    pub latency: LatencyModel,
    /// Candidate paths given to the waypoint planner.
    pub k_paths: usize,
    /// Spatial chain of thought in the waypoint prompt.
    pub scot: bool,
}

impl Default for SearchConfig {
    fn default() -> SearchConfig {
        SearchConfig {
            max_reasks: 3,
            latency: LatencyModel::default(),
            k_paths: 3,
            scot: true,
        }
    }
}

/// Whether a detection fits the description: every observed attribute agrees with it and at
/// least two agree (role, clothing, or an accessory); missing attributes (the camera misses
/// some) are no evidence either way.
pub fn matches(target: &Appearance, d: &Detection) -> bool {
    let mut agree = 0;
    let seen = &d.appearance;
    if !seen.role.is_empty() && seen.role != "person" {
        if seen.role != target.role {
            return false;
        }
        agree += 1;
    }
    if !seen.clothing.is_empty() {
        if seen.clothing != target.clothing {
            return false;
        }
        agree += 1;
    }
    for a in &seen.accessories {
        if !target.accessories.contains(a) {
            return false;
        }
        agree += 1;
    }
    agree >= 2
        && (target.accessories.is_empty()
            || !seen.accessories.is_empty()
            || seen.clothing == target.clothing)
}

/// Checks the people seen; the verified target's position, if among them.
type Verifier<'a> = dyn Fn(&mut SimRobot, Vec<Detection>) -> Option<(f64, f64)> + 'a;

/// How a watched drive ended.
enum Leg {
    /// The target was verified (and approached) here.
    Found((f64, f64)),
    /// The episode's time ran out.
    TimeUp,
    /// Reached the point (or could not get closer).
    Done,
}

/// Drives to a point, stopping for everyone who comes into view to check them; approaches the
/// target when `check` verifies them.
fn drive_watching(robot: &mut SimRobot, x: f64, y: f64, check: &Verifier) -> Leg {
    loop {
        match robot.drive_to(x, y, true) {
            DriveOutcome::PersonSeen(seen) => {
                if let Some(hit) = check(robot, seen) {
                    robot.drive_to(hit.0, hit.1, false);
                    return Leg::Found(hit);
                }
            }
            DriveOutcome::TimeUp => return Leg::TimeUp,
            DriveOutcome::Arrived | DriveOutcome::Blocked => return Leg::Done,
        }
    }
}

fn seconds(answer_latency_ms: f64, prompt: u64, completion: u64, model: &LatencyModel) -> f64 {
    if answer_latency_ms > 1.0 {
        answer_latency_ms / 1000.0
    } else {
        model.seconds(prompt, completion)
    }
}

/// Runs the search until the target is verified (its estimated position) or time runs out.
pub fn run_search(
    robot: &mut SimRobot,
    episode: &mut Episode,
    mllm: &dyn Mllm,
    inp: &SearchInputs,
    cfg: &SearchConfig,
) -> Result<Option<(f64, f64)>, MllmError> {
    let graph = inp.doc.graph();
    let names: Vec<String> = inp.doc.regions.iter().map(|r| r.name.clone()).collect();
    let index = Index::lexical(chunk(inp.database, 60));
    let context: Vec<String> = index
        .retrieve(inp.query, &RagConfig::default(), None)?
        .into_iter()
        .map(|r| r.text)
        .collect();
    let objects = object_waypoints(inp.doc, Some(inp.grid));
    let mut history: Vec<Visit> = Vec::new();
    let nearest = |x: f64, y: f64| {
        inp.doc
            .waypoints
            .iter()
            .min_by(|a, b| {
                (a.x - x)
                    .hypot(a.y - y)
                    .total_cmp(&(b.x - x).hypot(b.y - y))
            })
            .map_or(1, |w| w.id)
    };
    let check = |robot: &mut SimRobot, seen: Vec<Detection>| -> Option<(f64, f64)> {
        let mut hit = None;
        for d in seen {
            if matches(inp.appearance, &d) {
                hit = Some((d.x, d.y));
            } else {
                robot.dismiss(d.track);
            }
        }
        hit
    };
    while episode.time_left(robot) {
        let p = robot.pose();
        let here = nearest(p.x, p.y);
        let time = clock((robot.time_s() / 60.0) as u32);
        // Region planner (eq. 6-7).
        let rin = RegionInputs {
            doc: inp.doc,
            time: &time,
            query: inp.query,
            context: &context,
            current_waypoint: here,
            history: &history,
        };
        let answer = ask(
            mllm,
            &region_request(&rin, inp.view, inp.image),
            &check_region_answer(&names),
            cfg.max_reasks,
        )?;
        let scores = region_scores(&answer.json);
        let chosen = pick_region(&scores, &names)
            .map(|s| s.region.clone())
            .unwrap_or_else(|| names[0].clone());
        let think = seconds(
            answer.latency_ms,
            answer.usage.prompt_tokens,
            answer.usage.completion_tokens,
            &cfg.latency,
        );
        episode.decide(robot, json!({"kind": "region", "time": time, "waypoint": here, "scores": answer.json["regions"], "chosen": chosen, "reasks": answer.reasks}), answer.attempts.len() as u64, think);
        // Waypoint planner (eq. 8-9) to the region's nearest waypoint.
        let region = inp
            .doc
            .regions
            .iter()
            .find(|r| r.name == chosen)
            .expect("checked region");
        let dist = distances_from(&graph, here);
        let Some(dest) = region
            .waypoints
            .iter()
            .copied()
            .min_by(|&a, &b| dist[a - 1].total_cmp(&dist[b - 1]))
        else {
            break;
        };
        let paths = candidate_paths(&graph, here, dest, cfg.k_paths);
        let path = if paths.is_empty() || here == dest {
            vec![here]
        } else {
            let hist = history
                .iter()
                .map(|v| format!("{} at {}", v.region, v.time))
                .collect::<Vec<_>>()
                .join("; ");
            let win = WaypointInputs {
                doc: inp.doc,
                time: &time,
                query: inp.query,
                context: &context,
                history: &hist,
                current_waypoint: here,
                destination: dest,
                region: &chosen,
                paths: &paths,
                objects: &objects,
            };
            let decision = plan_path(
                mllm,
                &waypoint_request(&win, inp.view, inp.image, cfg.scot),
                &graph,
                &win,
                cfg.max_reasks,
            )?;
            let (calls, think) = match &decision.answer {
                Some(a) => (
                    a.attempts.len() as u64,
                    seconds(
                        a.latency_ms,
                        a.usage.prompt_tokens,
                        a.usage.completion_tokens,
                        &cfg.latency,
                    ),
                ),
                None => (1 + cfg.max_reasks as u64, cfg.latency.seconds(0, 0)),
            };
            episode.decide(robot, json!({"kind": "path", "path": decision.path, "fell_back": decision.fell_back, "error": decision.error}), calls, think);
            decision.path
        };
        // Drive the path, watching; then look around at the destination.
        for &w in path.iter().skip(1) {
            let wp = &inp.doc.waypoints[w - 1];
            match drive_watching(robot, wp.x, wp.y, &check) {
                Leg::Found(hit) => return Ok(Some(hit)),
                Leg::TimeUp => return Ok(None),
                Leg::Done => {}
            }
        }
        // Search the region: look around at each of its waypoints, nearest first, watching on
        // the way; the region is exhausted when all have been seen.
        let mut left: Vec<usize> = region
            .waypoints
            .iter()
            .copied()
            .filter(|&w| w != dest)
            .collect();
        let mut at = dest;
        loop {
            let around = robot.look_around();
            if let Some(hit) = check(robot, around) {
                robot.drive_to(hit.0, hit.1, false);
                return Ok(Some(hit));
            }
            let here_w = &inp.doc.waypoints[at - 1];
            let Some(k) = (0..left.len()).min_by(|&a, &b| {
                let (wa, wb) = (
                    &inp.doc.waypoints[left[a] - 1],
                    &inp.doc.waypoints[left[b] - 1],
                );
                (wa.x - here_w.x)
                    .hypot(wa.y - here_w.y)
                    .total_cmp(&(wb.x - here_w.x).hypot(wb.y - here_w.y))
            }) else {
                break;
            };
            at = left.remove(k);
            let wp = &inp.doc.waypoints[at - 1];
            match drive_watching(robot, wp.x, wp.y, &check) {
                Leg::Found(hit) => return Ok(Some(hit)),
                Leg::TimeUp => return Ok(None),
                Leg::Done => {}
            }
        }
        history.push(Visit {
            region: chosen,
            time: clock((robot.time_s() / 60.0) as u32),
        });
    }
    Ok(None)
}
