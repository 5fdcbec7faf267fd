//! `mllm-search bench`: Table I regenerated, resumable, with plots and every episode's trace
//! and picture.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use mllm_search_eval::bench::{
    BenchPlan, run_bench, table, table_csv, table_markdown, usage_markdown,
};
use mllm_search_eval::plot::{table_png, table_svg};
use mllm_search_eval::runner::RunOptions;
use mllm_search_eval::scenario::load_scenario;
use mllm_search_planner::method::Method;

use crate::mllm_cmd::MllmArgs;
use crate::search_cmd::{parse_reasoning, parse_view};

/// Arguments of `bench`.
#[derive(Args)]
pub struct BenchArgs {
    /// Scenario files or folders [default: scenarios/hospital and scenarios/office].
    #[arg(long, num_args = 1..)]
    pub scenarios: Vec<PathBuf>,
    /// Comma-separated method names [default: all ten].
    #[arg(long, value_delimiter = ',')]
    pub methods: Vec<String>,
    /// Seeds per scenario and method.
    #[arg(long, default_value_t = 1)]
    pub seeds: u64,
    /// Output folder (results.jsonl, table.md/csv, table.png/svg, episodes/).
    #[arg(long, default_value = "out/bench")]
    pub out: PathBuf,
    /// Episodes at once (and so model calls in flight at most) [default: number of cores].
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Skip the per-episode trace.json and episode.png.
    #[arg(long)]
    pub no_pictures: bool,
    /// Discard earlier results in --out instead of resuming them.
    #[arg(long)]
    pub fresh: bool,
    /// Plan on a map the robot built for an environment: ENV=DIR with DIR from `map survey`
    /// (repeat for each environment).
    #[arg(long, value_name = "ENV=DIR")]
    pub map_dir: Vec<String>,
    /// How the map reaches the model: image, text or both [default: image for vision models].
    #[arg(long)]
    pub view: Option<String>,
    /// Reasoning time: modelled or measured [default: modelled offline, measured live].
    #[arg(long)]
    pub reasoning_time: Option<String>,
    /// The model to use.
    #[command(flatten)]
    pub mllm: MllmArgs,
}

/// `mllm-search bench`.
pub fn bench(args: BenchArgs) -> Result<()> {
    let t0 = Instant::now();
    let dirs = if args.scenarios.is_empty() {
        vec![
            PathBuf::from("scenarios/hospital"),
            PathBuf::from("scenarios/office"),
        ]
    } else {
        args.scenarios.clone()
    };
    let files = crate::scenario_files(&dirs)?;
    let mut scenarios = Vec::new();
    for f in &files {
        scenarios.push(load_scenario(f)?);
    }
    let mut ids = std::collections::HashSet::new();
    for s in &scenarios {
        if !ids.insert(s.scenario.id.clone()) {
            bail!(
                "{}: scenario id {:?} appears twice",
                s.path.display(),
                s.scenario.id
            );
        }
    }
    let methods: Vec<Method> = if args.methods.is_empty() {
        Method::ALL.to_vec()
    } else {
        args.methods
            .iter()
            .map(|m| m.parse::<Method>().map_err(anyhow::Error::msg))
            .collect::<Result<_>>()?
    };
    let mllm = args.mllm.backend()?;
    let opts = RunOptions {
        view: parse_view(args.view.as_deref())?,
        max_reasks: args.mllm.max_reasks,
        reasoning: parse_reasoning(
            args.reasoning_time.as_deref(),
            &mllm.name(),
            args.mllm.replay.is_some(),
        )?,
        ..RunOptions::default()
    };
    let jobs = args
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(2, |n| n.get()));
    let mut plan_maps = std::collections::BTreeMap::new();
    for spec in &args.map_dir {
        let Some((env, dir)) = spec.split_once('=') else {
            bail!("--map-dir {spec:?}: expected ENV=DIR, e.g. hospital=out/survey-hospital");
        };
        let site = mllm_search_eval::runner::Site::from_bundle(std::path::Path::new(dir))
            .with_context(|| format!("loading the planning map for {env} from {dir}"))?;
        plan_maps.insert(env.to_string(), (PathBuf::from(dir), site));
    }
    let plan = BenchPlan {
        plan_maps,
        scenarios: &scenarios,
        methods: &methods,
        seeds: args.seeds,
        out: &args.out,
        options: opts,
        pictures: !args.no_pictures,
        jobs,
        fresh: args.fresh,
    };
    let total = scenarios.len() * methods.len() * args.seeds as usize;
    eprintln!(
        "{} scenarios x {} methods x {} seed(s) = {total} episodes with {} on {jobs} thread(s) into {}",
        scenarios.len(),
        methods.len(),
        args.seeds,
        mllm.name(),
        args.out.display()
    );
    let bar = ProgressBar::new(total as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} episodes  {elapsed} (eta {eta})  {msg}")
            .expect("progress template"),
    );
    let progress = |done: usize, _total: usize, r: &mllm_search_eval::runner::EpisodeRecord| {
        bar.set_position(done as u64);
        bar.set_message(format!("{} {}", r.scenario, r.method.name()));
    };
    let records = run_bench(&plan, mllm.as_ref(), &progress)?;
    bar.finish_and_clear();
    let t = table(&records);
    let md = table_markdown(&t);
    let write = |name: &str, bytes: &[u8]| -> Result<PathBuf> {
        let p = args.out.join(name);
        std::fs::write(&p, bytes).with_context(|| format!("writing {}", p.display()))?;
        Ok(p)
    };
    write("table.md", md.as_bytes())?;
    let usage = usage_markdown(&records);
    write("usage.md", usage.as_bytes())?;
    write("table.csv", table_csv(&t).as_bytes())?;
    write("table.png", &table_png(&t).map_err(anyhow::Error::msg)?)?;
    write(
        "table.svg",
        table_svg(&t).map_err(anyhow::Error::msg)?.as_bytes(),
    )?;
    let errors = records.iter().filter(|r| r.error.is_some()).count();
    println!("{md}");
    println!("{usage}");
    println!(
        "{} episodes ({} model errors) in {:.1} s; ST is minutes over successful episodes",
        records.len(),
        errors,
        t0.elapsed().as_secs_f64()
    );
    println!(
        "wrote {}/table.md, table.csv, table.png, table.svg, usage.md, results.jsonl{}",
        args.out.display(),
        if plan.pictures {
            ", episodes/<scenario>/<method>-s<seed>/"
        } else {
            ""
        }
    );
    Ok(())
}
