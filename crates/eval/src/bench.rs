//! The Table I benchmark: methods x scenarios x seeds run in parallel, each finished episode
//! appended as one JSON line to `results.jsonl` (so a killed run resumes without losing or
//! repeating an episode), with its trace and picture, and the table and plots made from the
//! results file alone.

use std::collections::{BTreeMap, HashMap, HashSet};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use mllm_search_mllm::Mllm;
use mllm_search_planner::method::Method;
use mllm_search_sim::metrics::{EpisodeResult, aggregate};
use rayon::prelude::*;

use crate::error::EvalError;
use crate::runner::{EpisodeRecord, RunOptions, Site, episode_png, run_episode};
use crate::scenario::{LoadedScenario, ScheduleType};

/// What to run.
pub struct BenchPlan<'a> {
    /// The scenarios.
    pub scenarios: &'a [LoadedScenario],
    /// The methods (rows).
    pub methods: &'a [Method],
    /// Seeds 0..seeds per scenario and method.
    pub seeds: u64,
    /// Output folder.
    pub out: &'a Path,
    /// Settings shared by every episode (method and seed are set per episode).
    pub options: RunOptions,
    /// Write each episode's trace.json and episode.png.
    pub pictures: bool,
    /// Episodes run at once (and so MLLM calls in flight at most).
    pub jobs: usize,
    /// Discard earlier results in `out` instead of resuming.
    pub fresh: bool,
    /// Per environment name, the map the planners use instead of the true one (a surveyed
    /// map), with the folder it came from.
    pub plan_maps: BTreeMap<String, (PathBuf, Arc<Site>)>,
}

/// What must match for a folder's results to be resumed: the build, the backend and the run
/// settings (methods, scenarios and seeds may grow).
fn manifest(plan: &BenchPlan, mllm: &dyn Mllm) -> serde_json::Value {
    serde_json::json!({
        "format": "mllm-search.bench/1",
        "version": env!("CARGO_PKG_VERSION"),
        "model": mllm.name(),
        "view": plan.options.view,
        "reasoning": plan.options.reasoning,
        "max_reasks": plan.options.max_reasks,
        "plan_maps": plan.plan_maps.iter().map(|(e, (d, _))| (e.clone(), d.display().to_string())).collect::<BTreeMap<_, _>>(),
    })
}

/// Reads a results file: the records and the number of unreadable lines dropped (a run killed
/// while writing leaves at most its last line cut short).
pub fn read_results(path: &Path) -> Result<(Vec<EpisodeRecord>, usize), EvalError> {
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok((Vec::new(), 0)),
        Err(e) => return Err(EvalError::read(path, e)),
    };
    let mut out = Vec::new();
    let mut bad = 0;
    for line in text.lines().filter(|l| !l.trim().is_empty()) {
        match serde_json::from_str::<EpisodeRecord>(line) {
            Ok(r) => out.push(r),
            Err(_) => bad += 1,
        }
    }
    Ok((out, bad))
}

/// Rewrites the results file with only its readable, distinct records (after a kill).
fn compact(path: &Path, records: &[EpisodeRecord]) -> Result<(), EvalError> {
    let tmp = path.with_extension("jsonl.tmp");
    let mut text = String::new();
    for r in records {
        text.push_str(&serde_json::to_string(r).expect("record serialises"));
        text.push('\n');
    }
    std::fs::write(&tmp, text).map_err(|e| EvalError::write(&tmp, e))?;
    std::fs::rename(&tmp, path).map_err(|e| EvalError::write(path, e))
}

/// Progress callback: (episodes done, episodes total, the record just finished).
pub type Progress<'a> = dyn Fn(usize, usize, &EpisodeRecord) + Sync + 'a;

/// Runs every episode of the plan that the results file does not hold yet; returns all records
/// (old and new) in plan order.
pub fn run_bench(
    plan: &BenchPlan,
    mllm: &dyn Mllm,
    progress: &Progress,
) -> Result<Vec<EpisodeRecord>, EvalError> {
    std::fs::create_dir_all(plan.out).map_err(|e| EvalError::write(plan.out, e))?;
    let results = plan.out.join("results.jsonl");
    let manifest_path = plan.out.join("bench.json");
    if plan.fresh {
        for p in [&results, &manifest_path] {
            if p.exists() {
                std::fs::remove_file(p).map_err(|e| EvalError::write(p, e))?;
            }
        }
        let episodes = plan.out.join("episodes");
        if episodes.exists() {
            std::fs::remove_dir_all(&episodes).map_err(|e| EvalError::write(&episodes, e))?;
        }
    }
    let want = manifest(plan, mllm);
    match std::fs::read_to_string(&manifest_path) {
        Ok(text) => {
            let have: serde_json::Value = serde_json::from_str(&text).unwrap_or_default();
            if have != want {
                return Err(EvalError::Mismatch {
                    path: manifest_path.clone(),
                    message: format!(
                        "the results here were made with {have}, this run is {want}; resuming would mix them. Use another --out, or --fresh to start over"
                    ),
                });
            }
        }
        Err(_) if results.exists() => {
            return Err(EvalError::Mismatch {
                path: manifest_path.clone(),
                message: "results.jsonl is here without the bench.json saying how it was made; use another --out, or --fresh to start over".into(),
            });
        }
        Err(_) => {
            std::fs::write(
                &manifest_path,
                serde_json::to_string_pretty(&want).expect("manifest"),
            )
            .map_err(|e| EvalError::write(&manifest_path, e))?;
        }
    }
    let (old, bad) = read_results(&results)?;
    let mut seen = HashSet::new();
    let old: Vec<EpisodeRecord> = old.into_iter().filter(|r| seen.insert(r.key())).collect();
    if bad > 0 {
        compact(&results, &old)?;
    }
    // Sites, built once per environment.
    let mut sites: HashMap<String, Arc<Site>> = HashMap::new();
    for sc in plan.scenarios {
        if !sites.contains_key(&sc.env.name) {
            sites.insert(sc.env.name.clone(), Site::build(&sc.env)?);
        }
    }
    let mut jobs = Vec::new();
    for sc in plan.scenarios {
        for &m in plan.methods {
            for seed in 0..plan.seeds {
                if !seen.contains(&(sc.scenario.id.clone(), m, seed)) {
                    jobs.push((sc, m, seed));
                }
            }
        }
    }
    let total = plan.scenarios.len() * plan.methods.len() * plan.seeds as usize;
    let done = Mutex::new(total - jobs.len());
    let file = Mutex::new(
        std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(&results)
            .map_err(|e| EvalError::write(&results, e))?,
    );
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(plan.jobs.max(1))
        .build()
        .expect("thread pool");
    let fresh: Result<Vec<EpisodeRecord>, EvalError> = pool.install(|| {
        jobs.par_iter()
            .map(|&(sc, method, seed)| {
                let site = &sites[&sc.env.name];
                let opts = RunOptions {
                    method,
                    seed,
                    plan_site: plan.plan_maps.get(&sc.env.name).map(|(_, s)| s.clone()),
                    ..plan.options.clone()
                };
                let (record, trace) = run_episode(sc, site, mllm, &opts)?;
                if plan.pictures {
                    let dir = episode_dir(plan.out, &record);
                    std::fs::create_dir_all(&dir).map_err(|e| EvalError::write(&dir, e))?;
                    let t = dir.join("trace.json");
                    let doc = serde_json::json!({"record": record, "trace": trace});
                    std::fs::write(&t, serde_json::to_string(&doc).expect("trace serialises"))
                        .map_err(|e| EvalError::write(&t, e))?;
                    let caption = format!(
                        "{} · {} · seed {} · {}",
                        record.scenario,
                        method.name(),
                        seed,
                        if record.result.success {
                            "found"
                        } else {
                            "not found"
                        }
                    );
                    let p = dir.join("episode.png");
                    std::fs::write(&p, episode_png(site, &trace, &caption))
                        .map_err(|e| EvalError::write(&p, e))?;
                }
                {
                    let mut f = file.lock().expect("results file lock");
                    let line = serde_json::to_string(&record).expect("record serialises");
                    writeln!(f, "{line}")
                        .and_then(|_| f.flush())
                        .map_err(|e| EvalError::write(&results, e))?;
                }
                let mut d = done.lock().expect("progress lock");
                *d += 1;
                progress(*d, total, &record);
                Ok(record)
            })
            .collect()
    });
    let fresh = fresh?;
    let mut all = old;
    all.extend(fresh);
    let order: HashMap<(String, Method, u64), usize> = plan
        .scenarios
        .iter()
        .enumerate()
        .flat_map(|(i, sc)| {
            plan.methods.iter().enumerate().flat_map(move |(j, &m)| {
                (0..plan.seeds).map(move |s| {
                    (
                        (sc.scenario.id.clone(), m, s),
                        (i * 1000 + j) * 1000 + s as usize,
                    )
                })
            })
        })
        .collect();
    all.retain(|r| order.contains_key(&r.key()));
    all.sort_by_key(|r| order[&r.key()]);
    Ok(all)
}

/// Folder of one episode's trace and picture.
pub fn episode_dir(out: &Path, r: &EpisodeRecord) -> PathBuf {
    out.join("episodes")
        .join(&r.scenario)
        .join(format!("{}-s{}", r.method.name(), r.seed))
}

/// One cell of Table I.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cell {
    /// Episodes.
    pub n: usize,
    /// Success rate.
    pub sr: f64,
    /// Success weighted by path length.
    pub spl: f64,
    /// Mean search time of successful episodes, minutes (NaN when none succeeded).
    pub st_min: f64,
    /// Mean search time with failures at their limit, minutes.
    pub st_all_min: f64,
}

/// Table I: (method, environment, schedule type) -> cell.
pub type Table = BTreeMap<(Method, String, ScheduleType), Cell>;

/// Aggregates records into Table I cells.
pub fn table(records: &[EpisodeRecord]) -> Table {
    let mut groups: BTreeMap<(Method, String, ScheduleType), Vec<EpisodeResult>> = BTreeMap::new();
    for r in records {
        groups
            .entry((r.method, r.environment.clone(), r.schedule_type))
            .or_default()
            .push(r.result.clone());
    }
    groups
        .into_iter()
        .map(|(k, v)| {
            let a = aggregate(&v);
            (
                k,
                Cell {
                    n: a.n,
                    sr: a.sr,
                    spl: a.spl,
                    st_min: a.st_success_s / 60.0,
                    st_all_min: a.st_all_s / 60.0,
                },
            )
        })
        .collect()
}

fn environments(t: &Table) -> Vec<String> {
    let mut envs: Vec<String> = t.keys().map(|k| k.1.clone()).collect();
    envs.sort();
    envs.dedup();
    envs
}

fn methods_in(t: &Table) -> Vec<Method> {
    let mut ms: Vec<Method> = t.keys().map(|k| k.0).collect();
    ms.sort();
    ms.dedup();
    ms
}

fn fmt_st(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.1}")
    } else {
        "–".into()
    }
}

/// Table I as Markdown, in the paper's layout: rows are methods, columns environment x
/// schedule type x (SR, SPL, ST in minutes over successful episodes).
pub fn table_markdown(t: &Table) -> String {
    let envs = environments(t);
    let mut head1 = String::from("| Environment |");
    let mut head2 = String::from("| |");
    let mut head3 = String::from("| Method |");
    let mut rule = String::from("|---|");
    for e in &envs {
        for (i, s) in ScheduleType::ALL.iter().enumerate() {
            head1.push_str(&format!(
                " {} | | |",
                if i == 0 { title(e) } else { String::new() }
            ));
            head2.push_str(&format!(" {} | | |", s.heading()));
            head3.push_str(" SR | SPL | ST |");
            rule.push_str("---|---|---|");
        }
    }
    let mut out = format!("{head1}\n{rule}\n{head2}\n{head3}\n");
    let mut section = None;
    for m in methods_in(t) {
        let sec = if m.is_baseline() {
            "*Comparison Methods*"
        } else {
            "*Ablation Methods*"
        };
        if section != Some(sec) {
            out.push_str(&format!("| {sec} |{}\n", " |".repeat(envs.len() * 12)));
            section = Some(sec);
        }
        out.push_str(&format!("| {} |", m.label()));
        for e in &envs {
            for s in ScheduleType::ALL {
                match t.get(&(m, e.clone(), s)) {
                    Some(c) => out.push_str(&format!(
                        " {:.2} | {:.2} | {} |",
                        c.sr,
                        c.spl,
                        fmt_st(c.st_min)
                    )),
                    None => out.push_str(" | | |"),
                }
            }
        }
        out.push('\n');
    }
    out
}

fn title(env: &str) -> String {
    let mut c = env.chars();
    match c.next() {
        Some(f) => f.to_uppercase().chain(c).collect(),
        None => String::new(),
    }
}

/// Table I as CSV, one row per (method, environment, schedule type).
pub fn table_csv(t: &Table) -> String {
    let mut out =
        String::from("method,label,environment,schedule_type,episodes,sr,spl,st_min,st_all_min\n");
    for ((m, e, s), c) in t {
        out.push_str(&format!(
            "{},\"{}\",{},{},{},{:.4},{:.4},{},{:.2}\n",
            m.name(),
            m.label(),
            e,
            s.key(),
            c.n,
            c.sr,
            c.spl,
            if c.st_min.is_finite() {
                format!("{:.2}", c.st_min)
            } else {
                String::new()
            },
            c.st_all_min
        ));
    }
    out
}

/// Model use per method as Markdown: episodes, calls per episode, prompt and completion tokens
/// per call, fallbacks; estimated tokens for the offline reasoner.
pub fn usage_markdown(records: &[EpisodeRecord]) -> String {
    let mut by: BTreeMap<Method, Vec<&EpisodeRecord>> = BTreeMap::new();
    for r in records {
        by.entry(r.method).or_default().push(r);
    }
    let mut out = String::from(
        "| Method | episodes | calls / episode | prompt tokens / call | completion tokens / call | fallbacks |\n|---|---|---|---|---|---|\n",
    );
    for (m, rs) in by {
        let n = rs.len().max(1) as f64;
        let calls: u64 = rs.iter().map(|r| r.calls).sum();
        let c = calls.max(1) as f64;
        out.push_str(&format!(
            "| {} | {} | {:.1} | {:.0} | {:.0} | {} |\n",
            m.label(),
            rs.len(),
            calls as f64 / n,
            rs.iter().map(|r| r.usage.prompt_tokens).sum::<u64>() as f64 / c,
            rs.iter().map(|r| r.usage.completion_tokens).sum::<u64>() as f64 / c,
            rs.iter().map(|r| r.fallbacks).sum::<u64>()
        ));
    }
    out
}
