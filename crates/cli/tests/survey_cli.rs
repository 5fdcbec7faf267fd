//! The mapping tour end to end through the binary: `map survey` on the built-in hospital builds
//! the occupancy map (OG-SLAM), the semantic map (OD-VLM + segmentation + S-SLAM) and the
//! waypoint map on them, with figures against the truth; then `search --map-dir` plans a whole
//! search on the robot's own maps.

use std::path::{Path, PathBuf};
use std::process::Command;

fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_mllm-search"));
    c.current_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("../.."));
    c
}

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("mllm-search-{name}-{}", std::process::id()));
    std::fs::remove_dir_all(&d).ok();
    d
}

#[test]
fn a_survey_builds_maps_good_enough_to_search_on() {
    let out = temp("survey");
    let o = bin()
        .args(["map", "survey", "--env", "hospital", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    eprintln!("{stdout}");
    for f in [
        "map.yaml",
        "map.pgm",
        "graph.json",
        "waypoint_map.png",
        "semantic_map.png",
        "semantic_map.json",
        "objects.json",
        "survey.json",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let fig: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("survey.json")).unwrap()).unwrap();
    let num = |v: &serde_json::Value| v.as_f64().unwrap();
    assert!(
        num(&fig["free_iou"]) >= 0.9,
        "free-space IoU {}",
        fig["free_iou"]
    );
    assert!(
        num(&fig["pose_error_mean_m"]) < 0.3,
        "{}",
        fig["pose_error_mean_m"]
    );
    // Objects: same label within 1 m (the scale of the localisation error) of the object's
    // visible part or of its group of touching same-label objects.
    let g = &fig["objects_loose"]["grouped"];
    assert!(
        num(&g[0]) >= 0.9 && num(&g[1]) >= 0.9,
        "precision/recall {g}"
    );
    assert!(
        fig["objects"]["instances"].as_u64().unwrap() > 80,
        "{}",
        fig["objects"]
    );
    assert_eq!(fig["detector"], "offline-reasoner/1");
    assert_eq!(fig["segmenter"], "ground-truth");
    // The surveyed map is a ROS map and its graph is a waypoint map like any other.
    let grid = mllm_search_map::ros::load_map(&out.join("map.yaml")).unwrap();
    assert!(grid.width() > 400 && grid.height() > 1000);
    let objects: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("objects.json")).unwrap()).unwrap();
    let labels: Vec<&str> = objects["objects"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|o| o["label"].as_str())
        .collect();
    for l in ["bed", "chair", "reception desk"] {
        assert!(labels.contains(&l), "no {l} among {labels:?}");
    }

    // A whole search planned on the robot's own maps.
    let run = temp("survey-search");
    let o = bin()
        .args([
            "search",
            "--scenario",
            "scenarios/hospital/shifted-02.yaml",
            "--map-dir",
        ])
        .arg(&out)
        .arg("--out")
        .arg(&run)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(stdout.contains("FOUND"), "{stdout}");
    let trace: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run.join("trace.json")).unwrap()).unwrap();
    let graph: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("graph.json")).unwrap()).unwrap();
    let n = graph["waypoints"].as_array().unwrap().len() as u64;
    let first = trace["trace"]["decisions"]
        .as_array()
        .unwrap()
        .iter()
        .find(|d| d["kind"] == "region")
        .expect("a region decision");
    let w = first["waypoint"].as_u64().unwrap();
    assert!(w >= 1 && w <= n, "waypoint {w} of the surveyed graph's {n}");
    std::fs::remove_dir_all(&out).ok();
    std::fs::remove_dir_all(&run).ok();
}
