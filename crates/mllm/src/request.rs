//! Requests and responses of the one MLLM interface.

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

/// A PNG image attached to a request (the waypoint map, a camera frame).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PngImage {
    /// What it shows, for transcripts ("waypoint map").
    pub label: String,
    /// Encoded PNG bytes.
    pub bytes: Vec<u8>,
}

impl PngImage {
    /// Hex SHA-256 of the bytes: how transcripts refer to the image without storing it.
    pub fn sha256(&self) -> String {
        hex(&Sha256::digest(&self.bytes))
    }
}

/// One re-ask round: what the model said and what we told it back.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Followup {
    /// The model's previous answer.
    pub assistant: String,
    /// Our reply naming what was wrong.
    pub user: String,
}

/// A request to a multimodal LLM.
#[derive(Clone, Debug, PartialEq)]
pub struct MllmRequest {
    /// What the request is for ("region_scores", "waypoint_path", "check"), for transcripts,
    /// metering and the offline reasoner.
    pub purpose: String,
    /// System prompt.
    pub system: String,
    /// User prompt.
    pub user: String,
    /// Images, sent after the user text.
    pub images: Vec<PngImage>,
    /// Re-ask rounds so far.
    pub followups: Vec<Followup>,
    /// JSON Schema the answer must follow, if any.
    pub schema: Option<serde_json::Value>,
    /// Sampling temperature.
    pub temperature: f32,
    /// Cap on answer tokens.
    pub max_tokens: u32,
    /// The same inputs as structured data, for backends that do not read prose (the offline
    /// reasoner); never sent to a server.
    pub task: Option<serde_json::Value>,
}

impl MllmRequest {
    /// A request with defaults: no images, no schema, temperature 0, 1024 answer tokens.
    pub fn new(purpose: &str, system: &str, user: &str) -> MllmRequest {
        MllmRequest {
            purpose: purpose.into(),
            system: system.into(),
            user: user.into(),
            images: Vec::new(),
            followups: Vec::new(),
            schema: None,
            temperature: 0.0,
            max_tokens: 1024,
            task: None,
        }
    }

    /// The request as transcripts store it: images by hash and size, never their bytes.
    pub fn to_record(&self) -> serde_json::Value {
        serde_json::json!({
            "purpose": self.purpose,
            "system": self.system,
            "user": self.user,
            "images": self.images.iter().map(|i| serde_json::json!({"label": i.label, "sha256": i.sha256(), "bytes": i.bytes.len()})).collect::<Vec<_>>(),
            "followups": self.followups,
            "schema": self.schema,
            "temperature": self.temperature,
            "max_tokens": self.max_tokens,
            "task": self.task,
        })
    }

    /// Canonical hash of everything that can change the answer (serde_json writes object keys
    /// sorted, so the same request always hashes the same).
    pub fn canonical_hash(&self) -> String {
        let text = serde_json::to_string(&self.to_record()).expect("request serialises");
        hex(&Sha256::digest(text.as_bytes()))
    }
}

/// Token counts of one call.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Usage {
    /// Prompt (input) tokens.
    pub prompt_tokens: u64,
    /// Completion (output) tokens.
    pub completion_tokens: u64,
}

impl std::ops::Add for Usage {
    type Output = Usage;

    fn add(self, o: Usage) -> Usage {
        Usage {
            prompt_tokens: self.prompt_tokens + o.prompt_tokens,
            completion_tokens: self.completion_tokens + o.completion_tokens,
        }
    }
}

/// A model's answer to one call.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MllmResponse {
    /// The answer text.
    pub text: String,
    /// Tokens used.
    pub usage: Usage,
    /// Wall-clock milliseconds of the call (as recorded, when replayed).
    pub latency_ms: f64,
    /// Model that answered, as the server names it.
    pub model: String,
}

pub(crate) fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hash_changes_with_content_and_not_with_nothing() {
        let a = MllmRequest::new("p", "sys", "user");
        let mut b = a.clone();
        assert_eq!(a.canonical_hash(), b.canonical_hash());
        b.images.push(PngImage {
            label: "map".into(),
            bytes: vec![1, 2, 3],
        });
        assert_ne!(a.canonical_hash(), b.canonical_hash());
        let mut c = a.clone();
        c.temperature = 0.5;
        assert_ne!(a.canonical_hash(), c.canonical_hash());
    }
}
