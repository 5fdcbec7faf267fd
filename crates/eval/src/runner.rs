//! One episode end to end: the scenario's building as a waypoint map (built once per
//! environment and shared), its people placed and walking, the robot at its start, the chosen
//! method searching with the given backend, and the outcome with its trace.

use std::sync::Arc;

use mllm_search_map::OccupancyGrid;
use mllm_search_map::bundle::GraphDocument;
use mllm_search_map::floorplan::Environment;
use mllm_search_map::tmg::{TmgParams, WaypointGraph, build_waypoint_graph};
use mllm_search_map::wvpg::{EpisodeOverlay, RenderOptions, render_episode, render_png};
use mllm_search_mllm::{Mllm, Usage};
use mllm_search_planner::method::Method;
use mllm_search_planner::region::MapView;
use mllm_search_planner::search::{ReasoningTime, SearchConfig, SearchInputs, run_search};
use mllm_search_sim::episode::{EpisodeSpec, EpisodeTrace};
use mllm_search_sim::metrics::EpisodeResult;
use mllm_search_sim::person::{Person, pick_spot};
use mllm_search_sim::robot::{Pose, SimRobot};
use mllm_search_sim::world::World;
use rand::SeedableRng;
use rand::rngs::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::EvalError;
use crate::scenario::{LoadedScenario, Place, ScheduleType};

/// A building ready to search: grid, waypoint map and its picture.
#[derive(Clone, Debug)]
pub struct Site {
    /// Environment name.
    pub name: String,
    /// The rasterised floor.
    pub grid: OccupancyGrid,
    /// The waypoint graph.
    pub graph: WaypointGraph,
    /// The graph as planners read it.
    pub doc: GraphDocument,
    /// The visual prompt (waypoint_map.png).
    pub png: Vec<u8>,
}

impl Site {
    /// A site from a folder written by `mllm-search map build` or `map survey` (graph.json,
    /// map.yaml/pgm, waypoint_map.png): the robot's own map, for planning on it.
    pub fn from_bundle(dir: &std::path::Path) -> Result<Arc<Site>, EvalError> {
        let (grid, doc) = mllm_search_map::bundle::read_bundle(dir)?;
        let graph = doc.graph();
        let png_path = dir.join("waypoint_map.png");
        let png = match std::fs::read(&png_path) {
            Ok(b) => b,
            Err(_) => render_png(&grid, &graph, &RenderOptions::default()),
        };
        Ok(Arc::new(Site {
            name: doc.source.clone(),
            grid,
            graph,
            doc,
            png,
        }))
    }

    /// Builds the waypoint map of an environment with the default parameters.
    pub fn build(env: &Environment) -> Result<Arc<Site>, EvalError> {
        let res = if env.resolution > 0.0 {
            env.resolution
        } else {
            0.05
        };
        let grid = env.rasterise(res);
        let graph = build_waypoint_graph(&grid, &env.regions, &TmgParams::default())?;
        let doc = GraphDocument::new(&env.name, &graph, &env.objects);
        let png = render_png(
            &grid,
            &graph,
            &RenderOptions {
                title: if env.title.is_empty() {
                    env.name.clone()
                } else {
                    env.title.clone()
                },
                ..RenderOptions::default()
            },
        );
        Ok(Arc::new(Site {
            name: env.name.clone(),
            grid,
            graph,
            doc,
            png,
        }))
    }
}

/// How to run an episode.
#[derive(Clone, Debug)]
pub struct RunOptions {
    /// The method.
    pub method: Method,
    /// Run seed (mixed with the scenario's seed).
    pub seed: u64,
    /// How the map reaches the model.
    pub view: MapView,
    /// Re-asks per decision.
    pub max_reasks: u32,
    /// Modelled (deterministic) or measured reasoning time.
    pub reasoning: ReasoningTime,
    /// The map the planners use, when it is not the true one (a map the robot built itself on
    /// a mapping tour); the world and the robot's motion stay true.
    pub plan_site: Option<Arc<Site>>,
}

impl Default for RunOptions {
    fn default() -> RunOptions {
        RunOptions {
            method: Method::MllmSearch,
            seed: 0,
            view: MapView::Text,
            max_reasks: 3,
            reasoning: ReasoningTime::Modelled,
            plan_site: None,
        }
    }
}

/// One episode's result as the benchmark stores it (one JSONL line).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EpisodeRecord {
    /// Scenario id.
    pub scenario: String,
    /// Environment name.
    pub environment: String,
    /// Table I column.
    pub schedule_type: ScheduleType,
    /// Method name.
    pub method: Method,
    /// Run seed.
    pub seed: u64,
    /// Backend that answered.
    pub model: String,
    /// The metrics inputs.
    pub result: EpisodeResult,
    /// Model calls.
    pub calls: u64,
    /// Tokens over all calls.
    pub usage: Usage,
    /// Decisions that fell back to a default after failed checks.
    pub fallbacks: u64,
    /// Backend failure that ended the search early, if any.
    pub error: Option<String>,
}

impl EpisodeRecord {
    /// The key that identifies an episode in a resumable results file.
    pub fn key(&self) -> (String, Method, u64) {
        (self.scenario.clone(), self.method, self.seed)
    }
}

/// splitmix64, to derive independent seeds from one.
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// Runs one episode of `sc` on `site` with `mllm`; the same inputs and seed give the same
/// episode (with modelled reasoning time and a deterministic backend).
pub fn run_episode(
    sc: &LoadedScenario,
    site: &Site,
    mllm: &dyn Mllm,
    opts: &RunOptions,
) -> Result<(EpisodeRecord, EpisodeTrace), EvalError> {
    let s = &sc.scenario;
    let base = mix(mix(s.seed) ^ opts.seed);
    let mut rng = ChaCha8Rng::seed_from_u64(base);
    let start_s = sc.start_min as f64 * 60.0;
    let limit_s = s.time_limit_min * 60.0;
    let field = |name: &str, message: String| EvalError::Field {
        path: sc.path.clone(),
        line: None,
        field: name.into(),
        message,
    };
    // People, at their first stay (or where their stay at the start time puts them).
    let mut people = Vec::new();
    let specs = std::iter::once((&s.target, &sc.target_itinerary))
        .chain(s.distractors.iter().zip(&sc.distractor_itineraries));
    for (i, (p, it)) in specs.enumerate() {
        let k = it.stay_at(sc.start_min as f64).unwrap_or(0);
        let stay = &it.0[k];
        let pos = pick_spot(&site.doc, &stay.region, stay.near.as_deref(), &mut rng).ok_or_else(
            || {
                field(
                    if i == 0 {
                        "target.itinerary"
                    } else {
                        "distractors"
                    },
                    format!(
                        "region {} has no waypoint to place {} at",
                        stay.region, p.name
                    ),
                )
            },
        )?;
        people.push(Person::new(&p.name, p.appearance.clone(), it.clone(), pos));
    }
    let mut world = World::new(
        &site.grid,
        site.doc.clone(),
        people,
        start_s - 20.0,
        mix(base ^ 1),
    );
    world.run_until(start_s);
    let start = match &s.robot_start {
        Place::Region { .. } => {
            let id = sc.start_region.as_deref().unwrap_or_default();
            let r = site
                .doc
                .regions
                .iter()
                .find(|r| r.id == id)
                .and_then(|r| r.waypoints.first())
                .ok_or_else(|| {
                    field("robot_start.region", format!("region {id} has no waypoint"))
                })?;
            let w = &site.doc.waypoints[r - 1];
            (w.x, w.y)
        }
        Place::Waypoint { waypoint } => {
            let w = site.doc.waypoints.get(waypoint - 1).ok_or_else(|| {
                field(
                    "robot_start.waypoint",
                    format!(
                        "waypoint {waypoint} does not exist; the map has {}",
                        site.doc.waypoints.len()
                    ),
                )
            })?;
            (w.x, w.y)
        }
        Place::Point { x, y } => (*x, *y),
    };
    let mut robot = SimRobot::new(
        world,
        &site.grid,
        Pose {
            x: start.0,
            y: start.1,
            theta: 0.0,
        },
        start_s + limit_s,
        mix(base ^ 2),
    );
    let mut episode = mllm_search_sim::episode::Episode::new(
        EpisodeSpec {
            target: 0,
            start_s,
            time_limit_s: limit_s,
            success_distance_m: s.success_distance_m,
        },
        &robot,
    );
    let database = sc.database();
    let view = if mllm.takes_images() {
        opts.view
    } else {
        MapView::Text
    };
    let plan = opts.plan_site.as_deref().unwrap_or(site);
    let inputs = SearchInputs {
        doc: &plan.doc,
        grid: &plan.grid,
        query: &s.query,
        appearance: &s.target.appearance,
        database: &database,
        image: Some(&plan.png),
        view,
    };
    let cfg = SearchConfig {
        method: opts.method,
        max_reasks: opts.max_reasks,
        reasoning: opts.reasoning,
        seed: mix(base ^ 3),
        ..SearchConfig::default()
    };
    let outcome = run_search(&mut robot, &mut episode, mllm, &inputs, &cfg);
    let trace = episode.finish(&robot, outcome.found);
    let record = EpisodeRecord {
        scenario: s.id.clone(),
        environment: site.name.clone(),
        schedule_type: s.schedule_type,
        method: opts.method,
        seed: opts.seed,
        model: mllm.name(),
        result: trace.result.clone(),
        calls: outcome.calls,
        usage: outcome.usage,
        fallbacks: outcome.fallbacks,
        error: outcome.error,
    };
    Ok((record, trace))
}

/// The episode picture (Fig. 7 style): paths of robot, target and others, regions visited.
pub fn episode_png(site: &Site, trace: &EpisodeTrace, caption: &str) -> Vec<u8> {
    let visited: Vec<String> = trace
        .decisions
        .iter()
        .filter_map(|d| d["chosen"].as_str().map(String::from))
        .collect();
    let overlay = EpisodeOverlay {
        robot_path: trace.robot_path.clone(),
        target_path: trace.people_paths.first().cloned().unwrap_or_default(),
        other_paths: trace.people_paths.iter().skip(1).cloned().collect(),
        visited,
        found_at: trace.found_at,
        caption: caption.into(),
    };
    let img = render_episode(
        &site.grid,
        &site.graph,
        &overlay,
        &RenderOptions {
            title: site.name.clone(),
            ..RenderOptions::default()
        },
    );
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::Png)
        .expect("PNG encoding to memory");
    out.into_inner()
}
