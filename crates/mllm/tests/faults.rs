//! The OpenAI-compatible client and the checked-answer loop against a scripted loopback
//! server: retries, format step-down, re-asks, timeouts, dropped connections, record/replay.

mod common;

use std::time::{Duration, Instant};

use common::{Reply, completion, serve};
use mllm_search_mllm::ask::ask;
use mllm_search_mllm::openai::{OpenAiClient, OpenAiConfig, ResponseFormat};
use mllm_search_mllm::record::{Recorder, Replay};
use mllm_search_mllm::{Mllm, MllmError, MllmRequest, PngImage};
use serde_json::{Value, json};

fn client(url: &str, max_retries: u32, timeout_s: f64) -> OpenAiClient {
    OpenAiClient::new(OpenAiConfig {
        base_url: url.into(),
        model: "test-model".into(),
        timeout_s,
        max_retries,
        backoff_s: 0.01,
        backoff_cap_s: 0.05,
        ..OpenAiConfig::default()
    })
    .unwrap()
}

fn region_request() -> MllmRequest {
    let mut r = MllmRequest::new("region_scores", "You are a robot.", "Score the regions.");
    r.schema = Some(json!({
        "type": "object", "required": ["regions"],
        "properties": {"regions": {"type": "array", "items": {"type": "object", "required": ["region", "likelihood"],
            "properties": {"region": {"type": "string"}, "likelihood": {"type": "number", "minimum": 0, "maximum": 10}}}}}
    }));
    r
}

fn known_regions(v: &Value) -> Result<(), String> {
    for r in v["regions"].as_array().into_iter().flatten() {
        let name = r["region"].as_str().unwrap_or("");
        if !["Main Lobby", "ICU"].contains(&name) {
            return Err(format!(
                "region {name:?} does not exist; the regions are \"Main Lobby\", \"ICU\""
            ));
        }
    }
    Ok(())
}

const GOOD: &str = r#"{"regions": [{"region": "ICU", "likelihood": 8}]}"#;

#[test]
fn rate_limited_then_ok_honours_retry_after() {
    let s = serve(
        vec![
            Reply::Http(
                429,
                vec![("Retry-After", "0".into())],
                "{\"error\": \"slow down\"}".into(),
            ),
            completion(GOOD),
        ],
        4,
    );
    let c = client(&s.url, 3, 5.0);
    let a = ask(&c, &region_request(), &known_regions, 3).unwrap();
    assert_eq!(a.json["regions"][0]["region"], "ICU");
    assert_eq!(a.reasks, 0);
    assert_eq!(s.requests.lock().unwrap().len(), 2);
}

#[test]
fn server_errors_are_retried_a_bounded_number_of_times() {
    let s = serve(vec![Reply::Http(503, vec![], "busy".into())], 10);
    let c = client(&s.url, 2, 5.0);
    let e = c.complete(&region_request()).unwrap_err();
    assert!(matches!(e, MllmError::Http { status: 503, .. }), "{e}");
    assert_eq!(s.requests.lock().unwrap().len(), 3);
}

#[test]
fn client_errors_are_not_retried() {
    let s = serve(
        vec![Reply::Http(401, vec![], "{\"error\": \"bad key\"}".into())],
        5,
    );
    let c = client(&s.url, 3, 5.0);
    let e = c.complete(&region_request()).unwrap_err();
    assert!(matches!(e, MllmError::Http { status: 401, .. }), "{e}");
    assert_eq!(s.requests.lock().unwrap().len(), 1);
}

#[test]
fn malformed_json_is_re_asked_with_the_error() {
    let s = serve(
        vec![
            completion("Sure, {regions: oops"),
            completion(&format!("```json\n{GOOD}\n```")),
        ],
        4,
    );
    let c = client(&s.url, 0, 5.0);
    let a = ask(&c, &region_request(), &known_regions, 3).unwrap();
    assert_eq!(a.reasks, 1);
    assert_eq!(a.attempts.len(), 2);
    assert!(
        a.attempts[0]
            .error
            .as_ref()
            .unwrap()
            .contains("no valid JSON")
    );
    let second = s.requests.lock().unwrap()[1].clone();
    assert!(
        second.contains("could not be used"),
        "the re-ask must carry the error"
    );
    assert_eq!(a.usage.prompt_tokens, 200);
}

#[test]
fn a_region_that_does_not_exist_is_re_asked() {
    let bad = r#"{"regions": [{"region": "Cafeteria", "likelihood": 9}]}"#;
    let s = serve(vec![completion(bad), completion(GOOD)], 4);
    let c = client(&s.url, 0, 5.0);
    let a = ask(&c, &region_request(), &known_regions, 3).unwrap();
    assert_eq!(a.reasks, 1);
    assert!(s.requests.lock().unwrap()[1].contains("Cafeteria"));
}

#[test]
fn re_asks_are_bounded() {
    let bad = r#"{"regions": [{"region": "ICU", "likelihood": 42}]}"#;
    let s = serve(vec![completion(bad)], 10);
    let c = client(&s.url, 0, 5.0);
    let e = ask(&c, &region_request(), &known_regions, 2).unwrap_err();
    match e {
        MllmError::InvalidAnswer {
            attempts,
            last_error,
            ..
        } => {
            assert_eq!(attempts, 3);
            assert!(last_error.contains("maximum"), "{last_error}");
        }
        other => panic!("unexpected {other}"),
    }
    assert_eq!(s.requests.lock().unwrap().len(), 3);
}

#[test]
fn a_hang_past_the_timeout_fails_in_bounded_time() {
    let s = serve(vec![Reply::Hang(Duration::from_secs(3))], 4);
    let c = client(&s.url, 1, 0.3);
    let t0 = Instant::now();
    let e = c.complete(&region_request()).unwrap_err();
    assert!(matches!(e, MllmError::Timeout { attempts: 2, .. }), "{e}");
    assert!(
        t0.elapsed() < Duration::from_secs(3),
        "took {:?}",
        t0.elapsed()
    );
}

#[test]
fn a_dropped_connection_is_retried() {
    let s = serve(vec![Reply::Drop, completion(GOOD)], 4);
    let c = client(&s.url, 2, 5.0);
    let r = c.complete(&region_request()).unwrap();
    assert!(r.text.contains("ICU"));
    let s = serve(vec![Reply::Drop], 10);
    let c = client(&s.url, 1, 5.0);
    let e = c.complete(&region_request()).unwrap_err();
    assert!(
        matches!(e, MllmError::Connection { attempts: 2, .. }),
        "{e}"
    );
}

#[test]
fn nothing_listening_is_a_connection_error() {
    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port();
    let c = client(&format!("http://127.0.0.1:{port}/v1"), 1, 2.0);
    let e = c.complete(&region_request()).unwrap_err();
    assert!(matches!(e, MllmError::Connection { .. }), "{e}");
}

#[test]
fn json_schema_refused_steps_down_to_json_object() {
    // llama.cpp's server answers OpenAI's json_schema format with HTTP 500.
    let refuse = Reply::Http(
        500,
        vec![],
        "{\"error\": {\"message\": \"Unrecognized response_format type json_schema\"}}".into(),
    );
    let s = serve(vec![refuse, completion(GOOD), completion(GOOD)], 5);
    let c = client(&s.url, 0, 5.0);
    assert_eq!(c.current_format(), ResponseFormat::Auto);
    ask(&c, &region_request(), &known_regions, 0).unwrap();
    assert_eq!(c.current_format(), ResponseFormat::JsonObject);
    ask(&c, &region_request(), &known_regions, 0).unwrap();
    let reqs = s.requests.lock().unwrap();
    assert!(reqs[0].contains("\"json_schema\""));
    assert!(reqs[1].contains("\"json_object\"") && reqs[1].contains("\"schema\""));
    assert!(
        reqs[2].contains("\"json_object\""),
        "the working format is remembered"
    );
}

#[test]
fn images_go_as_data_urls_and_the_key_as_a_header_only() {
    let s = serve(vec![completion(GOOD)], 2);
    // SAFETY: tests in this file do not read this variable concurrently.
    unsafe { std::env::set_var("MLLM_SEARCH_TEST_KEY", "sk-secret-123") };
    let c = OpenAiClient::new(OpenAiConfig {
        base_url: s.url.clone(),
        model: "gpt-4o".into(),
        api_key_env: Some("MLLM_SEARCH_TEST_KEY".into()),
        ..OpenAiConfig::default()
    })
    .unwrap();
    assert!(c.takes_images());
    let dir = std::env::temp_dir().join(format!("mllm-faults-key-{}", std::process::id()));
    let rec = Recorder::new(c, &dir.join("t.jsonl")).unwrap();
    let mut req = region_request();
    req.images.push(PngImage {
        label: "waypoint map".into(),
        bytes: vec![0x89, b'P', b'N', b'G'],
    });
    rec.complete(&req).unwrap();
    let raw = s.requests.lock().unwrap()[0].clone();
    assert!(
        raw.to_lowercase()
            .contains("authorization: bearer sk-secret-123")
    );
    assert!(raw.contains("data:image/png;base64,iVBORw"));
    let transcript = std::fs::read_to_string(dir.join("t.jsonl")).unwrap();
    assert!(
        !transcript.contains("sk-secret-123"),
        "the key must never be written"
    );
    assert!(transcript.contains("sha256"), "images are recorded by hash");
    assert!(
        !transcript.contains("iVBORw"),
        "image bytes are not recorded"
    );
}

#[test]
fn recorded_runs_replay_exactly_and_unknown_requests_fail() {
    let s = serve(
        vec![
            completion(GOOD),
            completion(r#"{"regions": [{"region": "Main Lobby", "likelihood": 2}]}"#),
        ],
        3,
    );
    let dir = std::env::temp_dir().join(format!("mllm-faults-replay-{}", std::process::id()));
    std::fs::remove_dir_all(&dir).ok();
    let rec = Recorder::new(client(&s.url, 0, 5.0), &dir.join("episode-1.jsonl")).unwrap();
    let a = ask(&rec, &region_request(), &known_regions, 0).unwrap();
    let mut other = region_request();
    other.user = "Score the regions again.".into();
    let b = ask(&rec, &other, &known_regions, 0).unwrap();
    let replay = Replay::open(&dir).unwrap();
    assert_eq!(replay.len(), 2);
    assert!(replay.name().starts_with("replay:"));
    assert_eq!(
        ask(&replay, &region_request(), &known_regions, 0)
            .unwrap()
            .json,
        a.json
    );
    assert_eq!(
        ask(&replay, &other, &known_regions, 0).unwrap().json,
        b.json
    );
    let mut unseen = region_request();
    unseen.user = "Something new".into();
    let e = replay.complete(&unseen).unwrap_err();
    assert!(matches!(e, MllmError::NotRecorded { .. }), "{e}");
    assert!(e.to_string().contains("region_scores"));
}

#[test]
fn a_missing_key_variable_is_a_config_error() {
    let e = OpenAiClient::new(OpenAiConfig {
        api_key_env: Some("MLLM_SEARCH_SURELY_UNSET_VAR".into()),
        ..OpenAiConfig::default()
    })
    .err()
    .unwrap();
    assert!(e.to_string().contains("MLLM_SEARCH_SURELY_UNSET_VAR"));
}

#[test]
fn embeddings_endpoint_feeds_a_dense_index() {
    use mllm_search_mllm::rag::{Index, OpenAiEmbedder, RagConfig};
    // Two chunks and then the query: the query's vector is closest to the second chunk.
    let chunks = json!({"data": [{"index": 0, "embedding": [1.0, 0.0]}, {"index": 1, "embedding": [0.0, 1.0]}]});
    let query = json!({"data": [{"index": 0, "embedding": [0.1, 0.9]}]});
    let s = serve(
        vec![
            Reply::Http(200, vec![], chunks.to_string()),
            Reply::Http(200, vec![], query.to_string()),
        ],
        3,
    );
    let e = OpenAiEmbedder::new(&s.url, "text-embedding-3-small", None, 5.0).unwrap();
    let idx = Index::dense(vec!["a".into(), "b".into()], &e).unwrap();
    let r = idx
        .retrieve(
            "q",
            &RagConfig {
                top_k: 1,
                threshold: 0.0,
                ..RagConfig::default()
            },
            Some(&e),
        )
        .unwrap();
    assert_eq!(r[0].index, 1);
    assert!(s.requests.lock().unwrap()[0].contains("/v1/embeddings"));
    let bad = serve(vec![Reply::Http(404, vec![], "no such model".into())], 1);
    let e = OpenAiEmbedder::new(&bad.url, "nope", None, 5.0).unwrap();
    assert!(matches!(
        Index::dense(vec!["a".into()], &e),
        Err(MllmError::Http { status: 404, .. })
    ));
}

#[test]
fn config_files_parse_with_defaults() {
    let cfg: OpenAiConfig = serde_json::from_value(json!({"base_url": "http://127.0.0.1:1/v1", "model": "m", "response_format": "json_object"})).unwrap();
    assert_eq!(cfg.response_format, ResponseFormat::JsonObject);
    assert_eq!(cfg.max_retries, OpenAiConfig::default().max_retries);
    assert!(
        serde_json::from_value::<OpenAiConfig>(json!({"base_ur": "x"})).is_err(),
        "unknown keys are errors"
    );
}
