//! Open segmentation and the OD-VLM: the ground-truth segmenter on a synthetic label image, the
//! HTTP segmenter against a scripted loopback server (good answers, wrong sizes, non-JSON,
//! HTTP errors), the RLE convention, painting masks into a label image, and object detection
//! through the offline reasoner and a scripted model that needs a re-ask.

use std::io::{Read, Write};
use std::net::TcpListener;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use base64::Engine;
use image::{Rgb, RgbImage};
use mllm_search_mapping::od_vlm::{
    check_detection, detect_objects, detect_request, parse_detection,
};
use mllm_search_mapping::scene::NONE;
use mllm_search_mapping::segmentation::{
    GroundTruthSegmenter, GroundTruthView, HttpSegmenter, Mask, SegmentationError, Segmenter,
    labels_from_masks, rle_decode,
};
use mllm_search_mllm::offline::OfflineReasoner;
use mllm_search_mllm::task::DETECT_OBJECTS;
use mllm_search_mllm::{Mllm, MllmError, MllmRequest, MllmResponse, Usage};
use serde_json::{Value, json};

// ---------------------------------------------------------------- scripted loopback server

/// A running scripted server: each connection gets the next (status, body) of the script, the
/// last one repeating; raw requests are kept.
struct TestServer {
    url: String,
    requests: Arc<Mutex<Vec<String>>>,
}

fn serve(script: Vec<(u16, String)>, max_connections: usize) -> TestServer {
    let listener = TcpListener::bind("127.0.0.1:0").expect("bind loopback");
    let url = format!("http://{}", listener.local_addr().unwrap());
    let requests = Arc::new(Mutex::new(Vec::new()));
    let seen = requests.clone();
    std::thread::spawn(move || {
        for (i, stream) in listener.incoming().take(max_connections).enumerate() {
            let Ok(mut stream) = stream else { continue };
            stream.set_read_timeout(Some(Duration::from_secs(5))).ok();
            let raw = read_request(&mut stream);
            seen.lock().unwrap().push(raw);
            let (status, body) = script.get(i).or(script.last()).cloned().expect("script");
            let head = format!(
                "HTTP/1.1 {status} X\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
                body.len()
            );
            stream.write_all(head.as_bytes()).ok();
            stream.write_all(body.as_bytes()).ok();
        }
    });
    TestServer { url, requests }
}

fn read_request(stream: &mut std::net::TcpStream) -> String {
    let mut buf = Vec::new();
    let mut chunk = [0u8; 4096];
    loop {
        let n = stream.read(&mut chunk).unwrap_or(0);
        if n == 0 {
            break;
        }
        buf.extend_from_slice(&chunk[..n]);
        if let Some(end) = buf.windows(4).position(|w| w == b"\r\n\r\n") {
            let head = String::from_utf8_lossy(&buf[..end]).to_lowercase();
            let len = head
                .lines()
                .find_map(|l| {
                    l.strip_prefix("content-length:")
                        .map(|v| v.trim().parse::<usize>().unwrap_or(0))
                })
                .unwrap_or(0);
            while buf.len() < end + 4 + len {
                let n = stream.read(&mut chunk).unwrap_or(0);
                if n == 0 {
                    break;
                }
                buf.extend_from_slice(&chunk[..n]);
            }
            break;
        }
    }
    String::from_utf8_lossy(&buf).into_owned()
}

fn request_json(raw: &str) -> Value {
    let body = &raw[raw.find("\r\n\r\n").expect("head") + 4..];
    serde_json::from_str(body).expect("request body is JSON")
}

// ---------------------------------------------------------------- fixtures

/// The test's own RLE encoder: row-major pixels to COCO's column-major run lengths, starting
/// with a (possibly empty) run of zeros.
fn rle_encode(pixels: &[bool], width: u32, height: u32) -> Vec<u64> {
    let mut counts = Vec::new();
    let mut current = false;
    let mut run = 0u64;
    for x in 0..width {
        for y in 0..height {
            let p = pixels[(y * width + x) as usize];
            if p != current {
                counts.push(run);
                run = 0;
                current = p;
            }
            run += 1;
        }
    }
    counts.push(run);
    counts
}

const W: u32 = 5;
const H: u32 = 4;

fn names() -> Vec<String> {
    ["wall", "person", "chair", "reception desk", "bed"]
        .iter()
        .map(|s| s.to_string())
        .collect()
}

/// A 5x4 label image: wall on the top row, a chair (2) block, a reception desk (3) block, a
/// person (1) pixel, floor elsewhere.
fn label_image() -> Vec<u16> {
    let n = NONE;
    vec![
        0, 0, 0, 0, 0, //
        2, 2, n, 3, 3, //
        2, 2, n, 3, 1, //
        n, n, n, n, n, //
    ]
}

fn frame() -> RgbImage {
    RgbImage::from_fn(W, H, |x, y| Rgb([(x * 40) as u8, (y * 60) as u8, 128]))
}

fn strings(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| s.to_string()).collect()
}

fn mask_of(labels: &[u16], k: u16) -> Vec<bool> {
    labels.iter().map(|&l| l == k).collect()
}

fn wire_mask(label: &str, score: f64, pixels: &[bool], w: u32, h: u32) -> Value {
    json!({"label": label, "score": score, "box": [0, 0, w, h],
           "mask": {"size": [h, w], "counts": rle_encode(pixels, w, h)}})
}

// ---------------------------------------------------------------- ground truth

#[test]
fn ground_truth_segmenter_gives_one_exact_mask_per_prompted_label_present() {
    let labels = label_image();
    let names = names();
    let truth = GroundTruthView {
        labels: &labels,
        names: &names,
    };
    let prompts = strings(&["Chair", "bed", "sink", " chair ", "reception desk"]);
    let masks = GroundTruthSegmenter
        .segment(&frame(), &prompts, Some(&truth))
        .unwrap();
    // "bed" is a scene label but covers no pixel; "sink" is not a scene label; the second
    // "chair" is a duplicate.
    let got: Vec<&str> = masks.iter().map(|m| m.label.as_str()).collect();
    assert_eq!(got, vec!["chair", "reception desk"]);
    let chair = &masks[0];
    assert_eq!((chair.width, chair.height, chair.score), (W, H, 1.0));
    assert_eq!(chair.pixels, mask_of(&labels, 2));
    assert_eq!(chair.area(), 4);
    assert!(chair.get(0, 1) && chair.get(1, 2) && !chair.get(2, 1) && !chair.get(9, 9));
    assert_eq!(chair.bbox, [0.0, 1.0, 2.0, 3.0]);
    assert_eq!(masks[1].pixels, mask_of(&labels, 3));
    assert_eq!(masks[1].bbox, [3.0, 1.0, 5.0, 3.0]);
}

#[test]
fn ground_truth_segmenter_needs_a_label_image_of_the_frame_size() {
    let e = GroundTruthSegmenter
        .segment(&frame(), &strings(&["chair"]), None)
        .unwrap_err();
    assert!(matches!(e, SegmentationError::MissingTruth { .. }), "{e}");
    assert!(e.to_string().contains("label image"), "{e}");
    let short = vec![NONE; 7];
    let names = names();
    let e = GroundTruthSegmenter
        .segment(
            &frame(),
            &strings(&["chair"]),
            Some(&GroundTruthView {
                labels: &short,
                names: &names,
            }),
        )
        .unwrap_err();
    assert!(
        matches!(
            e,
            SegmentationError::TruthSize {
                got: 7,
                width: 5,
                height: 4
            }
        ),
        "{e}"
    );
}

// ---------------------------------------------------------------- RLE

#[test]
fn rle_worked_example_of_the_docs() {
    // 3 wide, 2 high: row 0 is 0 1 1, row 1 is 0 0 1. Column-major: 0 0 | 1 0 | 1 1.
    let pixels = rle_decode(&[2, 1, 1, 2], 2, 3).unwrap();
    assert_eq!(pixels, vec![false, true, true, false, false, true]);
    assert_eq!(rle_encode(&pixels, 3, 2), vec![2, 1, 1, 2]);
    // A mask starting with a set pixel starts with an empty run of zeros.
    assert_eq!(rle_decode(&[0, 6], 2, 3).unwrap(), vec![true; 6]);
}

#[test]
fn rle_round_trips_and_rejects_wrong_totals() {
    let mut state = 12345u64;
    for (w, h) in [(1, 1), (3, 2), (7, 5), (16, 9), (1, 13)] {
        for density in [0u64, 30, 50, 90, 100] {
            let pixels: Vec<bool> = (0..w * h)
                .map(|_| {
                    state = state
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    (state >> 33) % 100 < density
                })
                .collect();
            let counts = rle_encode(&pixels, w, h);
            assert_eq!(counts.iter().sum::<u64>(), (w * h) as u64);
            assert_eq!(
                rle_decode(&counts, h, w).unwrap(),
                pixels,
                "{w}x{h} {density}%"
            );
        }
    }
    let e = rle_decode(&[2, 1, 1], 2, 3).unwrap_err();
    assert!(e.contains("4") && e.contains("6"), "{e}");
    assert!(rle_decode(&[2, 1, 1, 3], 2, 3).is_err());
}

// ---------------------------------------------------------------- HTTP segmenter

fn segmenter(url: &str) -> HttpSegmenter {
    HttpSegmenter::new(url, Duration::from_secs(5)).unwrap()
}

#[test]
fn http_segmenter_decodes_a_good_response_and_sends_the_documented_request() {
    let labels = label_image();
    let chair = mask_of(&labels, 2);
    let desk = mask_of(&labels, 3);
    let body = json!({"masks": [
        wire_mask("chair", 0.81, &chair, W, H),
        {"label": "reception desk", "score": 0.55, "mask": {"size": [H, W], "counts": rle_encode(&desk, W, H)}},
    ]});
    let s = serve(vec![(200, body.to_string())], 1);
    let seg = segmenter(&format!("{}/", s.url));
    let prompts = strings(&["chair", "reception desk"]);
    let masks = seg.segment(&frame(), &prompts, None).unwrap();
    assert_eq!(masks.len(), 2);
    assert_eq!(masks[0].label, "chair");
    assert!((masks[0].score - 0.81).abs() < 1e-6);
    assert_eq!(masks[0].pixels, chair);
    assert_eq!(
        masks[0].bbox,
        [0.0, 0.0, W as f32, H as f32],
        "the server's box is kept"
    );
    assert_eq!(masks[1].pixels, desk);
    assert_eq!(
        masks[1].bbox,
        [3.0, 1.0, 5.0, 3.0],
        "no box: the tight box of the mask"
    );
    assert!(seg.name().contains(&s.url));

    let raw = s.requests.lock().unwrap()[0].clone();
    assert!(raw.starts_with("POST /segment HTTP/1.1"), "{raw}");
    let req = request_json(&raw);
    assert_eq!(req["prompts"], json!(["chair", "reception desk"]));
    assert!((req["box_threshold"].as_f64().unwrap() - 0.35).abs() < 1e-6);
    assert!((req["text_threshold"].as_f64().unwrap() - 0.25).abs() < 1e-6);
    let png = base64::engine::general_purpose::STANDARD
        .decode(req["image"].as_str().unwrap())
        .unwrap();
    let sent = image::load_from_memory(&png).unwrap().to_rgb8();
    assert_eq!(sent, frame());
}

#[test]
fn http_segmenter_rejects_a_mask_of_the_wrong_size_naming_it() {
    let labels = label_image();
    let body = json!({"masks": [
        wire_mask("chair", 0.8, &mask_of(&labels, 2), W, H),
        wire_mask("bed", 0.7, &[true; 12], 4, 3),
    ]});
    let s = serve(vec![(200, body.to_string())], 1);
    let e = segmenter(&s.url)
        .segment(&frame(), &strings(&["chair", "bed"]), None)
        .unwrap_err();
    assert!(
        matches!(
            e,
            SegmentationError::MaskSize {
                index: 1,
                mask_height: 3,
                mask_width: 4,
                image_height: 4,
                image_width: 5,
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("mask 1"), "{e}");
}

#[test]
fn http_segmenter_reports_non_json_and_http_errors_clearly() {
    let s = serve(
        vec![
            (200, "<html>proxy error</html>".into()),
            (500, "{\"detail\": \"CUDA out of memory\"}".into()),
        ],
        2,
    );
    let seg = segmenter(&s.url);
    let prompts = strings(&["chair"]);
    let e = seg.segment(&frame(), &prompts, None).unwrap_err();
    assert!(matches!(e, SegmentationError::NotJson { .. }), "{e}");
    assert!(
        e.to_string().contains("not JSON") && e.to_string().contains("proxy error"),
        "{e}"
    );
    let e = seg.segment(&frame(), &prompts, None).unwrap_err();
    assert!(
        matches!(e, SegmentationError::Http { status: 500, .. }),
        "{e}"
    );
    assert!(e.to_string().contains("CUDA out of memory"), "{e}");
}

#[test]
fn http_segmenter_names_the_malformed_field() {
    let labels = label_image();
    let good = wire_mask("chair", 0.8, &mask_of(&labels, 2), W, H);
    let mut no_score = good.clone();
    no_score.as_object_mut().unwrap().remove("score");
    let mut short_counts = good.clone();
    short_counts["mask"]["counts"] = json!([3, 2]);
    let mut compressed = good.clone();
    compressed["mask"]["counts"] = json!("PPYo0");
    let cases = [
        (json!({"mask": []}), "masks"),
        (json!({"masks": [good.clone(), no_score]}), "masks[1].score"),
        (json!({"masks": [short_counts]}), "masks[0].mask.counts"),
        (json!({"masks": [compressed]}), "masks[0].mask.counts"),
    ];
    let s = serve(
        cases.iter().map(|(b, _)| (200, b.to_string())).collect(),
        cases.len(),
    );
    let seg = segmenter(&s.url);
    for (_, field) in &cases {
        let e = seg
            .segment(&frame(), &strings(&["chair"]), None)
            .unwrap_err();
        match &e {
            SegmentationError::Malformed { field: f, .. } => assert_eq!(f, field, "{e}"),
            other => panic!("expected a malformed-field error for {field}, got {other}"),
        }
    }
}

#[test]
fn http_segmenter_without_prompts_or_server() {
    // Nothing to segment: no call at all.
    let seg = segmenter("http://127.0.0.1:9");
    assert_eq!(
        seg.segment(&frame(), &[], None).unwrap(),
        Vec::<Mask>::new()
    );
    // A port nobody listens on.
    let port = TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port();
    let e = segmenter(&format!("http://127.0.0.1:{port}"))
        .segment(&frame(), &strings(&["chair"]), None)
        .unwrap_err();
    assert!(matches!(e, SegmentationError::Connection { .. }), "{e}");
    assert!(HttpSegmenter::new("127.0.0.1:8000", Duration::from_secs(1)).is_err());
    assert!(segmenter("http://x").with_thresholds(1.5, 0.2).is_err());
}

// ---------------------------------------------------------------- masks to labels

#[test]
fn masks_paint_a_label_image_highest_score_first() {
    let (w, h) = (3, 1);
    let m = |label: &str, score: f32, pixels: [bool; 3]| Mask {
        label: label.into(),
        score,
        bbox: [0.0; 4],
        width: w,
        height: h,
        pixels: pixels.to_vec(),
    };
    let masks = vec![
        m("chair", 0.4, [true, true, false]),
        m("table", 0.9, [false, true, true]),
        m("ghost", 1.0, [true, true, true]),
        Mask {
            width: 2,
            pixels: vec![true; 2],
            ..m("chair", 1.0, [true; 3])
        },
    ];
    let index = |l: &str| match l {
        "chair" => Some(2),
        "table" => Some(3),
        _ => None,
    };
    assert_eq!(labels_from_masks(&masks, w, h, &index), vec![2, 3, 3]);
    assert_eq!(labels_from_masks(&[], w, h, &index), vec![NONE; 3]);
}

#[test]
fn either_segmenter_reproduces_the_label_image_through_the_same_path() {
    let labels = label_image();
    let names = names();
    let truth = GroundTruthView {
        labels: &labels,
        names: &names,
    };
    let prompts = strings(&["chair", "reception desk", "person"]);
    let index = |l: &str| names.iter().position(|n| n == l).map(|k| k as u16);
    let want: Vec<u16> = labels
        .iter()
        .map(|&l| if l == 0 { NONE } else { l })
        .collect();

    let gt_masks = GroundTruthSegmenter
        .segment(&frame(), &prompts, Some(&truth))
        .unwrap();
    let wire: Vec<Value> = gt_masks
        .iter()
        .map(|m| wire_mask(&m.label, 0.5, &m.pixels, W, H))
        .collect();
    let s = serve(vec![(200, json!({ "masks": wire }).to_string())], 1);
    let segmenters: Vec<Box<dyn Segmenter>> =
        vec![Box::new(GroundTruthSegmenter), Box::new(segmenter(&s.url))];
    for seg in &segmenters {
        let masks = seg.segment(&frame(), &prompts, Some(&truth)).unwrap();
        assert_eq!(
            labels_from_masks(&masks, W, H, &index),
            want,
            "{}",
            seg.name()
        );
    }
}

// ---------------------------------------------------------------- OD-VLM

fn png(img: &RgbImage) -> Vec<u8> {
    let mut out = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut out), image::ImageFormat::Png)
        .unwrap();
    out
}

#[test]
fn detect_request_carries_the_frame_schema_and_ground_truth_task() {
    let vocab = strings(&["chair", "reception desk"]);
    let req = detect_request(&png(&frame()), &vocab, &strings(&["chair", "wall"]));
    assert_eq!(req.purpose, DETECT_OBJECTS);
    assert_eq!(req.images.len(), 1);
    assert!(req.user.contains("\"reception desk\"") && !req.user.contains("{vocabulary}"));
    assert!(req.user.contains("{\"objects\""));
    assert!(req.schema.is_some());
    assert_eq!(
        req.task,
        Some(
            json!({"labels_in_view": ["chair", "wall"], "vocabulary": ["chair", "reception desk"]})
        )
    );
}

#[test]
fn od_vlm_through_the_offline_reasoner_lists_labels_in_view_from_the_vocabulary() {
    let vocab = strings(&["reception desk", "chair", "bed", "person"]);
    let in_view = strings(&["wall", "chair", "person", "chair", "reception desk"]);
    let got = detect_objects(&OfflineReasoner, &png(&frame()), &vocab, &in_view, 3).unwrap();
    assert_eq!(got, strings(&["chair", "person", "reception desk"]));
}

/// A model that plays a script of answers and keeps the requests it was sent.
struct Scripted {
    answers: Vec<&'static str>,
    seen: Mutex<Vec<MllmRequest>>,
}

impl Mllm for Scripted {
    fn name(&self) -> String {
        "scripted".into()
    }

    fn takes_images(&self) -> bool {
        true
    }

    fn complete(&self, request: &MllmRequest) -> Result<MllmResponse, MllmError> {
        let mut seen = self.seen.lock().unwrap();
        let text = self.answers[seen.len().min(self.answers.len() - 1)];
        seen.push(request.clone());
        Ok(MllmResponse {
            text: text.into(),
            usage: Usage::default(),
            latency_ms: 1.0,
            model: "scripted".into(),
        })
    }
}

#[test]
fn od_vlm_re_asks_once_after_garbage_and_normalises_labels() {
    let m = Scripted {
        answers: vec![
            "I can see some chairs and a desk!",
            r#"{"objects": ["Chairs", "  Reception   Desk ", "potted plant", "chair"]}"#,
        ],
        seen: Mutex::new(Vec::new()),
    };
    let vocab = strings(&["chair", "reception desk"]);
    let got = detect_objects(&m, &png(&frame()), &vocab, &[], 3).unwrap();
    assert_eq!(got, strings(&["chair", "potted plant", "reception desk"]));
    let seen = m.seen.lock().unwrap();
    assert_eq!(seen.len(), 2, "one re-ask");
    assert!(seen[0].followups.is_empty());
    assert_eq!(seen[1].followups.len(), 1);
    assert_eq!(
        seen[1].followups[0].assistant,
        "I can see some chairs and a desk!"
    );
}

#[test]
fn od_vlm_gives_up_after_the_re_ask_bound() {
    let m = Scripted {
        answers: vec![r#"{"objects": [1, 2]}"#],
        seen: Mutex::new(Vec::new()),
    };
    let e = detect_objects(&m, &png(&frame()), &strings(&["chair"]), &[], 2).unwrap_err();
    assert!(
        matches!(e, MllmError::InvalidAnswer { attempts: 3, .. }),
        "{e}"
    );
    assert_eq!(m.seen.lock().unwrap().len(), 3);
}

#[test]
fn detection_check_and_parse() {
    let check = check_detection(&strings(&["chair", "bed"]));
    assert!(check(&json!({"objects": []})).is_ok());
    assert!(check(&json!({"objects": ["sofa", "Chair"]})).is_ok());
    let e = check(&json!({"objects": ["chair", 3]})).unwrap_err();
    assert!(e.contains("objects[1]") && e.contains("\"chair\""), "{e}");
    assert!(check(&json!({"objects": ["   "]})).is_err());
    let long = "a large wooden table with four chairs around it near the window";
    assert!(check(&json!({ "objects": [long] })).is_err());
    assert!(check(&json!({"things": []})).is_err());
    assert_eq!(
        parse_detection(
            &json!({"objects": ["Benches", "Tables", "glasses", "bed"]}),
            &strings(&["bench", "table", "bed"])
        ),
        strings(&["bed", "bench", "glasses", "table"])
    );
}
