//! Asking for checked JSON: parse leniently, validate against the schema and the planner's
//! domain rules, and re-ask with the error when the answer is unusable.

use serde_json::Value;

use crate::backend::Mllm;
use crate::error::MllmError;
use crate::extract::extract_json;
use crate::request::{Followup, MllmRequest, MllmResponse, Usage};
use crate::schema::validate;

/// Default bound on re-asks per decision.
pub const DEFAULT_MAX_REASKS: u32 = 3;

/// One call of a decision and why its answer was rejected, if it was.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Attempt {
    /// The answer.
    pub response: MllmResponse,
    /// Why it was rejected (`None` for the accepted one).
    pub error: Option<String>,
}

/// A usable answer and everything it took to get it.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Answer {
    /// The validated JSON.
    pub json: Value,
    /// Every call made, in order; the last one was accepted.
    pub attempts: Vec<Attempt>,
    /// Re-asks (calls after the first).
    pub reasks: u32,
    /// Tokens over all calls.
    pub usage: Usage,
    /// Milliseconds over all calls.
    pub latency_ms: f64,
}

/// Asks `mllm` until the answer parses, follows `request.schema` and passes `domain` (for
/// example: every region named exists, every waypoint id exists), re-asking at most
/// `max_reasks` times with the reason in a follow-up message.
pub fn ask(
    mllm: &dyn Mllm,
    request: &MllmRequest,
    domain: &dyn Fn(&Value) -> Result<(), String>,
    max_reasks: u32,
) -> Result<Answer, MllmError> {
    let mut req = request.clone();
    let mut attempts: Vec<Attempt> = Vec::new();
    loop {
        let response = mllm.complete(&req)?;
        let verdict = extract_json(&response.text).and_then(|json| {
            if let Some(schema) = &req.schema {
                validate(&json, schema)
                    .map_err(|e| format!("the JSON does not follow the schema: {e}"))?;
            }
            domain(&json)?;
            Ok(json)
        });
        match verdict {
            Ok(json) => {
                attempts.push(Attempt {
                    response,
                    error: None,
                });
                let usage = attempts
                    .iter()
                    .fold(Usage::default(), |u, a| u + a.response.usage);
                let latency_ms = attempts.iter().map(|a| a.response.latency_ms).sum();
                let reasks = attempts.len() as u32 - 1;
                return Ok(Answer {
                    json,
                    attempts,
                    reasks,
                    usage,
                    latency_ms,
                });
            }
            Err(error) => {
                tracing::info!(purpose = %req.purpose, %error, "re-asking");
                let text = response.text.clone();
                attempts.push(Attempt {
                    response,
                    error: Some(error.clone()),
                });
                if attempts.len() as u32 > max_reasks {
                    return Err(MllmError::InvalidAnswer {
                        purpose: req.purpose.clone(),
                        attempts: attempts.len() as u32,
                        last_error: error,
                        last_text: text,
                    });
                }
                req.followups.push(Followup {
                    assistant: text,
                    user: format!(
                        "Your answer could not be used: {error}. Reply again with only the corrected JSON object, nothing else."
                    ),
                });
            }
        }
    }
}
