//! Target verification: when the camera reports a person, the MLLM decides whether the
//! observed attributes fit the description q_a (the offline reasoner matches attributes).

use mllm_search_mllm::MllmRequest;
use mllm_search_mllm::task::{Attributes, VERIFY_PERSON, VerifyTask};
use mllm_search_sim::person::Appearance;
use serde_json::{Value, json};

use crate::region::REGION_SYSTEM;

/// The prompt text, with `{placeholders}`.
pub const VERIFY_PROMPT: &str = include_str!("../../../prompts/verify_person.txt");

/// Attributes of an appearance, for the task.
pub fn attributes(a: &Appearance) -> Attributes {
    Attributes {
        role: a.role.clone(),
        clothing: a.clothing.clone(),
        accessories: a.accessories.clone(),
    }
}

fn describe(a: &Attributes) -> String {
    let mut parts = Vec::new();
    if !a.role.is_empty() && a.role != "person" {
        parts.push(format!("role: {}", a.role));
    }
    if !a.clothing.is_empty() {
        parts.push(format!("clothing: {}", a.clothing));
    }
    if !a.accessories.is_empty() {
        parts.push(format!("accessories: {}", a.accessories.join(", ")));
    }
    if parts.is_empty() {
        "nothing recognised".into()
    } else {
        parts.join("; ")
    }
}

/// What the prompt adds for the close, confirming look.
const CLOSE: &str = "This is a close look at conversation distance: every distinctive attribute of the description should be visible now; if one is missing, the person is probably a look-alike, so answer false.";

/// The verification request for one observed person; `close` for the confirming look at
/// conversation distance.
pub fn verify_request(
    query: &str,
    description: &Appearance,
    observed: &Appearance,
    close: bool,
) -> MllmRequest {
    let task = VerifyTask {
        query: query.into(),
        description: attributes(description),
        observed: attributes(observed),
        close,
    };
    let user = VERIFY_PROMPT
        .replace("{close}", if close { CLOSE } else { "" })
        .replace("{query}", query)
        .replace("{description}", &describe(&task.description))
        .replace("{observed}", &describe(&task.observed));
    let mut req = MllmRequest::new(VERIFY_PERSON, REGION_SYSTEM, &user);
    req.schema = Some(json!({
        "type": "object",
        "required": ["match", "reason"],
        "properties": {"match": {"type": "boolean"}, "reason": {"type": "string"}}
    }));
    req.task = Some(serde_json::to_value(&task).expect("task serialises"));
    req.max_tokens = 512;
    req
}

/// Domain check: `match` is a boolean.
pub fn check_verdict(v: &Value) -> Result<(), String> {
    if v["match"].is_boolean() {
        Ok(())
    } else {
        Err("\"match\" must be true or false".into())
    }
}
