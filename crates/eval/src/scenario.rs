//! The scenario format (`docs/scenarios.md`): one search episode as a YAML file, holding what the
//! robot is told (query, the user schedule Q_u as it knows it, the system database Q_s) apart
//! from what really happens (the target's true itinerary and the other people), so that a
//! schedule can be complete, shifted by events, partial, or missing while the truth stays
//! explicit and checkable.

use std::path::{Path, PathBuf};

use mllm_search_map::floorplan::Environment;
use mllm_search_mllm::offline::minutes;
use mllm_search_sim::itinerary::{Itinerary, Stay};
use mllm_search_sim::person::Appearance;
use serde::{Deserialize, Serialize};

use crate::error::EvalError;

/// Format tag a scenario may carry; files without one are read as this version.
pub const SCENARIO_FORMAT: &str = "mllm-search.scenario/1";

/// The JSON Schema of the format, printed by `mllm-search schema scenario`.
pub const SCENARIO_SCHEMA: &str = include_str!("../../../schemas/scenario.schema.json");

/// How much of the target's schedule the robot knows (Table I's columns).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ScheduleType {
    /// Every entry is given and true.
    Complete,
    /// Entries are given but real-time events moved what really happens.
    Shifted,
    /// Entries with a gap of an hour or more around the search time.
    Partial,
    /// No schedule at all; only the query and the system database.
    None,
}

impl ScheduleType {
    /// All four, in Table I's column order.
    pub const ALL: [ScheduleType; 4] = [
        ScheduleType::Complete,
        ScheduleType::Shifted,
        ScheduleType::Partial,
        ScheduleType::None,
    ];

    /// Column heading in Table I.
    pub fn heading(self) -> &'static str {
        match self {
            ScheduleType::Complete => "Complete Schedule",
            ScheduleType::Shifted => "Shifted Schedule",
            ScheduleType::Partial => "Partial / Incomplete Schedule",
            ScheduleType::None => "No Schedule",
        }
    }

    /// The YAML spelling.
    pub fn key(self) -> &'static str {
        match self {
            ScheduleType::Complete => "complete",
            ScheduleType::Shifted => "shifted",
            ScheduleType::Partial => "partial",
            ScheduleType::None => "none",
        }
    }
}

/// Where the robot starts.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "PlaceSpec", into = "PlaceSpec")]
pub enum Place {
    /// At the first waypoint of a region (id or display name).
    Region {
        /// Region id or name.
        region: String,
    },
    /// At a waypoint of the built graph.
    Waypoint {
        /// 1-based waypoint id.
        waypoint: usize,
    },
    /// At a point in map coordinates, metres.
    Point {
        /// x, metres.
        x: f64,
        /// y, metres.
        y: f64,
    },
}

/// `robot_start` as written: one of `{region}`, `{waypoint}` or `{x, y}`; a struct rather
/// than an untagged enum so that a typo is named with the keys expected.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct PlaceSpec {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    region: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    waypoint: Option<usize>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    x: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    y: Option<f64>,
}

impl TryFrom<PlaceSpec> for Place {
    type Error = String;

    fn try_from(p: PlaceSpec) -> Result<Place, String> {
        match p {
            PlaceSpec {
                region: Some(region),
                waypoint: None,
                x: None,
                y: None,
            } => Ok(Place::Region { region }),
            PlaceSpec {
                region: None,
                waypoint: Some(waypoint),
                x: None,
                y: None,
            } => Ok(Place::Waypoint { waypoint }),
            PlaceSpec {
                region: None,
                waypoint: None,
                x: Some(x),
                y: Some(y),
            } => Ok(Place::Point { x, y }),
            _ => Err(
                "robot_start takes exactly one of {region: ID}, {waypoint: N} or {x: .., y: ..}"
                    .into(),
            ),
        }
    }
}

impl From<Place> for PlaceSpec {
    fn from(p: Place) -> PlaceSpec {
        match p {
            Place::Region { region } => PlaceSpec {
                region: Some(region),
                ..PlaceSpec::default()
            },
            Place::Waypoint { waypoint } => PlaceSpec {
                waypoint: Some(waypoint),
                ..PlaceSpec::default()
            },
            Place::Point { x, y } => PlaceSpec {
                x: Some(x),
                y: Some(y),
                ..PlaceSpec::default()
            },
        }
    }
}

/// One stay of a person's true itinerary, with clock times.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StaySpec {
    /// Region id or name.
    pub region: String,
    /// Arrival, "HH:MM".
    pub from: String,
    /// Departure, "HH:MM".
    pub to: String,
    /// What they do there (documentation; never shown to planners).
    #[serde(default)]
    pub activity: String,
    /// Object label they stay beside, if any (it must be in that region).
    #[serde(default)]
    pub near: Option<String>,
}

/// A person in the scene: the target or a distractor.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PersonSpec {
    /// Name (the target's is what the query uses).
    pub name: String,
    /// What the camera sees.
    pub appearance: Appearance,
    /// What they really do, in time order.
    pub itinerary: Vec<StaySpec>,
}

/// One search episode.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Format tag, [`SCENARIO_FORMAT`] (optional).
    #[serde(default)]
    pub format: Option<String>,
    /// Unique id, used in results and file names.
    pub id: String,
    /// One line for people reading results.
    #[serde(default)]
    pub title: String,
    /// `hospital`, `office`, or a floor-plan file relative to the scenario.
    pub environment: String,
    /// Which Table I column this scenario belongs to.
    pub schedule_type: ScheduleType,
    /// When the search starts, "HH:MM".
    pub start_time: String,
    /// Time limit, minutes.
    #[serde(default = "default_limit")]
    pub time_limit_min: f64,
    /// Where the robot starts.
    pub robot_start: Place,
    /// The search query q_s, with the appearance q_a in words.
    pub query: String,
    /// The person sought, with the truth.
    pub target: PersonSpec,
    /// Q_u: the target's schedule as the robot knows it, one line per entry.
    #[serde(default)]
    pub user_schedule: Vec<String>,
    /// Q_s: the system database (bookings, closures, records, logs), one line per entry.
    #[serde(default)]
    pub database: Vec<String>,
    /// Other people, look-alikes included.
    #[serde(default)]
    pub distractors: Vec<PersonSpec>,
    /// How close the robot must come to the target, metres.
    #[serde(default = "default_success")]
    pub success_distance_m: f64,
    /// Mixed into every run's seed so scenarios differ even at the same run seed.
    #[serde(default)]
    pub seed: u64,
    /// Why a careful reader can find the person (for authors and reviewers; planners never see
    /// it).
    #[serde(default)]
    pub rationale: String,
}

fn default_limit() -> f64 {
    45.0
}

fn default_success() -> f64 {
    3.0
}

/// A scenario with its environment resolved and every time and region checked.
#[derive(Clone, Debug)]
pub struct LoadedScenario {
    /// The file.
    pub path: PathBuf,
    /// Its contents.
    pub scenario: Scenario,
    /// The building.
    pub env: Environment,
    /// Start, minutes since midnight.
    pub start_min: u32,
    /// The target's itinerary with region ids.
    pub target_itinerary: Itinerary,
    /// Each distractor's itinerary with region ids.
    pub distractor_itineraries: Vec<Itinerary>,
    /// The robot's start region id, when given by region.
    pub start_region: Option<String>,
}

impl LoadedScenario {
    /// Q_db as the planners get it: the schedule lines (prefixed with whose schedule it is)
    /// followed by the system database.
    pub fn database(&self) -> Vec<String> {
        let s = &self.scenario;
        s.user_schedule
            .iter()
            .map(|l| format!("{}'s schedule: {l}", s.target.name))
            .chain(s.database.iter().cloned())
            .collect()
    }

    /// The region id the target is really in at the start.
    pub fn target_region_at_start(&self) -> Option<&str> {
        self.target_itinerary
            .stay_at(self.start_min as f64)
            .map(|i| self.target_itinerary.0[i].region.as_str())
    }
}

/// Minutes of a strict 24-hour "HH:MM" (two digits, colon, two digits; nothing else).
fn clock_minutes(v: &str) -> Option<u32> {
    let b = v.as_bytes();
    let digits = [0, 1, 3, 4]
        .iter()
        .all(|&i| b.get(i).is_some_and(u8::is_ascii_digit));
    if b.len() != 5 || b[2] != b':' || !digits {
        return None;
    }
    minutes(v)
}

/// 1-based line where a dotted field path (`target.itinerary[1].region`) is written, found by
/// walking the YAML text key by key and list item by list item (block and flow style).
fn locate(text: &str, path: &str) -> Option<usize> {
    let lines: Vec<&str> = text.lines().collect();
    let mut at = 0usize;
    let mut parts = Vec::new();
    for seg in path.split('.') {
        let (key, idx) = match seg.split_once('[') {
            Some((k, rest)) => (k, rest.trim_end_matches(']').parse::<usize>().ok()),
            None => (seg, None),
        };
        parts.push((key, idx));
    }
    let key_at = |line: &str, key: &str| {
        let t = line.trim_start().trim_start_matches("- ");
        t.starts_with(&format!("{key}:"))
            || line.contains(&format!("{{{key}:"))
            || line.contains(&format!(", {key}:"))
    };
    for (n, (key, idx)) in parts.iter().enumerate() {
        // The key on this line (flow style) or a later one.
        let k = (at..lines.len()).find(|&i| key_at(lines[i], key))?;
        at = k;
        if let Some(i) = idx {
            // The i-th list item after the key, at the indentation of the first.
            let items: Vec<usize> = (k + 1..lines.len())
                .take_while(|&j| {
                    let l = lines[j];
                    l.trim().is_empty() || l.starts_with(' ') || l.starts_with('-')
                })
                .filter(|&j| lines[j].trim_start().starts_with("- "))
                .collect();
            let indent = items
                .first()
                .map(|&j| lines[j].len() - lines[j].trim_start().len())?;
            let same: Vec<usize> = items
                .into_iter()
                .filter(|&j| lines[j].len() - lines[j].trim_start().len() == indent)
                .collect();
            at = *same.get(*i)?;
            if n + 1 == parts.len() {
                return Some(at + 1);
            }
        }
    }
    Some(at + 1)
}

/// 1-based line of the first occurrence of `needle` at or after `from_line`, for messages.
fn line_of(text: &str, needle: &str, from_line: usize) -> Option<usize> {
    text.lines()
        .enumerate()
        .skip(from_line.saturating_sub(1))
        .find(|(_, l)| l.contains(needle))
        .map(|(i, _)| i + 1)
}

/// Reads, parses and checks a scenario file.
pub fn load_scenario(path: &Path) -> Result<LoadedScenario, EvalError> {
    let text = std::fs::read_to_string(path).map_err(|e| EvalError::read(path, e))?;
    parse_scenario(path, &text)
}

/// Parses and checks scenario text; `path` is for messages and for resolving a floor-plan file.
pub fn parse_scenario(path: &Path, text: &str) -> Result<LoadedScenario, EvalError> {
    let scenario: Scenario = serde_saphyr::from_str(text).map_err(|e| EvalError::Syntax {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    let field = |name: &str, needle: &str, message: String| EvalError::Field {
        path: path.to_path_buf(),
        line: locate(text, name).or_else(|| line_of(text, needle, 1)),
        field: name.to_string(),
        message,
    };
    if let Some(f) = &scenario.format
        && f != SCENARIO_FORMAT
    {
        return Err(field(
            "format",
            "format:",
            format!("unknown format {f:?}; this version reads {SCENARIO_FORMAT:?}"),
        ));
    }
    if scenario.id.trim().is_empty()
        || !scenario
            .id
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c))
    {
        return Err(field(
            "id",
            "id:",
            format!(
                "{:?} is not a usable id; use letters, digits, '-', '_' or '.'",
                scenario.id
            ),
        ));
    }
    let env = match Environment::builtin(&scenario.environment) {
        Some(e) => e,
        None => {
            let p = path
                .parent()
                .unwrap_or(Path::new("."))
                .join(&scenario.environment);
            if !p.exists() {
                return Err(field(
                    "environment",
                    "environment:",
                    format!(
                        "{:?} is neither a built-in environment (hospital, office) nor a floor-plan file next to the scenario",
                        scenario.environment
                    ),
                ));
            }
            Environment::load(&p)?
        }
    };
    let region_list = env
        .regions
        .iter()
        .map(|r| r.id.as_str())
        .collect::<Vec<_>>()
        .join(", ");
    let resolve = |name: &str| -> Option<String> {
        let n = name.trim().to_lowercase();
        env.regions
            .iter()
            .find(|r| r.id.to_lowercase() == n || r.name.to_lowercase() == n)
            .map(|r| r.id.clone())
    };
    let time = |name: &str, value: &str| -> Result<u32, EvalError> {
        clock_minutes(value).ok_or_else(|| {
            field(
                name,
                value,
                format!("{value:?} is not a time; expected \"HH:MM\" (24-hour clock)"),
            )
        })
    };
    let start_min = time("start_time", &scenario.start_time)?;
    if !(scenario.time_limit_min > 0.0 && scenario.time_limit_min <= 24.0 * 60.0) {
        return Err(field(
            "time_limit_min",
            "time_limit_min",
            format!(
                "{} is not a time limit; expected minutes, more than 0 and at most a day",
                scenario.time_limit_min
            ),
        ));
    }
    if scenario.success_distance_m.is_nan() || scenario.success_distance_m <= 0.0 {
        return Err(field(
            "success_distance_m",
            "success_distance_m",
            "expected a positive distance in metres".into(),
        ));
    }
    if scenario.query.trim().is_empty() {
        return Err(field("query", "query", "the search query is empty".into()));
    }
    let start_region = match &scenario.robot_start {
        Place::Region { region } => Some(resolve(region).ok_or_else(|| {
            field(
                "robot_start.region",
                region,
                format!(
                    "{region:?} is not a region of {}; the regions are {region_list}",
                    env.name
                ),
            )
        })?),
        Place::Waypoint { waypoint } if *waypoint == 0 => {
            return Err(field(
                "robot_start.waypoint",
                "waypoint",
                "waypoint ids start at 1".into(),
            ));
        }
        _ => None,
    };
    match scenario.schedule_type {
        ScheduleType::None if !scenario.user_schedule.is_empty() => {
            return Err(field(
                "user_schedule",
                "user_schedule",
                "a scenario of schedule_type none gives the robot no schedule; move these lines to `database` or change the type".into(),
            ));
        }
        ScheduleType::Complete | ScheduleType::Shifted | ScheduleType::Partial
            if scenario.user_schedule.is_empty() =>
        {
            return Err(field(
                "user_schedule",
                "schedule_type",
                format!(
                    "schedule_type {} needs the schedule the robot knows in `user_schedule`",
                    scenario.schedule_type.key()
                ),
            ));
        }
        _ => {}
    }
    let itinerary = |who: &str, p: &PersonSpec| -> Result<Itinerary, EvalError> {
        if p.itinerary.is_empty() {
            return Err(field(
                &format!("{who}.itinerary"),
                &p.name,
                format!("{} has no itinerary; give at least one stay", p.name),
            ));
        }
        let mut stays = Vec::new();
        for (i, s) in p.itinerary.iter().enumerate() {
            let f = format!("{who}.itinerary[{i}]");
            let region = resolve(&s.region).ok_or_else(|| {
                field(
                    &format!("{f}.region"),
                    &s.region,
                    format!(
                        "{:?} is not a region of {}; the regions are {region_list}",
                        s.region, env.name
                    ),
                )
            })?;
            if let Some(label) = &s.near {
                let known: Vec<&str> = env
                    .objects
                    .iter()
                    .filter(|o| {
                        env.regions
                            .iter()
                            .find(|r| r.id == region)
                            .is_some_and(|r| r.contains(o.x, o.y))
                    })
                    .map(|o| o.label.as_str())
                    .collect();
                if !known.contains(&label.as_str()) {
                    let mut k = known.clone();
                    k.sort();
                    k.dedup();
                    return Err(field(
                        &format!("{f}.near"),
                        label,
                        format!(
                            "there is no {label:?} in {region}; its objects are {}",
                            k.join(", ")
                        ),
                    ));
                }
            }
            stays.push(Stay {
                region,
                from: time(&format!("{f}.from"), &s.from)?,
                to: time(&format!("{f}.to"), &s.to)?,
                activity: s.activity.clone(),
                near: s.near.clone(),
            });
        }
        let it = Itinerary(stays);
        it.validate()
            .map_err(|m| field(&format!("{who}.itinerary"), &p.name, m))?;
        if it.stay_at(start_min as f64).is_none() {
            return Err(field(
                &format!("{who}.itinerary[0].from"),
                &p.itinerary[0].from,
                format!(
                    "{} is nowhere at the start time {}; the first stay must begin by then",
                    p.name, scenario.start_time
                ),
            ));
        }
        Ok(it)
    };
    let target_itinerary = itinerary("target", &scenario.target)?;
    let mut distractor_itineraries = Vec::new();
    for (i, d) in scenario.distractors.iter().enumerate() {
        distractor_itineraries.push(itinerary(&format!("distractors[{i}]"), d)?);
    }
    let roles_ok = |a: &Appearance| !a.role.trim().is_empty() && !a.clothing.trim().is_empty();
    if !roles_ok(&scenario.target.appearance) {
        return Err(field(
            "target.appearance",
            "appearance",
            "the target needs a role and clothing the camera can see".into(),
        ));
    }
    Ok(LoadedScenario {
        path: path.to_path_buf(),
        scenario,
        env,
        start_min,
        target_itinerary,
        distractor_itineraries,
        start_region,
    })
}
