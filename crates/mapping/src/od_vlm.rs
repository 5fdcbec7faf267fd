//! Object discovery (the OD-VLM of section IV-A-1): an MLLM lists the object labels L_o it sees
//! in an RGB frame, which then prompt the open segmentation ([`crate::segmentation`]).
//!
//! The model is shown the map's vocabulary as a suggestion, not a constraint: any short label is
//! accepted (a real model may see things the map has no word for), normalised to lower case
//! with single spaces, and a plural is mapped to the vocabulary's singular when that is the only
//! difference ("chairs" to "chair"). The request also carries the simulator's ground truth
//! ([`DetectTask`]) so that the offline stand-in can answer; it is never sent to a server.

use mllm_search_mllm::ask::ask;
use mllm_search_mllm::task::{DETECT_OBJECTS, DetectTask};
use mllm_search_mllm::{Mllm, MllmError, MllmRequest, PngImage};
use serde_json::{Value, json};

/// The prompt text, with a `{vocabulary}` placeholder.
pub const DETECT_PROMPT: &str = include_str!("../../../prompts/detect_objects.txt");

/// System text of detection requests.
pub const DETECT_SYSTEM: &str =
    "You are the perception module of a mobile robot. You answer with JSON only.";

/// Longest label accepted, characters: a label is a noun phrase, not a description.
pub const MAX_LABEL_CHARS: usize = 48;

/// The answer's JSON Schema: `{"objects": [<non-empty string>, ...]}`.
pub fn detect_schema() -> Value {
    json!({
        "type": "object",
        "required": ["objects"],
        "properties": {"objects": {"type": "array", "items": {"type": "string", "minLength": 1}}}
    })
}

/// The detection request for one camera frame: the prompt listing `vocabulary`, the frame, the
/// schema, and the ground truth `labels_in_view` as the task for the offline stand-in.
pub fn detect_request(
    image_png: &[u8],
    vocabulary: &[String],
    labels_in_view: &[String],
) -> MllmRequest {
    let vocab = if vocabulary.is_empty() {
        "(the map has no labels yet)".to_string()
    } else {
        vocabulary
            .iter()
            .map(|v| format!("\"{v}\""))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let user = DETECT_PROMPT.replace("{vocabulary}", &vocab);
    let mut req = MllmRequest::new(DETECT_OBJECTS, DETECT_SYSTEM, &user);
    req.images.push(PngImage {
        label: "camera frame".into(),
        bytes: image_png.to_vec(),
    });
    req.schema = Some(detect_schema());
    let task = DetectTask {
        labels_in_view: labels_in_view.to_vec(),
        vocabulary: vocabulary.to_vec(),
    };
    req.task = Some(serde_json::to_value(&task).expect("task serialises"));
    req.max_tokens = 512;
    req
}

/// Lower case, trimmed, single spaces: how labels compare.
pub fn normalise_label(label: &str) -> String {
    label
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
        .to_lowercase()
}

/// Domain check of a detection answer, for [`ask`]: `objects` is a list of non-empty label
/// strings of at most [`MAX_LABEL_CHARS`] characters. Labels outside `vocabulary` are accepted;
/// the vocabulary only makes the re-ask message concrete.
pub fn check_detection(
    vocabulary: &[String],
) -> impl Fn(&Value) -> Result<(), String> + Send + Sync + use<> {
    let examples: String = vocabulary
        .iter()
        .take(5)
        .map(|v| format!("\"{v}\""))
        .collect::<Vec<_>>()
        .join(", ");
    let hint = if examples.is_empty() {
        "short labels such as \"chair\"".to_string()
    } else {
        format!("short labels such as {examples}")
    };
    move |v: &Value| {
        let objects = v
            .get("objects")
            .and_then(Value::as_array)
            .ok_or_else(|| format!("\"objects\" must be a list of {hint}"))?;
        for (i, o) in objects.iter().enumerate() {
            let Some(s) = o.as_str() else {
                return Err(format!("objects[{i}] is {o}, not a label; give {hint}"));
            };
            let s = normalise_label(s);
            if s.is_empty() {
                return Err(format!("objects[{i}] is empty; give {hint}"));
            }
            if s.chars().count() > MAX_LABEL_CHARS {
                return Err(format!(
                    "objects[{i}] ({s:?}) is a description, not a label; give {hint}"
                ));
            }
        }
        Ok(())
    }
}

/// The labels of a checked detection answer: normalised ([`normalise_label`]), a plural mapped
/// to the vocabulary's singular, sorted and deduplicated.
pub fn parse_detection(json: &Value, vocabulary: &[String]) -> Vec<String> {
    let vocab: Vec<String> = vocabulary.iter().map(|v| normalise_label(v)).collect();
    let mut out: Vec<String> = json["objects"]
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(Value::as_str)
        .map(normalise_label)
        .filter(|l| !l.is_empty())
        .map(|l| {
            if vocab.contains(&l) {
                return l;
            }
            let singular = [l.strip_suffix("es"), l.strip_suffix('s')]
                .into_iter()
                .flatten()
                .find(|stem| vocab.iter().any(|v| v == stem))
                .map(str::to_string);
            singular.unwrap_or(l)
        })
        .collect();
    out.sort();
    out.dedup();
    out
}

/// Asks `mllm` which objects a frame shows (re-asking at most `max_reasks` times when the answer
/// is unusable) and returns the labels as [`parse_detection`] gives them.
pub fn detect_objects(
    mllm: &dyn Mllm,
    image_png: &[u8],
    vocabulary: &[String],
    labels_in_view: &[String],
    max_reasks: u32,
) -> Result<Vec<String>, MllmError> {
    let req = detect_request(image_png, vocabulary, labels_in_view);
    let answer = ask(mllm, &req, &check_detection(vocabulary), max_reasks)?;
    Ok(parse_detection(&answer.json, vocabulary))
}
