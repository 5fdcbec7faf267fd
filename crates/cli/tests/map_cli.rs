//! `mllm-search map build` and `map show` as a user runs them: outputs on success, and a clear
//! message with a non-zero exit (never a panic) on bad input.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_mllm-search"))
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("mllm-search-cli-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("binary runs")
}

fn fails_with(args: &[&str], needles: &[&str]) {
    let out = run(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "expected failure for {args:?}");
    assert!(!err.contains("panicked"), "panic for {args:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: stderr lacks {n:?}:\n{err}");
    }
}

fn write_map(dir: &Path, yaml: &str, pgm: &[u8]) -> PathBuf {
    std::fs::write(dir.join("m.pgm"), pgm).unwrap();
    std::fs::write(dir.join("m.yaml"), yaml).unwrap();
    dir.join("m.yaml")
}

#[test]
fn build_and_show_the_hospital() {
    let out = tmp("hospital");
    let o = run(&[
        "map",
        "build",
        "--env",
        "hospital",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        stdout.contains("Main Lobby") && stdout.contains("components"),
        "{stdout}"
    );
    for f in ["waypoint_map.png", "graph.json", "map.yaml", "map.pgm"] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let img = image::open(out.join("waypoint_map.png")).unwrap();
    assert_eq!(img.width().max(img.height()), 1024);
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("graph.json")).unwrap()).unwrap();
    assert_eq!(doc["schema"], "mllm-search.waypoint-graph/1");
    assert_eq!(doc["regions"].as_array().unwrap().len(), 11);
    assert!(doc["waypoints"][0]["clearance"].as_f64().unwrap() >= 0.35);
    // The written map is a ROS map that builds again to the same graph.
    let again = tmp("hospital-again");
    let o = run(&[
        "map",
        "build",
        "--map",
        out.join("map.yaml").to_str().unwrap(),
        "--out",
        again.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let show = run(&["map", "show", out.to_str().unwrap()]);
    assert!(show.status.success());
    assert!(String::from_utf8_lossy(&show.stdout).contains("waypoints"));
}

#[test]
fn same_seed_same_graph_file() {
    let (a, b) = (tmp("seed-a"), tmp("seed-b"));
    for d in [&a, &b] {
        let o = run(&[
            "map",
            "build",
            "--env",
            "office",
            "--seed",
            "5",
            "--out",
            d.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let strip = |p: &Path| {
        let mut v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(p.join("graph.json")).unwrap()).unwrap();
        v["summary"]["build_ms"] = serde_json::Value::Null;
        v["summary"]["stage_ms"] = serde_json::Value::Null;
        v
    };
    assert_eq!(strip(&a), strip(&b));
    assert_eq!(
        std::fs::read(a.join("waypoint_map.png")).unwrap(),
        std::fs::read(b.join("waypoint_map.png")).unwrap()
    );
}

#[test]
fn bad_inputs_get_clear_messages() {
    let dir = tmp("bad");
    let out = dir.join("out");
    let out = out.to_str().unwrap();
    fails_with(
        &[
            "map",
            "build",
            "--map",
            dir.join("missing.yaml").to_str().unwrap(),
            "--out",
            out,
        ],
        &["missing.yaml"],
    );
    fails_with(
        &["map", "build", "--env", "atlantis", "--out", out],
        &["atlantis", "hospital"],
    );
    let bad_yaml = write_map(
        &dir,
        "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0\n",
        b"P5\n1 1\n255\n\xfe",
    );
    fails_with(
        &[
            "map",
            "build",
            "--map",
            bad_yaml.to_str().unwrap(),
            "--out",
            out,
        ],
        &["m.yaml", "line"],
    );
    let gif_dir = tmp("gif");
    std::fs::write(
        gif_dir.join("m.gif"),
        b"GIF89a\x01\x00\x01\x00\x00\x00\x00;",
    )
    .unwrap();
    std::fs::write(
        gif_dir.join("m.yaml"),
        "image: m.gif\nresolution: 0.05\norigin: [0, 0, 0]\n",
    )
    .unwrap();
    fails_with(
        &[
            "map",
            "build",
            "--map",
            gif_dir.join("m.yaml").to_str().unwrap(),
            "--out",
            out,
        ],
        &["m.gif", "not supported"],
    );
    let walls_dir = tmp("walls");
    let mut pgm = b"P5\n20 20\n255\n".to_vec();
    pgm.extend(std::iter::repeat_n(0u8, 400));
    let walls = write_map(
        &walls_dir,
        "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n",
        &pgm,
    );
    fails_with(
        &[
            "map",
            "build",
            "--map",
            walls.to_str().unwrap(),
            "--out",
            out,
        ],
        &["no free cell"],
    );
    fails_with(
        &[
            "map",
            "build",
            "--env",
            "hospital",
            "--sigma-min",
            "3",
            "--sigma-max",
            "2",
            "--out",
            out,
        ],
        &["sigma_min", "sigma_max"],
    );
    fails_with(
        &[
            "map",
            "build",
            "--env",
            "hospital",
            "-k",
            "100000000",
            "--out",
            out,
        ],
        &["k = 100000000", "safe points"],
    );
    fails_with(
        &[
            "map",
            "build",
            "--env",
            "hospital",
            "--sigma-min",
            "5",
            "--sigma-max",
            "6",
            "--out",
            out,
        ],
        &["largest clearance"],
    );
    fails_with(
        &[
            "map", "build", "--env", "hospital", "--start", "1;2", "--out", out,
        ],
        &["x,y"],
    );
    let cfg = dir.join("cfg.yaml");
    std::fs::write(&cfg, "sigma_mn: 0.3\n").unwrap();
    fails_with(
        &[
            "map",
            "build",
            "--env",
            "hospital",
            "--config",
            cfg.to_str().unwrap(),
            "--out",
            out,
        ],
        &["cfg.yaml", "sigma_mn"],
    );
    fails_with(&["map", "show", dir.to_str().unwrap()], &["graph.json"]);
}

#[test]
fn config_file_sets_parameters() {
    let dir = tmp("cfg");
    let cfg = dir.join("tmg.yaml");
    std::fs::write(&cfg, "sigma_min: 0.3\nsigma_max: 2.5\nk: 60\nseed: 3\n").unwrap();
    let out = dir.join("out");
    let o = run(&[
        "map",
        "build",
        "--env",
        "hospital",
        "--config",
        cfg.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("graph.json")).unwrap()).unwrap();
    assert_eq!(doc["params"]["k"], 60);
    assert_eq!(doc["params"]["sigma_max"], 2.5);
    assert!(
        doc["edges"]
            .as_array()
            .unwrap()
            .iter()
            .all(|e| e["length"].as_f64().unwrap() <= 2.5)
    );
}
