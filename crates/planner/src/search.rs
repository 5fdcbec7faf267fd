//! The search loop of MLLM-Search (section IV-B), shared by all ten methods: choose a region
//! (the method's region planner), plan the path to it (the SCoT waypoint planner, the plain one,
//! the single-stage plan, or the shortest path for the baselines), drive it while watching for
//! people, verify anyone seen against the description q_a, search the region (look around at
//! each of its waypoints), remember the visit, and re-plan when the region is exhausted, until
//! found or out of time.
//!
//! Every decision is logged on the episode with its inputs' gist, the scores, reasons and paths
//! of the answer, the calls, re-asks and tokens it took, and the reasoning time charged to the
//! robot's clock.

use mllm_search_map::bundle::GraphDocument;
use mllm_search_map::tmg::WaypointGraph;
use mllm_search_mllm::ask::{Answer, ask};
use mllm_search_mllm::extract::extract_json;
use mllm_search_mllm::rag::{Index, RagConfig, chunk};
use mllm_search_mllm::task::{RegionRoute, Visit, WaypointObjects};
use mllm_search_mllm::{Mllm, MllmError, Usage};
use mllm_search_sim::episode::{Episode, LatencyModel};
use mllm_search_sim::itinerary::clock;
use mllm_search_sim::person::Appearance;
use mllm_search_sim::robot::{Detection, DriveOutcome, Robot, SimRobot};
use rand::SeedableRng;
use rand::rngs::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};

use crate::baselines::hmm::HmmFilter;
use crate::baselines::mdp::{MdpParams, plan as mdp_plan};
use crate::baselines::random_walk;
use crate::distance::distances_from;
use crate::method::Method;
use crate::probabilities::{
    LATER_MIN, UserModel, check_probabilities, probability_request, user_model,
};
use crate::region::{
    MapView, RegionInputs, check_region_answer_for, pick_region, region_request_for, region_scores,
};
use crate::single_stage::{check_single_stage, single_stage_request};
use crate::verify::{attributes, check_verdict, verify_request};
use crate::waypoint::{
    WaypointInputs, candidate_paths, object_waypoints, plan_path, plan_waypoints, waypoint_request,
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

/// Where the reasoning time charged to the robot's clock comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ReasoningTime {
    /// From the latency model and the tokens (deterministic; offline and replayed runs).
    Modelled,
    /// The wall-clock time the backend took (live runs).
    Measured,
}

/// Search settings.
#[derive(Clone, Debug)]
pub struct SearchConfig {
    /// The method (Table I row).
    pub method: Method,
    /// Re-asks per decision.
    pub max_reasks: u32,
    /// Reasoning time per call when it is modelled.
    pub latency: LatencyModel,
    /// Whether reasoning time is modelled or measured.
    pub reasoning: ReasoningTime,
    /// Candidate paths given to the waypoint planner (per region for single-stage).
    pub k_paths: usize,
    /// Probability that searching the region the person is in finds them (the HMM's
    /// negative-observation model).
    pub p_detect: f64,
    /// Seed of the method's own random choices (random walk).
    pub seed: u64,
    /// Retrieval settings for Q'_db.
    pub rag: RagConfig,
}

impl Default for SearchConfig {
    fn default() -> SearchConfig {
        SearchConfig {
            method: Method::MllmSearch,
            max_reasks: 3,
            latency: LatencyModel::default(),
            reasoning: ReasoningTime::Modelled,
            k_paths: 3,
            p_detect: 0.8,
            seed: 0,
            rag: RagConfig::default(),
        }
    }
}

/// How a search ended.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SearchOutcome {
    /// Where the target was verified and approached, if it was.
    pub found: Option<(f64, f64)>,
    /// Why the search stopped early, if the model backend failed (the episode still counts,
    /// as a failure, and everything up to then is kept).
    pub error: Option<String>,
    /// Model calls made.
    pub calls: u64,
    /// Tokens over all calls.
    pub usage: Usage,
    /// Decisions whose answer never passed the checks and fell back to a default.
    pub fallbacks: u64,
}

/// Whether a detection fits the description by attributes alone: every observed attribute
/// agrees and at least two do (see [`mllm_search_mllm::offline::verify_attributes`]).
pub fn matches(target: &Appearance, d: &Detection) -> bool {
    let task = mllm_search_mllm::task::VerifyTask {
        query: String::new(),
        description: attributes(target),
        observed: attributes(&d.appearance),
        close: false,
    };
    mllm_search_mllm::offline::verify_attributes(&task)["match"] == json!(true)
}

/// How a watched drive ended.
enum Leg {
    /// The target was verified (and approached) here.
    Found((f64, f64)),
    /// The episode's time ran out.
    TimeUp,
    /// Reached the point (or could not get closer).
    Done,
}

/// The state of one search.
struct Searcher<'a> {
    mllm: &'a dyn Mllm,
    inp: &'a SearchInputs<'a>,
    cfg: &'a SearchConfig,
    graph: WaypointGraph,
    names: Vec<String>,
    context: Vec<String>,
    objects: Vec<WaypointObjects>,
    history: Vec<Visit>,
    outcome: SearchOutcome,
    hmm: Option<HmmFilter>,
    rng: ChaCha8Rng,
}

/// Calls, reasoning seconds and token fields of one answered decision.
fn cost(answer: &Answer, cfg: &SearchConfig) -> (u64, f64, Value) {
    let calls = answer.attempts.len() as u64;
    let think = match cfg.reasoning {
        ReasoningTime::Measured => answer.latency_ms / 1000.0,
        ReasoningTime::Modelled => answer
            .attempts
            .iter()
            .map(|a| {
                cfg.latency.seconds(
                    a.response.usage.prompt_tokens,
                    a.response.usage.completion_tokens,
                )
            })
            .sum(),
    };
    let tokens = json!({
        "prompt_tokens": answer.usage.prompt_tokens,
        "completion_tokens": answer.usage.completion_tokens,
        "calls": calls,
        "reasks": answer.reasks,
        "think_s": (think * 10.0).round() / 10.0,
    });
    (calls, think, tokens)
}

impl Searcher<'_> {
    fn nearest_waypoint(&self, x: f64, y: f64) -> usize {
        self.inp
            .doc
            .waypoints
            .iter()
            .min_by(|a, b| {
                (a.x - x)
                    .hypot(a.y - y)
                    .total_cmp(&(b.x - x).hypot(b.y - y))
            })
            .map_or(1, |w| w.id)
    }

    /// Logs an answered decision and charges its time.
    fn log(&mut self, robot: &mut SimRobot, episode: &mut Episode, mut d: Value, answer: &Answer) {
        let (calls, think, tokens) = cost(answer, self.cfg);
        self.outcome.calls += calls;
        self.outcome.usage = self.outcome.usage + answer.usage;
        d["cost"] = tokens;
        episode.decide(robot, d, calls, think);
    }

    /// Logs a decision whose answers all failed the checks (the time of every call is charged).
    fn log_failed(
        &mut self,
        robot: &mut SimRobot,
        episode: &mut Episode,
        mut d: Value,
        attempts: u32,
    ) {
        let calls = attempts as u64;
        let think = self.cfg.latency.seconds(0, 0) * calls as f64;
        self.outcome.calls += calls;
        self.outcome.fallbacks += 1;
        d["cost"] = json!({"calls": calls, "think_s": think});
        episode.decide(robot, d, calls, think);
    }

    /// Verifies everyone in view; the position of the one who fits, if any.
    fn verify(
        &mut self,
        robot: &mut SimRobot,
        episode: &mut Episode,
        seen: Vec<Detection>,
    ) -> Result<Option<(f64, f64)>, MllmError> {
        for d in seen {
            let req = verify_request(self.inp.query, self.inp.appearance, &d.appearance, false);
            let verdict = ask(self.mllm, &req, &check_verdict, self.cfg.max_reasks);
            let (ok, reason, answer) = match verdict {
                Ok(a) => (
                    a.json["match"] == json!(true),
                    a.json["reason"].as_str().unwrap_or("").to_string(),
                    Some(a),
                ),
                Err(MllmError::InvalidAnswer {
                    attempts,
                    last_error,
                    ..
                }) => {
                    let t = robot.time_s();
                    self.log_failed(
                        robot,
                        episode,
                        json!({"kind": "verify", "time": clock((t / 60.0) as u32), "track": d.track, "observed": attributes(&d.appearance), "match": false, "error": last_error}),
                        attempts,
                    );
                    (false, String::new(), None)
                }
                Err(e) => return Err(e),
            };
            if let Some(a) = &answer {
                let t = robot.time_s();
                self.log(
                    robot,
                    episode,
                    json!({"kind": "verify", "time": clock((t / 60.0) as u32), "track": d.track, "observed": attributes(&d.appearance), "match": ok, "reason": reason}),
                    a,
                );
            }
            if ok {
                // Confirm with a closer look before speaking to them: approach to conversation
                // distance and verify again what the camera sees now.
                let p = robot.pose();
                let dist = (d.x - p.x).hypot(d.y - p.y);
                if dist > 1.5 {
                    let t = 1.0 - 1.2 / dist;
                    robot.drive_to(p.x + (d.x - p.x) * t, p.y + (d.y - p.y) * t, false);
                }
                // Up to three close looks (the camera misses attributes now and then); the
                // first that confirms wins.
                let mut last = (d.x, d.y);
                let mut looked = false;
                for k in 0..3 {
                    if k > 0 {
                        robot.wait(1.0);
                    }
                    let Some(c) = robot.observe().into_iter().find(|c| c.track == d.track) else {
                        continue;
                    };
                    looked = true;
                    last = (c.x, c.y);
                    if self.confirm(robot, episode, &c)? {
                        return Ok(Some(last));
                    }
                }
                if !looked {
                    // Out of sight at close range (occluded): go by the first verdict.
                    return Ok(Some(last));
                }
            }
            robot.dismiss(d.track);
        }
        Ok(None)
    }

    /// The second, closer look at a person the first verification accepted.
    fn confirm(
        &mut self,
        robot: &mut SimRobot,
        episode: &mut Episode,
        c: &Detection,
    ) -> Result<bool, MllmError> {
        let req = verify_request(self.inp.query, self.inp.appearance, &c.appearance, true);
        match ask(self.mllm, &req, &check_verdict, self.cfg.max_reasks) {
            Ok(a) => {
                let ok = a.json["match"] == json!(true);
                let t = robot.time_s();
                self.log(
                    robot,
                    episode,
                    json!({"kind": "verify", "confirm": true, "time": clock((t / 60.0) as u32), "track": c.track, "observed": attributes(&c.appearance), "match": ok, "reason": a.json["reason"]}),
                    &a,
                );
                Ok(ok)
            }
            // No usable second verdict: trust the first.
            Err(MllmError::InvalidAnswer {
                attempts,
                last_error,
                ..
            }) => {
                let t = robot.time_s();
                self.log_failed(
                    robot,
                    episode,
                    json!({"kind": "verify", "confirm": true, "time": clock((t / 60.0) as u32), "track": c.track, "error": last_error}),
                    attempts,
                );
                Ok(true)
            }
            Err(e) => Err(e),
        }
    }

    /// Drives to a point, stopping for everyone who comes into view to verify them; approaches
    /// the target when verified.
    fn drive(
        &mut self,
        robot: &mut SimRobot,
        episode: &mut Episode,
        x: f64,
        y: f64,
    ) -> Result<Leg, MllmError> {
        loop {
            match robot.drive_to(x, y, true) {
                DriveOutcome::PersonSeen(seen) => {
                    if let Some(hit) = self.verify(robot, episode, seen)? {
                        robot.drive_to(hit.0, hit.1, false);
                        return Ok(Leg::Found(hit));
                    }
                }
                DriveOutcome::TimeUp => return Ok(Leg::TimeUp),
                DriveOutcome::Arrived | DriveOutcome::Blocked => return Ok(Leg::Done),
            }
        }
    }

    /// Region index and waypoint lists.
    fn region_waypoints(&self) -> Vec<Vec<usize>> {
        self.inp
            .doc
            .regions
            .iter()
            .map(|r| r.waypoints.clone())
            .collect()
    }

    /// The waypoint of region `k` nearest to `here` on the graph, with its distance.
    fn entry(&self, dist: &[f64], k: usize) -> Option<(usize, f64)> {
        self.inp.doc.regions[k]
            .waypoints
            .iter()
            .map(|&w| (w, dist[w - 1]))
            .min_by(|a, b| a.1.total_cmp(&b.1))
    }

    /// The robot's region (of its nearest waypoint), as an index.
    fn current_region(&self, here: usize) -> Option<usize> {
        let id = self.inp.doc.waypoints[here - 1].region.as_deref()?;
        self.inp.doc.regions.iter().position(|r| r.id == id)
    }

    /// The nearest region not searched most recently: the default when a decision fails.
    fn fallback_region(&self, dist: &[f64]) -> usize {
        let last = self.history.last().map(|v| v.region.as_str());
        (0..self.names.len())
            .filter(|&k| Some(self.names[k].as_str()) != last)
            .filter_map(|k| self.entry(dist, k).map(|(_, d)| (k, d)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map_or(0, |(k, _)| k)
    }

    fn region_inputs<'b>(&'b self, time: &'b str, here: usize) -> RegionInputs<'b> {
        RegionInputs {
            doc: self.inp.doc,
            time,
            query: self.inp.query,
            context: &self.context,
            current_waypoint: here,
            history: &self.history,
        }
    }

    /// The baselines' user model for now (one probability request).
    fn user_model(
        &mut self,
        robot: &mut SimRobot,
        episode: &mut Episode,
        time: &str,
    ) -> Result<UserModel, MllmError> {
        let later = clock((robot.time_s() / 60.0) as u32 + LATER_MIN);
        let req = probability_request(
            time,
            &later,
            self.inp.query,
            &self.context,
            &self.names,
            self.inp.view,
            self.inp.image,
        );
        let result = {
            let check = check_probabilities(&self.names);
            ask(self.mllm, &req, &check, self.cfg.max_reasks)
        };
        match result {
            Ok(a) => {
                let m = user_model(&a.json, &self.names);
                self.log(
                    robot,
                    episode,
                    json!({"kind": "probabilities", "time": time, "now": a.json["now"], "later": a.json["later"], "stay": m.stay, "reason": a.json["reason"]}),
                    &a,
                );
                Ok(m)
            }
            Err(MllmError::InvalidAnswer {
                attempts,
                last_error,
                ..
            }) => {
                let n = self.names.len() as f64;
                self.log_failed(
                    robot,
                    episode,
                    json!({"kind": "probabilities", "time": time, "error": last_error, "fallback": "uniform"}),
                    attempts,
                );
                Ok(UserModel {
                    now: vec![1.0 / n; self.names.len()],
                    later: vec![1.0 / n; self.names.len()],
                    stay: 0.5,
                })
            }
            Err(e) => Err(e),
        }
    }

    /// Decides the next region and the path to it: (region index, waypoint path).
    fn decide(
        &mut self,
        robot: &mut SimRobot,
        episode: &mut Episode,
        here: usize,
    ) -> Result<(usize, Vec<usize>), MllmError> {
        let time = clock((robot.time_s() / 60.0) as u32);
        let dist = distances_from(&self.graph, here);
        let method = self.cfg.method;
        let names = self.names.clone();
        // Region choice.
        let chosen: usize = match method {
            Method::SingleStage => {
                return self.decide_single_stage(robot, episode, here, &time, &dist);
            }
            Method::RandomWalk => {
                let k = random_walk::pick(names.len(), self.current_region(here), &mut self.rng);
                episode.decide(
                    robot,
                    json!({"kind": "region", "method": method.name(), "time": time, "waypoint": here, "chosen": names[k], "reason": "uniformly random region"}),
                    0,
                    0.0,
                );
                k
            }
            Method::Hmm | Method::Mdp => {
                let m = self.user_model(robot, episode, &time)?;
                let from_robot: Vec<f64> = (0..names.len())
                    .map(|k| self.entry(&dist, k).map_or(1e6, |e| e.1))
                    .collect();
                let (k, detail) = if method == Method::Hmm {
                    let f = self.hmm.get_or_insert_with(|| HmmFilter::new(&m.now));
                    if !self.history.is_empty() {
                        f.predict(&m.now, m.stay);
                    }
                    (
                        f.most_likely(&from_robot),
                        json!({"belief": f.belief.iter().map(|b| (b * 1000.0).round() / 1000.0).collect::<Vec<_>>()}),
                    )
                } else {
                    let entries: Vec<usize> = (0..names.len())
                        .map(|k| {
                            self.inp.doc.regions[k]
                                .waypoints
                                .first()
                                .copied()
                                .unwrap_or(here)
                        })
                        .collect();
                    let matrix: Vec<Vec<f64>> = entries
                        .iter()
                        .map(|&e| {
                            let d = distances_from(&self.graph, e);
                            (0..names.len())
                                .map(|k| self.entry(&d, k).map_or(1e6, |x| x.1))
                                .collect()
                        })
                        .collect();
                    let k = mdp_plan(
                        &m.now,
                        &m.later,
                        m.stay,
                        &matrix,
                        &from_robot,
                        self.current_region(here),
                        &MdpParams::default(),
                    );
                    (k, json!({}))
                };
                episode.decide(
                    robot,
                    json!({"kind": "region", "method": method.name(), "time": time, "waypoint": here, "chosen": names[k], "detail": detail}),
                    0,
                    0.0,
                );
                k
            }
            _ => {
                let variant = method.region_variant();
                let req = region_request_for(
                    &self.region_inputs(&time, here),
                    self.inp.view,
                    self.inp.image,
                    &variant,
                );
                match ask(
                    self.mllm,
                    &req,
                    &check_region_answer_for(&names, variant.clone()),
                    self.cfg.max_reasks,
                ) {
                    Ok(a) => {
                        let (k, shown) = if variant.direct {
                            let n = a.json["region"].as_str().unwrap_or_default();
                            (
                                names.iter().position(|x| x == n).unwrap_or(0),
                                json!({"region": n, "reason": a.json["reason"]}),
                            )
                        } else {
                            let scores = region_scores(&a.json);
                            let best = pick_region(&scores, &names).map(|s| s.region.clone());
                            (
                                best.and_then(|b| names.iter().position(|x| *x == b))
                                    .unwrap_or(0),
                                a.json["regions"].clone(),
                            )
                        };
                        self.log(
                            robot,
                            episode,
                            json!({"kind": "region", "method": method.name(), "time": time, "waypoint": here, "scores": shown, "chosen": names[k]}),
                            &a,
                        );
                        k
                    }
                    Err(MllmError::InvalidAnswer {
                        attempts,
                        last_error,
                        ..
                    }) => {
                        let k = self.fallback_region(&dist);
                        self.log_failed(
                            robot,
                            episode,
                            json!({"kind": "region", "method": method.name(), "time": time, "waypoint": here, "error": last_error, "chosen": names[k], "fell_back": true}),
                            attempts,
                        );
                        k
                    }
                    Err(e) => return Err(e),
                }
            }
        };
        let Some((dest, _)) = self.entry(&dist, chosen) else {
            return Ok((chosen, vec![here]));
        };
        let paths = candidate_paths(&self.graph, here, dest, self.cfg.k_paths);
        if paths.is_empty() || here == dest {
            return Ok((chosen, vec![here]));
        }
        if method.is_baseline() {
            return Ok((chosen, paths[0].waypoints.clone()));
        }
        // Waypoint planner (eq. 8-9).
        let hist = self
            .history
            .iter()
            .map(|v| format!("{} at {}", v.region, v.time))
            .collect::<Vec<_>>()
            .join("; ");
        let region_name = names[chosen].clone();
        let win = WaypointInputs {
            doc: self.inp.doc,
            time: &time,
            query: self.inp.query,
            context: &self.context,
            history: &hist,
            current_waypoint: here,
            destination: dest,
            region: &region_name,
            paths: &paths,
            objects: &self.objects,
        };
        let req = waypoint_request(&win, self.inp.view, self.inp.image, method.scot());
        let decision = plan_path(self.mllm, &req, &self.graph, &win, self.cfg.max_reasks)?;
        let entry = json!({"kind": "path", "time": time, "region": region_name, "from": here, "to": dest,
            "candidates": paths.iter().map(|p| &p.waypoints).collect::<Vec<_>>(),
            "ranking": decision.answer.as_ref().map(|a| a.json["ranking"].clone()),
            "steps": decision.answer.as_ref().map(|a| a.json["waypoints"].clone()),
            "path": decision.path, "fell_back": decision.fell_back, "error": decision.error});
        match &decision.answer {
            Some(a) => self.log(robot, episode, entry, a),
            None => self.log_failed(robot, episode, entry, 1 + self.cfg.max_reasks),
        }
        Ok((chosen, decision.path))
    }

    /// The single-stage decision: region and path in one call.
    fn decide_single_stage(
        &mut self,
        robot: &mut SimRobot,
        episode: &mut Episode,
        here: usize,
        time: &str,
        dist: &[f64],
    ) -> Result<(usize, Vec<usize>), MllmError> {
        let names = self.names.clone();
        let routes: Vec<RegionRoute> = (0..names.len())
            .map(|k| RegionRoute {
                region: names[k].clone(),
                paths: self
                    .entry(dist, k)
                    .map(|(dest, _)| {
                        if dest == here {
                            vec![mllm_search_mllm::task::CandidatePath {
                                path_num: 1,
                                waypoints: vec![here],
                                length_m: 0.0,
                            }]
                        } else {
                            candidate_paths(&self.graph, here, dest, self.cfg.k_paths.min(2))
                        }
                    })
                    .unwrap_or_default(),
            })
            .collect();
        let req = single_stage_request(
            &self.region_inputs(time, here),
            &routes,
            &self.objects,
            self.inp.view,
            self.inp.image,
        );
        let rw = self.region_waypoints();
        let result = {
            let check = check_single_stage(&names, &rw, &self.graph, here);
            ask(self.mllm, &req, &check, self.cfg.max_reasks)
        };
        match result {
            Ok(a) => {
                let chosen = a.json["region"].as_str().unwrap_or_default().to_string();
                let k = names.iter().position(|n| *n == chosen).unwrap_or(0);
                let mut path = plan_waypoints(&a.json);
                path.dedup();
                self.log(
                    robot,
                    episode,
                    json!({"kind": "single_stage", "method": "single-stage", "time": time, "waypoint": here, "scores": a.json["regions"], "chosen": chosen, "steps": a.json["waypoints"], "path": path}),
                    &a,
                );
                Ok((k, path))
            }
            Err(MllmError::InvalidAnswer {
                attempts,
                last_error,
                last_text,
                ..
            }) => {
                // Keep the region choice of the last answer when its scores were usable.
                let from_scores = extract_json(&last_text).ok().and_then(|v| {
                    crate::region::check_region_answer(&names)(&v).ok()?;
                    let s = region_scores(&v);
                    let best = pick_region(&s, &names)?.region.clone();
                    names.iter().position(|n| *n == best)
                });
                let k = from_scores.unwrap_or_else(|| self.fallback_region(dist));
                let path = routes[k]
                    .paths
                    .first()
                    .map(|p| p.waypoints.clone())
                    .unwrap_or_else(|| vec![here]);
                self.log_failed(
                    robot,
                    episode,
                    json!({"kind": "single_stage", "method": "single-stage", "time": time, "waypoint": here, "error": last_error, "chosen": names[k], "path": path, "fell_back": true}),
                    attempts,
                );
                Ok((k, path))
            }
            Err(e) => Err(e),
        }
    }

    /// The loop; `Ok(Some(p))` when the target was verified at p.
    fn run(
        &mut self,
        robot: &mut SimRobot,
        episode: &mut Episode,
    ) -> Result<Option<(f64, f64)>, MllmError> {
        // People in view at the start are checked before anything else.
        let first = robot.observe();
        if let Some(hit) = self.verify(robot, episode, first)? {
            robot.drive_to(hit.0, hit.1, false);
            return Ok(Some(hit));
        }
        while episode.time_left(robot) {
            let p = robot.pose();
            let here = self.nearest_waypoint(p.x, p.y);
            let (k, path) = self.decide(robot, episode, here)?;
            if !episode.time_left(robot) {
                break;
            }
            for &w in path.iter().skip(1) {
                let wp = &self.inp.doc.waypoints[w - 1];
                match self.drive(robot, episode, wp.x, wp.y)? {
                    Leg::Found(hit) => return Ok(Some(hit)),
                    Leg::TimeUp => return Ok(None),
                    Leg::Done => {}
                }
            }
            // Search the region: look around at each of its waypoints, nearest first, watching
            // on the way; the region is exhausted when all have been seen.
            let dest = *path.last().unwrap_or(&here);
            let mut left: Vec<usize> = self.inp.doc.regions[k]
                .waypoints
                .iter()
                .copied()
                .filter(|&w| w != dest)
                .collect();
            let mut at = dest;
            loop {
                let around = robot.look_around();
                if let Some(hit) = self.verify(robot, episode, around)? {
                    robot.drive_to(hit.0, hit.1, false);
                    return Ok(Some(hit));
                }
                if !episode.time_left(robot) {
                    return Ok(None);
                }
                let here_w = &self.inp.doc.waypoints[at - 1];
                let Some(i) = (0..left.len()).min_by(|&a, &b| {
                    let (wa, wb) = (
                        &self.inp.doc.waypoints[left[a] - 1],
                        &self.inp.doc.waypoints[left[b] - 1],
                    );
                    (wa.x - here_w.x)
                        .hypot(wa.y - here_w.y)
                        .total_cmp(&(wb.x - here_w.x).hypot(wb.y - here_w.y))
                }) else {
                    break;
                };
                at = left.remove(i);
                let wp = &self.inp.doc.waypoints[at - 1];
                match self.drive(robot, episode, wp.x, wp.y)? {
                    Leg::Found(hit) => return Ok(Some(hit)),
                    Leg::TimeUp => return Ok(None),
                    Leg::Done => {}
                }
            }
            if let Some(f) = &mut self.hmm {
                f.observe_absent(k, self.cfg.p_detect);
            }
            self.history.push(Visit {
                region: self.names[k].clone(),
                time: clock((robot.time_s() / 60.0) as u32),
            });
        }
        Ok(None)
    }
}

/// Runs the search with `cfg.method` until the target is verified or time runs out. A backend
/// failure ends the search early; it is reported in the outcome, never lost with the decisions
/// already logged on the episode.
pub fn run_search(
    robot: &mut SimRobot,
    episode: &mut Episode,
    mllm: &dyn Mllm,
    inp: &SearchInputs,
    cfg: &SearchConfig,
) -> SearchOutcome {
    let names: Vec<String> = inp.doc.regions.iter().map(|r| r.name.clone()).collect();
    let index = Index::lexical(chunk(inp.database, 60));
    let context: Vec<String> = index
        .retrieve(inp.query, &cfg.rag, None)
        .unwrap_or_default()
        .into_iter()
        .map(|r| r.text)
        .collect();
    let mut s = Searcher {
        mllm,
        inp,
        cfg,
        graph: inp.doc.graph(),
        names,
        context,
        objects: object_waypoints(inp.doc, Some(inp.grid)),
        history: Vec::new(),
        outcome: SearchOutcome::default(),
        hmm: None,
        rng: ChaCha8Rng::seed_from_u64(cfg.seed ^ 0x5eed_fa11),
    };
    if s.names.is_empty() {
        s.outcome.error = Some("the waypoint map has no regions to search".into());
        return s.outcome;
    }
    match s.run(robot, episode) {
        Ok(found) => s.outcome.found = found,
        Err(e) => s.outcome.error = Some(e.to_string()),
    }
    s.outcome
}
