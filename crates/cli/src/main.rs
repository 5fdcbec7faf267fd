//! `mllm-search`: the command-line front end. Thin by design: parsing, messages and exit codes
//! live here, everything else in the library crates.

mod bench_cmd;
mod mllm_cmd;
mod search_cmd;
mod survey_cmd;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result, bail};
use clap::{Args, Parser, Subcommand};
use mllm_search_map::bundle::{read_bundle, write_bundle};
use mllm_search_map::floorplan::{BUILTIN, EnvObject, Environment};
use mllm_search_map::regions::{Region, load_regions};
use mllm_search_map::ros::load_map;
use mllm_search_map::tmg::{TmgParams, WaypointSource, build_waypoint_graph};
use mllm_search_map::wvpg::RenderOptions;

#[derive(Parser)]
#[command(
    name = "mllm-search",
    version,
    about = "Find a moving person in a known building with a multimodal LLM (MLLM-Search)"
)]
struct Cli {
    /// More log output (repeat for more).
    #[arg(short, long, action = clap::ArgAction::Count, global = true)]
    verbose: u8,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Waypoint maps: build one from an environment or a ROS map, survey one with the robot's sensors, or show one.
    #[command(subcommand)]
    Map(MapCommand),
    /// Model endpoints: check that one answers region-scoring requests properly.
    #[command(subcommand)]
    Mllm(MllmCommand),
    /// Run one search episode of a scenario with a method; writes trace, picture, transcript.
    Search(Box<search_cmd::SearchArgs>),
    /// Table I: methods x scenarios x seeds in parallel, resumable; table, plots, pictures.
    Bench(Box<bench_cmd::BenchArgs>),
    /// List the methods (`--method` names) with one line each.
    Methods,
    /// Check scenario files: every field, region, object and time; exit 1 if any is bad.
    Validate {
        /// Scenario YAML files or folders of them.
        #[arg(required = true)]
        files: Vec<PathBuf>,
    },
    /// Print the JSON Schema of a file format.
    Schema {
        /// Which format.
        #[arg(value_enum)]
        format: SchemaKind,
    },
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum SchemaKind {
    /// Scenario files (docs/scenarios.md).
    Scenario,
}

#[derive(Subcommand)]
enum MllmCommand {
    /// Send one real region-scoring request for the built-in hospital and print the checked answer.
    Check(Box<mllm_cmd::CheckArgs>),
}

#[derive(Subcommand)]
enum MapCommand {
    /// Build the waypoint graph and its visual prompt (waypoint_map.png, graph.json, map.yaml/pgm).
    Build(Box<BuildArgs>),
    /// Drive the mapping tour (lidar OG-SLAM, depth-camera S-SLAM) and build the maps from it.
    Survey(Box<survey_cmd::SurveyArgs>),
    /// Print the summary of a built waypoint map.
    Show {
        /// Folder written by `map build`.
        dir: PathBuf,
    },
}

#[derive(Args)]
struct BuildArgs {
    /// Built-in environment (hospital, office) or an environment YAML file.
    #[arg(long, conflicts_with = "map", required_unless_present = "map")]
    env: Option<String>,
    /// ROS map_server YAML (with its PGM or PNG image).
    #[arg(long)]
    map: Option<PathBuf>,
    /// Region file for --map (named polygons in map metres, or BWI locations.yaml).
    #[arg(long, requires = "map")]
    regions: Option<PathBuf>,
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
    /// YAML file with build parameters (sigma_min, sigma_max, k, area_per_waypoint, seed, ...);
    /// flags override it.
    #[arg(long)]
    config: Option<PathBuf>,
    /// Least clearance of a waypoint, metres [default: 0.35].
    #[arg(long)]
    sigma_min: Option<f64>,
    /// Longest edge, metres [default: 3.0].
    #[arg(long)]
    sigma_max: Option<f64>,
    /// Number of k-means waypoints [default: reachable safe area / area-per-waypoint].
    #[arg(short, long)]
    k: Option<usize>,
    /// Safe area per waypoint when k is derived, m^2 [default: 5].
    #[arg(long)]
    area_per_waypoint: Option<f64>,
    /// k-means seed [default: 0].
    #[arg(long)]
    seed: Option<u64>,
    /// A point the robot must reach, "x,y" in metres (picks the connected part of the map).
    #[arg(long, value_parser = parse_point)]
    start: Option<[f64; 2]>,
    /// Raster resolution for environments, metres per cell [default: the file's, else 0.05].
    #[arg(long)]
    resolution: Option<f64>,
    /// Longest side of waypoint_map.png, pixels.
    #[arg(long, default_value_t = 1024)]
    image_size: u32,
    /// Leave the edges off the picture.
    #[arg(long)]
    no_edges: bool,
}

fn parse_point(s: &str) -> Result<[f64; 2], String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    if parts.len() != 2 {
        return Err(format!("expected \"x,y\" in metres, got {s:?}"));
    }
    let x = parts[0]
        .parse::<f64>()
        .map_err(|_| format!("x is not a number: {:?}", parts[0]))?;
    let y = parts[1]
        .parse::<f64>()
        .map_err(|_| format!("y is not a number: {:?}", parts[1]))?;
    Ok([x, y])
}

fn main() -> ExitCode {
    // Die quietly when the reader of our output goes away (`mllm-search ... | head`), as Unix
    // tools do, instead of panicking on a broken pipe.
    #[cfg(unix)]
    // SAFETY: restoring the default SIGPIPE disposition before any other thread exists.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let cli = Cli::parse();
    let level = match cli.verbose {
        0 => "warn",
        1 => "info",
        _ => "debug",
    };
    tracing_subscriber::fmt()
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_default_env().unwrap_or_else(|_| level.into()),
        )
        .with_writer(std::io::stderr)
        .init();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Map(MapCommand::Build(args)) => build(*args),
        Command::Map(MapCommand::Show { dir }) => show(&dir),
        Command::Map(MapCommand::Survey(args)) => survey_cmd::run(*args),
        Command::Mllm(MllmCommand::Check(args)) => mllm_cmd::check(*args),
        Command::Search(args) => search_cmd::search(*args),
        Command::Methods => search_cmd::methods(),
        Command::Bench(args) => bench_cmd::bench(*args),
        Command::Validate { files } => validate(&files),
        Command::Schema { format } => {
            match format {
                SchemaKind::Scenario => print!("{}", mllm_search_eval::scenario::SCENARIO_SCHEMA),
            }
            Ok(())
        }
    }
}

fn load_params(args: &BuildArgs) -> Result<TmgParams> {
    let mut p = match &args.config {
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .with_context(|| format!("reading {}", path.display()))?;
            serde_saphyr_from_str(path, &text)?
        }
        None => TmgParams::default(),
    };
    if let Some(v) = args.sigma_min {
        p.sigma_min = v;
    }
    if let Some(v) = args.sigma_max {
        p.sigma_max = v;
    }
    if args.k.is_some() {
        p.k = args.k;
    }
    if let Some(v) = args.area_per_waypoint {
        p.area_per_waypoint = v;
    }
    if let Some(v) = args.seed {
        p.seed = v;
    }
    if args.start.is_some() {
        p.start = args.start;
    }
    Ok(p)
}

fn serde_saphyr_from_str(path: &Path, text: &str) -> Result<TmgParams> {
    mllm_search_map::tmg::parse_params(path, text).map_err(Into::into)
}

fn build(args: BuildArgs) -> Result<()> {
    let params = load_params(&args)?;
    let (source, title, grid, regions, objects): (String, String, _, Vec<Region>, Vec<EnvObject>) =
        if let Some(env) = &args.env {
            let environment = match Environment::builtin(env) {
                Some(e) => e,
                None => {
                    let path = Path::new(env);
                    if !path.exists() {
                        bail!(
                            "--env {env:?} is neither a built-in environment ({}) nor an existing file",
                            BUILTIN.join(", ")
                        );
                    }
                    Environment::load(path)?
                }
            };
            let res = args.resolution.unwrap_or(environment.resolution);
            if !(res.is_finite() && res > 0.0) {
                bail!("--resolution must be a positive number of metres, got {res}");
            }
            let grid = environment.rasterise(res);
            let title = environment.name.clone();
            (
                format!("environment {env}"),
                title,
                grid,
                environment.regions,
                environment.objects,
            )
        } else {
            let map = args.map.as_ref().expect("clap requires --env or --map");
            let grid = load_map(map)?;
            let regions = match &args.regions {
                Some(r) => load_regions(r, &grid.geometry)?,
                None => Vec::new(),
            };
            let source = match &args.regions {
                Some(r) => format!("map {} with regions {}", map.display(), r.display()),
                None => format!("map {}", map.display()),
            };
            let title = map
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default();
            (source, title, grid, regions, Vec::new())
        };
    let graph = build_waypoint_graph(&grid, &regions, &params)?;
    let render = RenderOptions {
        max_side: args.image_size,
        title: format!("{title}: waypoint map"),
        edges: !args.no_edges,
    };
    let doc = write_bundle(&args.out, &source, &grid, &graph, &objects, &render)?;
    print_summary(&args.out, &doc);
    if graph.summary.components != 1 {
        bail!(
            "the waypoint graph is in {} pieces; see the summary above",
            graph.summary.components
        );
    }
    Ok(())
}

fn show(dir: &Path) -> Result<()> {
    let (_grid, doc) = read_bundle(dir)?;
    print_summary(dir, &doc);
    Ok(())
}

fn print_summary(dir: &Path, doc: &mllm_search_map::bundle::GraphDocument) {
    let s = &doc.summary;
    let g = &doc.map.geometry;
    let (w, h) = (
        g.width as f64 * g.resolution,
        g.height as f64 * g.resolution,
    );
    println!("waypoint map of {}", doc.source);
    println!(
        "  grid        {} x {} cells at {} m ({w:.1} m x {h:.1} m)",
        g.width, g.height, g.resolution
    );
    println!(
        "  space       free {:.0} m2, safe (D >= {} m) {:.0} m2, reachable {:.0} m2",
        s.free_area_m2, doc.params.sigma_min, s.safe_area_m2, s.reachable_area_m2
    );
    if s.pockets > 0 {
        println!(
            "  pockets     {} unreachable safe pockets ({:.1} m2) have no waypoints",
            s.pockets, s.pocket_area_m2
        );
    }
    let count = |src: WaypointSource| doc.waypoints.iter().filter(|w| w.source == src).count();
    println!(
        "  waypoints   {} (k-means {} of which {} snapped by eq. 4, region {}, bridge {})",
        doc.waypoints.len(),
        count(WaypointSource::Kmeans) + count(WaypointSource::Snapped),
        count(WaypointSource::Snapped),
        count(WaypointSource::Region),
        count(WaypointSource::Bridge)
    );
    if s.thinned > 0 {
        println!(
            "  thinned     {} waypoints closer than {} m to another",
            s.thinned, doc.params.min_spacing
        );
    }
    println!(
        "  edges       {} (<= {} m, line of sight); components {} before bridging, {} after ({} bridges)",
        doc.edges.len(),
        doc.params.sigma_max,
        s.components_before_bridging,
        s.components,
        s.bridges
    );
    if !doc.regions.is_empty() {
        println!("  regions     {}", doc.regions.len());
        for r in &doc.regions {
            let ids: Vec<String> = r.waypoints.iter().map(|i| i.to_string()).collect();
            println!(
                "    {:<28} {:>6.1} m2  waypoints {}",
                r.name,
                r.area_m2,
                if ids.is_empty() {
                    "none".into()
                } else {
                    ids.join(" ")
                }
            );
        }
    }
    if !s.unreachable_regions.is_empty() {
        println!(
            "  unreachable regions (no reachable free space): {}",
            s.unreachable_regions.join(", ")
        );
    }
    if !doc.objects.is_empty() {
        println!("  objects     {}", doc.objects.len());
    }
    println!("  build       {:.1} ms", s.build_ms);
    println!(
        "wrote {}/waypoint_map.png, graph.json, map.yaml, map.pgm",
        dir.display()
    );
}

/// Scenario files named directly or found (*.yaml, *.yml) in the folders given, sorted.
pub(crate) fn scenario_files(paths: &[PathBuf]) -> Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    for p in paths {
        if p.is_dir() {
            let mut found: Vec<PathBuf> = std::fs::read_dir(p)
                .with_context(|| format!("reading folder {}", p.display()))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|f| f.extension().is_some_and(|x| x == "yaml" || x == "yml"))
                .collect();
            found.sort();
            if found.is_empty() {
                bail!("{} holds no scenario files (*.yaml)", p.display());
            }
            out.extend(found);
        } else {
            out.push(p.clone());
        }
    }
    Ok(out)
}

fn validate(paths: &[PathBuf]) -> Result<()> {
    let files = scenario_files(paths)?;
    let mut bad = 0;
    let mut ids: std::collections::HashMap<String, PathBuf> = Default::default();
    for f in &files {
        match mllm_search_eval::scenario::load_scenario(f) {
            Ok(s) => {
                if let Some(prev) = ids.insert(s.scenario.id.clone(), f.clone()) {
                    bad += 1;
                    eprintln!(
                        "{}: field `id`: {:?} is already the id of {}; ids must be unique",
                        f.display(),
                        s.scenario.id,
                        prev.display()
                    );
                } else {
                    println!(
                        "ok  {}  ({}, {}, target in {} at {})",
                        f.display(),
                        s.env.name,
                        s.scenario.schedule_type.key(),
                        s.target_region_at_start().unwrap_or("?"),
                        s.scenario.start_time
                    );
                }
            }
            Err(e) => {
                bad += 1;
                eprintln!("{e}");
            }
        }
    }
    if bad > 0 {
        bail!("{bad} of {} scenario file(s) are invalid", files.len());
    }
    println!("{} scenario file(s) valid", files.len());
    Ok(())
}
