//! `mllm-search methods`, `validate`, `schema scenario` and `search` as a user runs them: the
//! ten methods listed, the 80 scenarios valid and broken ones named, the schema printed, and one
//! offline episode per method with its trace, picture and transcript written.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use serde_json::Value;

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

const METHODS: [&str; 10] = [
    "mllm-search",
    "single-stage",
    "no-likelihood",
    "no-proximity",
    "no-recency",
    "no-scores",
    "no-scot",
    "mdp",
    "hmm",
    "random-walk",
];

/// The binary, run from the workspace root (so scenario paths are as in the docs), offline.
fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_mllm-search"))
        .args(args)
        .current_dir(ROOT)
        .env_remove("OPENAI_API_KEY")
        .env_remove("RUST_LOG")
        .output()
        .expect("binary runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn ok(args: &[&str]) -> String {
    let o = run(args);
    assert!(
        o.status.success(),
        "{args:?} failed ({}):\n{}",
        o.status,
        stderr(&o)
    );
    stdout(&o)
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "mllm-search-search-cli-{}-{name}",
        std::process::id()
    ));
    std::fs::remove_dir_all(&d).ok();
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn methods_lists_all_ten() {
    let out = ok(&["methods"]);
    let names: Vec<&str> = out
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    assert_eq!(names, METHODS, "{out}");
    for l in out.lines() {
        // Each name has a one-line summary after it.
        assert!(l.split_whitespace().count() > 2, "no summary in {l:?}");
    }
}

#[test]
fn validate_accepts_the_80_scenarios() {
    let out = ok(&["validate", "scenarios/hospital", "scenarios/office"]);
    assert!(out.contains("80 scenario file(s) valid"), "{out}");
    assert_eq!(
        out.lines().filter(|l| l.starts_with("ok  ")).count(),
        80,
        "{out}"
    );
    assert!(
        out.contains(
            "scenarios/hospital/shifted-01.yaml  (hospital, shifted, target in icu at 10:10)"
        ),
        "{out}"
    );
}

#[test]
fn validate_names_a_broken_file_and_its_field() {
    let dir = tmp("validate");
    let good = std::fs::read_to_string(Path::new(ROOT).join("scenarios/hospital/shifted-01.yaml"))
        .unwrap();
    let bad = good.replacen(
        "{region: icu, from: \"09:55\"",
        "{region: icu2, from: \"09:55\"",
        1,
    );
    assert_ne!(bad, good);
    let file = dir.join("broken-region.yaml");
    std::fs::write(&file, &bad).unwrap();
    let o = run(&["validate", dir.to_str().unwrap()]);
    let err = stderr(&o);
    assert!(
        !o.status.success(),
        "a broken scenario validated:\n{}",
        stdout(&o)
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(!err.contains("panicked"), "{err}");
    for needle in [
        "broken-region.yaml:17: field `target.itinerary[1].region`",
        "\"icu2\" is not a region of hospital",
        "1 of 1 scenario file(s) are invalid",
    ] {
        assert!(err.contains(needle), "stderr lacks {needle:?}:\n{err}");
    }
    // Two good copies with one id: the second is named as a duplicate.
    let dup = tmp("validate-dup");
    std::fs::write(dup.join("a.yaml"), &good).unwrap();
    std::fs::write(dup.join("b.yaml"), &good).unwrap();
    let o = run(&["validate", dup.to_str().unwrap()]);
    let err = stderr(&o);
    assert!(!o.status.success());
    assert!(
        err.contains("b.yaml: field `id`: \"hospital-shifted-01\" is already the id of"),
        "{err}"
    );
    // A folder without scenario files is an error, not "0 valid".
    let empty = tmp("validate-empty");
    let o = run(&["validate", empty.to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("holds no scenario files"),
        "{}",
        stderr(&o)
    );
    for d in [dir, dup, empty] {
        std::fs::remove_dir_all(d).ok();
    }
}

#[test]
fn schema_scenario_prints_the_json_schema() {
    let out = ok(&["schema", "scenario"]);
    let v: Value = serde_json::from_str(&out).expect("the schema is JSON");
    let props = v["properties"].as_object().expect("properties");
    for key in [
        "target",
        "query",
        "schedule_type",
        "start_time",
        "robot_start",
    ] {
        assert!(props.contains_key(key), "no {key:?} in {props:?}");
    }
    let file: Value = serde_json::from_str(
        &std::fs::read_to_string(Path::new(ROOT).join("schemas/scenario.schema.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(
        v, file,
        "the printed schema is schemas/scenario.schema.json"
    );
}

/// Runs `search` for one method and checks stdout, trace.json, episode.png, transcript.jsonl.
fn search_writes_everything(method: &str) {
    let out = tmp(&format!("search-{method}"));
    let o = ok(&[
        "search",
        "--scenario",
        "scenarios/hospital/shifted-01.yaml",
        "--method",
        method,
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        o.starts_with(&format!(
            "hospital-shifted-01 with {method} (offline-reasoner/1), seed 0"
        )),
        "{o}"
    );
    assert!(
        o.lines()
            .any(|l| l.starts_with("FOUND: ") || l.starts_with("NOT FOUND: ")),
        "{o}"
    );
    assert!(o.contains("picture: ") && o.contains("episode.png"), "{o}");
    assert!(o.contains("trace: ") && o.contains("transcript: "), "{o}");

    let trace: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("trace.json")).unwrap()).unwrap();
    let record = &trace["record"];
    assert_eq!(record["method"], method);
    assert_eq!(record["scenario"], "hospital-shifted-01");
    assert_eq!(record["model"], "offline-reasoner/1");
    let found = record["result"]["success"]
        .as_bool()
        .expect("result.success");
    assert_eq!(o.contains("\nFOUND: "), found, "{o}");
    let decisions = trace["trace"]["decisions"].as_array().expect("decisions");
    assert!(!decisions.is_empty(), "no decisions for {method}");
    assert!(
        !trace["trace"]["robot_path"].as_array().unwrap().is_empty(),
        "no robot path"
    );
    if method == "mllm-search" {
        let region = decisions
            .iter()
            .find(|d| d["kind"] == "region")
            .expect("a region decision");
        let scores = region["scores"].as_object().expect("scores per region");
        assert!(scores.len() >= 10, "{scores:?}");
        assert!(
            scores
                .values()
                .all(|s| s["reason"].as_str().is_some_and(|r| !r.is_empty())),
            "a score without a reason: {scores:?}"
        );
        assert!(scores.contains_key(region["chosen"].as_str().unwrap()));
    }

    let png = std::fs::read(out.join("episode.png")).unwrap();
    assert!(
        png.starts_with(b"\x89PNG\r\n\x1a\n"),
        "episode.png is not a PNG"
    );
    let img = image::load_from_memory(&png).expect("episode.png decodes");
    assert!(img.width() > 100 && img.height() > 100);

    let transcript = std::fs::read_to_string(out.join("transcript.jsonl")).unwrap();
    let lines: Vec<&str> = transcript.lines().collect();
    assert!(
        lines.iter().all(|l| !l.trim().is_empty()),
        "empty transcript line"
    );
    for l in &lines {
        let v: Value = serde_json::from_str(l).expect("a transcript line is JSON");
        assert_eq!(v["backend"], "offline-reasoner/1");
    }
    // One line per model call (every method verifies with the model; random-walk only that).
    assert_eq!(
        lines.len() as u64,
        record["calls"].as_u64().unwrap(),
        "transcript lines vs record.calls"
    );
    if method != "random-walk" {
        assert!(!lines.is_empty(), "{method} never asked the model");
    }
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn search_mllm_search() {
    search_writes_everything("mllm-search");
}

#[test]
fn search_single_stage() {
    search_writes_everything("single-stage");
}

#[test]
fn search_no_scores() {
    search_writes_everything("no-scores");
}

#[test]
fn search_hmm() {
    search_writes_everything("hmm");
}

#[test]
fn search_mdp() {
    search_writes_everything("mdp");
}

#[test]
fn search_random_walk() {
    search_writes_everything("random-walk");
}

#[test]
fn a_second_search_replaces_the_transcript_and_repeats_the_episode() {
    let out = tmp("search-twice");
    let args = [
        "search",
        "--scenario",
        "scenarios/hospital/shifted-01.yaml",
        "--out",
        out.to_str().unwrap(),
    ];
    let first = ok(&args);
    let t1 = std::fs::read_to_string(out.join("trace.json")).unwrap();
    let n1 = std::fs::read_to_string(out.join("transcript.jsonl"))
        .unwrap()
        .lines()
        .count();
    let second = ok(&args);
    let t2 = std::fs::read_to_string(out.join("trace.json")).unwrap();
    let n2 = std::fs::read_to_string(out.join("transcript.jsonl"))
        .unwrap()
        .lines()
        .count();
    assert!(n1 > 0);
    assert_eq!(n1, n2, "the transcript was appended to, not replaced");
    assert_eq!(first, second);
    assert_eq!(t1, t2, "same scenario, method and seed: same trace");
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn an_unknown_method_lists_the_methods() {
    let out = tmp("search-nonsense");
    let o = run(&[
        "search",
        "--scenario",
        "scenarios/hospital/shifted-01.yaml",
        "--method",
        "nonsense",
        "--out",
        out.to_str().unwrap(),
    ]);
    let err = stderr(&o);
    assert!(!o.status.success());
    assert!(!err.contains("panicked"), "{err}");
    assert!(err.contains("unknown method \"nonsense\""), "{err}");
    for m in METHODS {
        assert!(err.contains(m), "stderr lacks {m}:\n{err}");
    }
    assert!(
        !out.join("trace.json").exists(),
        "nothing is written for a bad method"
    );
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn a_missing_scenario_is_a_clear_error() {
    let o = run(&["search", "--scenario", "scenarios/hospital/nope.yaml"]);
    let err = stderr(&o);
    assert!(!o.status.success());
    assert!(!err.contains("panicked"), "{err}");
    assert!(err.contains("nope.yaml"), "{err}");
}
