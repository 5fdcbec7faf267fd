//! `mllm-search search` and `mllm-search methods`: one episode of a scenario with any of the
//! ten methods, its outcome printed and its trace, picture and transcript written.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use mllm_search_eval::runner::{RunOptions, Site, episode_png, run_episode};
use mllm_search_eval::scenario::load_scenario;
use mllm_search_mllm::offline::OFFLINE_NAME;
use mllm_search_planner::method::Method;
use mllm_search_planner::region::MapView;
use mllm_search_planner::search::ReasoningTime;

use crate::mllm_cmd::MllmArgs;

/// Arguments of `search`.
#[derive(Args)]
pub struct SearchArgs {
    /// The scenario file (see docs/scenarios.md; 80 under scenarios/).
    #[arg(long)]
    pub scenario: PathBuf,
    /// Method name (`mllm-search methods` lists them).
    #[arg(long, default_value = "mllm-search", value_parser = parse_method)]
    pub method: Method,
    /// Run seed: people's placement, sensor noise, random choices.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Output folder for trace.json, episode.png and transcript.jsonl
    /// [default: out/search/<scenario id>-<method>].
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// How the map reaches the model: image, text or both [default: image for vision models].
    #[arg(long)]
    pub view: Option<String>,
    /// Reasoning time on the robot's clock: modelled (from tokens; deterministic) or measured
    /// [default: modelled offline and for replays, measured for live models].
    #[arg(long)]
    pub reasoning_time: Option<String>,
    /// Plan on this map instead of the true one: a folder written by `map survey` (the map the
    /// robot built on its mapping tour) or `map build`. The world itself stays true.
    #[arg(long)]
    pub map_dir: Option<PathBuf>,
    /// The model to use.
    #[command(flatten)]
    pub mllm: MllmArgs,
}

/// Parses a method name for clap.
pub fn parse_method(s: &str) -> Result<Method, String> {
    s.parse()
}

/// Parses `--view`.
pub fn parse_view(v: Option<&str>) -> Result<MapView> {
    Ok(match v.unwrap_or("image") {
        "image" => MapView::Image,
        "text" => MapView::Text,
        "both" => MapView::Both,
        other => anyhow::bail!("--view {other:?}: expected image, text or both"),
    })
}

/// Parses `--reasoning-time`, defaulting by backend.
pub fn parse_reasoning(v: Option<&str>, model: &str, replay: bool) -> Result<ReasoningTime> {
    Ok(match v {
        Some("modelled") | Some("modeled") => ReasoningTime::Modelled,
        Some("measured") => ReasoningTime::Measured,
        Some(other) => anyhow::bail!("--reasoning-time {other:?}: expected modelled or measured"),
        None if model == OFFLINE_NAME || replay => ReasoningTime::Modelled,
        None => ReasoningTime::Measured,
    })
}

/// `mllm-search methods`.
pub fn methods() -> Result<()> {
    for m in Method::ALL {
        println!("{:<14} {}", m.name(), m.summary());
    }
    Ok(())
}

/// `mllm-search search`.
pub fn search(args: SearchArgs) -> Result<()> {
    let sc = load_scenario(&args.scenario)?;
    let out = args.out.clone().unwrap_or_else(|| {
        PathBuf::from("out/search").join(format!("{}-{}", sc.scenario.id, args.method.name()))
    });
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    let mut mllm_args = args.mllm.clone();
    // Every call is recorded next to the trace, unless this run replays a recording (then the
    // recording is the transcript, and is read before anything in the folder is replaced).
    if mllm_args.replay.is_none() && mllm_args.transcript.is_none() {
        mllm_args.transcript = Some(out.join("transcript.jsonl"));
    }
    let mllm = {
        if let Some(t) = &mllm_args.transcript
            && t.starts_with(&out)
            && t.exists()
        {
            std::fs::remove_file(t).with_context(|| format!("replacing {}", t.display()))?;
        }
        mllm_args.backend()?
    };
    let transcript = mllm_args.transcript.clone();
    let site = Site::build(&sc.env)?;
    let plan_site = match &args.map_dir {
        Some(d) => Some(
            Site::from_bundle(d)
                .with_context(|| format!("loading the planning map from {}", d.display()))?,
        ),
        None => None,
    };
    let opts = RunOptions {
        plan_site,
        method: args.method,
        seed: args.seed,
        view: parse_view(args.view.as_deref())?,
        max_reasks: mllm_args.max_reasks,
        reasoning: parse_reasoning(
            args.reasoning_time.as_deref(),
            &mllm.name(),
            mllm_args.replay.is_some(),
        )?,
    };
    let (record, trace) = run_episode(&sc, &site, mllm.as_ref(), &opts)?;
    let trace_path = out.join("trace.json");
    let doc = serde_json::json!({"record": record, "trace": trace});
    std::fs::write(&trace_path, serde_json::to_string_pretty(&doc)?)
        .with_context(|| format!("writing {}", trace_path.display()))?;
    let r = &record.result;
    let caption = format!(
        "{} · {} · {} in {:.1} min",
        sc.scenario.id,
        args.method.name(),
        if r.success { "found" } else { "not found" },
        r.search_time_s / 60.0
    );
    let png_path = out.join("episode.png");
    std::fs::write(&png_path, episode_png(&site, &trace, &caption))
        .with_context(|| format!("writing {}", png_path.display()))?;
    println!(
        "{} with {} ({}), seed {}",
        sc.scenario.id,
        args.method.name(),
        record.model,
        args.seed
    );
    for d in &trace.decisions {
        let kind = d["kind"].as_str().unwrap_or("?");
        let time = d["time"].as_str().unwrap_or("");
        let cost = &d["cost"];
        let tokens = format!(
            "{} + {} tokens",
            cost["prompt_tokens"].as_u64().unwrap_or(0),
            cost["completion_tokens"].as_u64().unwrap_or(0)
        );
        match kind {
            "region" | "single_stage" => println!(
                "  {time}  region  -> {:<22} {tokens}{}",
                d["chosen"].as_str().unwrap_or("?"),
                if d["fell_back"] == true {
                    " (fell back)"
                } else {
                    ""
                }
            ),
            "path" => println!(
                "  {time}  path    {} {tokens}{}",
                d["path"]
                    .as_array()
                    .map(|p| p
                        .iter()
                        .map(|w| w.to_string())
                        .collect::<Vec<_>>()
                        .join("-"))
                    .unwrap_or_default(),
                if d["fell_back"] == true {
                    " (fell back to the shortest)"
                } else {
                    ""
                }
            ),
            "verify" => println!(
                "  {time}  verify  {} -> {} {tokens}",
                d["observed"]["role"].as_str().unwrap_or("person"),
                if d["match"] == true { "match" } else { "no" }
            ),
            "probabilities" => println!("  {time}  user model (location PDF) {tokens}"),
            _ => {}
        }
    }
    let spl = if r.success {
        r.shortest_path_m / r.path_length_m.max(r.shortest_path_m).max(1e-9)
    } else {
        0.0
    };
    println!(
        "{}: SPL {:.2}, search time {:.1} min, path {:.0} m (shortest {:.0} m), {} calls, {} prompt + {} completion tokens{}",
        if r.success { "FOUND" } else { "NOT FOUND" },
        spl,
        r.search_time_s / 60.0,
        r.path_length_m,
        r.shortest_path_m,
        record.calls,
        record.usage.prompt_tokens,
        record.usage.completion_tokens,
        if record.model == OFFLINE_NAME {
            " (estimated)"
        } else {
            ""
        }
    );
    if let Some(e) = &record.error {
        println!("stopped early: {e}");
    }
    println!("trace: {}", trace_path.display());
    match &transcript {
        Some(t) => println!("transcript: {}", t.display()),
        None => println!(
            "transcript: replayed from {}",
            mllm_args
                .replay
                .as_ref()
                .map_or(String::new(), |r| r.display().to_string())
        ),
    }
    println!("picture: {}", png_path.display());
    Ok(())
}
