//! `mllm-search mllm check` as a user runs it: offline by default, recorded and replayed
//! exactly, and clear errors for bad endpoints.

use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_mllm-search"))
        .args(args)
        .env_remove("OPENAI_API_KEY")
        .output()
        .expect("binary runs")
}

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!(
        "mllm-search-mllm-cli-{}-{name}",
        std::process::id()
    ));
    std::fs::remove_dir_all(&d).ok();
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn offline_check_records_and_replays_exactly() {
    let dir = tmp("replay");
    let t = dir.join("check.jsonl");
    let a = run(&["mllm", "check", "--transcript", t.to_str().unwrap()]);
    assert!(a.status.success(), "{}", String::from_utf8_lossy(&a.stderr));
    let out = String::from_utf8_lossy(&a.stdout).to_string();
    assert!(out.contains("offline-reasoner/1"), "{out}");
    assert!(out.contains("next region Operating Room"), "{out}");
    let b = run(&["mllm", "check", "--replay", dir.to_str().unwrap()]);
    assert!(b.status.success(), "{}", String::from_utf8_lossy(&b.stderr));
    let replayed = String::from_utf8_lossy(&b.stdout).to_string();
    assert!(replayed.contains("replay:offline-reasoner/1"), "{replayed}");
    let table = |s: &str| {
        s.lines()
            .skip_while(|l| !l.starts_with("region"))
            .take(13)
            .collect::<Vec<_>>()
            .join("\n")
    };
    assert_eq!(table(&out), table(&replayed));
}

#[test]
fn bad_backends_get_clear_messages() {
    let o = run(&["mllm", "check", "--mllm", "gpt4"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("openai:MODEL"));
    let o = run(&["mllm", "check", "--mllm", "openai:gpt-4o"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && err.contains("OPENAI_API_KEY"),
        "{err}"
    );
    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port();
    let url = format!("http://127.0.0.1:{port}/v1");
    let o = run(&[
        "mllm",
        "check",
        "--mllm-url",
        &url,
        "--model",
        "x",
        "--timeout",
        "2",
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && err.contains("cannot reach") && !err.contains("panicked"),
        "{err}"
    );
    let empty = tmp("empty");
    let o = run(&["mllm", "check", "--replay", empty.to_str().unwrap()]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("no .jsonl"));
}
