//! `mllm-search map survey`: the mapping tour through a built-in (or file) environment, and the
//! maps it makes: the occupancy grid from OG-SLAM (ROS map_server format), the semantic map
//! from S-SLAM (picture and JSON), the objects found, and the waypoint map built on the robot's
//! own map, ready for `search --map-dir`.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use mllm_search_map::bundle::write_bundle;
use mllm_search_map::floorplan::Environment;
use mllm_search_map::tmg::{TmgParams, build_waypoint_graph};
use mllm_search_map::wvpg::RenderOptions;
use mllm_search_mapping::survey::{Perception, SurveyConfig, survey};

/// Arguments of `map survey`.
#[derive(Args)]
pub struct SurveyArgs {
    /// Built-in environment (hospital, office) or an environment YAML file.
    #[arg(long)]
    pub env: String,
    /// Output folder.
    #[arg(long)]
    pub out: PathBuf,
    /// Seed of the sensor and odometry noise.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Camera look-arounds at every N-th waypoint of the tour.
    #[arg(long, default_value_t = 1)]
    pub look_every: usize,
    /// Build the semantic map at the true poses instead of SLAM's (a diagnostic).
    #[arg(long)]
    pub oracle_poses: bool,
    /// Open-vocabulary segmenter: `ground-truth` (the simulator's labels) or the base URL of a
    /// Grounded-SAM-style server (docs/segmentation.md).
    #[arg(long, default_value = "ground-truth")]
    pub segmenter: String,
    /// The OD-VLM that names the objects in each frame (default: the offline reasoner).
    #[command(flatten)]
    pub mllm: crate::mllm_cmd::MllmArgs,
}

/// `mllm-search map survey`.
pub fn run(args: SurveyArgs) -> Result<()> {
    let env = match Environment::builtin(&args.env) {
        Some(e) => e,
        None => Environment::load(std::path::Path::new(&args.env))?,
    };
    let cfg = SurveyConfig {
        seed: args.seed,
        look_every: args.look_every,
        oracle_poses: args.oracle_poses,
        ..SurveyConfig::default()
    };
    eprintln!(
        "surveying {} (lidar + depth camera tour; objects named by {}, segmented by {})...",
        env.name, args.mllm.mllm, args.segmenter
    );
    let detector = args.mllm.backend()?;
    let segmenter: Box<dyn mllm_search_mapping::segmentation::Segmenter> =
        match args.segmenter.as_str() {
            "ground-truth" => Box::new(mllm_search_mapping::segmentation::GroundTruthSegmenter),
            url => Box::new(
                mllm_search_mapping::segmentation::HttpSegmenter::new(
                    url,
                    std::time::Duration::from_secs(60),
                )
                .with_context(|| format!("--segmenter {url}"))?,
            ),
        };
    let perception = Perception {
        detector: detector.as_ref(),
        segmenter: segmenter.as_ref(),
        max_reasks: args.mllm.max_reasks,
    };
    let s = survey(&env, &cfg, &perception)?;
    let graph = build_waypoint_graph(&s.grid, &env.regions, &TmgParams::default())
        .context("building the waypoint map on the surveyed map")?;
    let source = format!("survey {}", env.name);
    write_bundle(
        &args.out,
        &source,
        &s.grid,
        &graph,
        &s.objects,
        &RenderOptions {
            title: format!("{} (surveyed)", env.name),
            ..RenderOptions::default()
        },
    )?;
    let write = |name: &str, bytes: &[u8]| -> Result<()> {
        let p = args.out.join(name);
        std::fs::write(&p, bytes).with_context(|| format!("writing {}", p.display()))
    };
    write("semantic_map.png", &s.semantic.render_png())?;
    write(
        "semantic_map.json",
        serde_json::to_string(&s.semantic.to_json())?.as_bytes(),
    )?;
    write(
        "objects.json",
        serde_json::to_string_pretty(&serde_json::json!({"objects": s.objects}))?.as_bytes(),
    )?;
    write(
        "survey.json",
        serde_json::to_string_pretty(&s.figures)?.as_bytes(),
    )?;
    let f = &s.figures;
    println!(
        "{}: {} scans, {} camera frames, {:.0} m driven in {:.1} s",
        env.name,
        f.scans,
        f.frames,
        f.driven_m,
        f.ms / 1000.0
    );
    println!(
        "occupancy map: free-space IoU {:.3} with the truth; pose error mean {:.3} m, max {:.3} m",
        f.free_iou, f.pose_error_mean_m, f.pose_error_max_m
    );
    let o = &f.objects;
    println!(
        "semantic map: {} objects ({} true ones in view); precision/recall within {} m of the object's visible part or group {:.2}/{:.2}, of its visible part {:.2}/{:.2}, of its centre {:.2}/{:.2}",
        o.instances,
        o.in_view,
        mllm_search_mapping::survey::MATCH_M,
        o.grouped.0,
        o.grouped.1,
        o.visible.0,
        o.visible.1,
        o.strict.0,
        o.strict.1
    );
    let l = &f.objects_loose;
    println!(
        "  within {} m: {:.2}/{:.2} (visible part or group), {:.2}/{:.2} (visible part), {:.2}/{:.2} (centre)",
        mllm_search_mapping::survey::MATCH_LOOSE_M,
        l.grouped.0,
        l.grouped.1,
        l.visible.0,
        l.visible.1,
        l.strict.0,
        l.strict.1
    );
    println!(
        "waypoint map on the surveyed map: {} waypoints, {} edges",
        graph.waypoints.len(),
        graph.edges.len()
    );
    println!(
        "wrote {}/map.yaml, map.pgm, graph.json, waypoint_map.png, semantic_map.png, semantic_map.json, objects.json, survey.json",
        args.out.display()
    );
    Ok(())
}
