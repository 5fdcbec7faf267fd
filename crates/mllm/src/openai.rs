//! OpenAI-compatible chat-completions backend (OpenAI, vLLM, Ollama, llama.cpp servers) over
//! HTTP with rustls.
//!
//! Answers are constrained with `response_format`: `json_schema` where the server takes it, else
//! `json_object` (with the schema alongside, which llama.cpp and vLLM honour), else plain text
//! with lenient extraction; the client steps down by itself when a server rejects a format, and
//! remembers what worked. Connection errors, timeouts, 429 and 5xx are retried with exponential
//! backoff and jitter, honouring `Retry-After`, a bounded number of times. The API key is read
//! from an environment variable and is never logged, recorded or returned.

use std::sync::Mutex;
use std::time::{Duration, Instant};

use base64::Engine;
use rand::rngs::ChaCha8Rng;
use rand::{RngExt, SeedableRng};
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};

use crate::backend::Mllm;
use crate::error::MllmError;
use crate::request::{MllmRequest, MllmResponse, Usage};

/// How the answer format is constrained.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ResponseFormat {
    /// Start with `json_schema` and step down when the server refuses.
    Auto,
    /// OpenAI structured outputs.
    JsonSchema,
    /// JSON mode, with the schema passed along for servers that use it.
    JsonObject,
    /// No constraint: the prompt asks for JSON and the answer is extracted leniently.
    Text,
}

impl ResponseFormat {
    fn step_down(self) -> Option<ResponseFormat> {
        match self {
            ResponseFormat::Auto | ResponseFormat::JsonSchema => Some(ResponseFormat::JsonObject),
            ResponseFormat::JsonObject => Some(ResponseFormat::Text),
            ResponseFormat::Text => None,
        }
    }
}

/// Settings of an OpenAI-compatible endpoint.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OpenAiConfig {
    /// Base URL up to and including `/v1`.
    pub base_url: String,
    /// Model name the server knows.
    pub model: String,
    /// Environment variable holding the API key (none for local servers).
    pub api_key_env: Option<String>,
    /// Seconds one HTTP call may take.
    pub timeout_s: f64,
    /// Retries after the first attempt.
    pub max_retries: u32,
    /// First backoff, seconds; doubles each retry.
    pub backoff_s: f64,
    /// Longest backoff (and longest Retry-After honoured), seconds.
    pub backoff_cap_s: f64,
    /// Answer-format constraint.
    pub response_format: ResponseFormat,
    /// Whether the model takes images (`None`: guess from the model name).
    pub vision: Option<bool>,
    /// Seed of the backoff jitter.
    pub jitter_seed: u64,
}

impl Default for OpenAiConfig {
    fn default() -> OpenAiConfig {
        OpenAiConfig {
            base_url: "http://127.0.0.1:8080/v1".into(),
            model: "local".into(),
            api_key_env: None,
            timeout_s: 120.0,
            max_retries: 4,
            backoff_s: 0.5,
            backoff_cap_s: 30.0,
            response_format: ResponseFormat::Auto,
            vision: None,
            jitter_seed: 0,
        }
    }
}

impl OpenAiConfig {
    /// OpenAI's hosted API with a model name (`--mllm openai:gpt-4o`), key in `OPENAI_API_KEY`.
    pub fn openai(model: &str) -> OpenAiConfig {
        OpenAiConfig {
            base_url: "https://api.openai.com/v1".into(),
            model: model.into(),
            api_key_env: Some("OPENAI_API_KEY".into()),
            ..OpenAiConfig::default()
        }
    }
}

/// Whether a model name looks like a vision model, for when the config does not say.
pub fn guess_vision(model: &str) -> bool {
    let m = model.to_ascii_lowercase();
    [
        "gpt-4o",
        "gpt-4.1",
        "gpt-5",
        "vision",
        "-vl",
        "vl-",
        "llava",
        "gemma-3",
        "pixtral",
        "qwen2.5-vl",
        "minicpm-v",
        "claude",
        "gemini",
    ]
    .iter()
    .any(|k| m.contains(k))
}

/// A client of one OpenAI-compatible endpoint.
pub struct OpenAiClient {
    cfg: OpenAiConfig,
    agent: ureq::Agent,
    api_key: Option<String>,
    format: Mutex<ResponseFormat>,
    rng: Mutex<ChaCha8Rng>,
}

impl OpenAiClient {
    /// Builds a client; fails if the key variable is named but unset.
    pub fn new(cfg: OpenAiConfig) -> Result<OpenAiClient, MllmError> {
        if !(cfg.base_url.starts_with("http://") || cfg.base_url.starts_with("https://")) {
            return Err(MllmError::Config(format!(
                "the endpoint URL must start with http:// or https://, got {:?}",
                cfg.base_url
            )));
        }
        if !(cfg.timeout_s.is_finite() && cfg.timeout_s > 0.0) {
            return Err(MllmError::Config(format!(
                "timeout_s must be positive, got {}",
                cfg.timeout_s
            )));
        }
        let api_key = match &cfg.api_key_env {
            Some(var) => Some(std::env::var(var).map_err(|_| {
                MllmError::Config(format!("the API key variable {var} is not set (export {var}=... or use a local endpoint)"))
            })?),
            None => None,
        };
        let agent: ureq::Agent = ureq::Agent::config_builder()
            .timeout_global(Some(Duration::from_secs_f64(cfg.timeout_s)))
            .http_status_as_error(false)
            .build()
            .into();
        let format = Mutex::new(cfg.response_format);
        let rng = Mutex::new(ChaCha8Rng::seed_from_u64(cfg.jitter_seed));
        Ok(OpenAiClient {
            cfg,
            agent,
            api_key,
            format,
            rng,
        })
    }

    /// The configuration (the key itself is not in it).
    pub fn config(&self) -> &OpenAiConfig {
        &self.cfg
    }

    /// The answer format currently used (after any step-downs).
    pub fn current_format(&self) -> ResponseFormat {
        *self.format.lock().expect("format lock")
    }

    fn body(&self, req: &MllmRequest, format: ResponseFormat) -> Value {
        let mut messages = vec![json!({"role": "system", "content": req.system})];
        if req.images.is_empty() {
            messages.push(json!({"role": "user", "content": req.user}));
        } else {
            let mut parts = vec![json!({"type": "text", "text": req.user})];
            for img in &req.images {
                let b64 = base64::engine::general_purpose::STANDARD.encode(&img.bytes);
                parts.push(json!({"type": "image_url", "image_url": {"url": format!("data:image/png;base64,{b64}")}}));
            }
            messages.push(json!({"role": "user", "content": parts}));
        }
        for f in &req.followups {
            messages.push(json!({"role": "assistant", "content": f.assistant}));
            messages.push(json!({"role": "user", "content": f.user}));
        }
        let mut body = json!({
            "model": self.cfg.model,
            "messages": messages,
            "temperature": req.temperature,
            "max_tokens": req.max_tokens,
        });
        if let Some(schema) = &req.schema {
            match format {
                ResponseFormat::Auto | ResponseFormat::JsonSchema => {
                    body["response_format"] = json!({"type": "json_schema", "json_schema": {"name": "answer", "schema": schema, "strict": false}});
                }
                ResponseFormat::JsonObject => {
                    body["response_format"] = json!({"type": "json_object", "schema": schema});
                }
                ResponseFormat::Text => {}
            }
        }
        body
    }

    fn backoff(&self, attempt: u32, retry_after: Option<f64>) -> Duration {
        let base = (self.cfg.backoff_s * 2f64.powi(attempt as i32)).min(self.cfg.backoff_cap_s);
        let jitter = self.rng.lock().expect("rng lock").random_range(0.5..1.5);
        let wait = match retry_after {
            Some(s) => s.min(self.cfg.backoff_cap_s),
            None => base * jitter,
        };
        Duration::from_secs_f64(wait.max(0.0))
    }
}

fn format_rejected(status: u16, body: &str) -> bool {
    let b = body.to_ascii_lowercase();
    matches!(status, 400 | 422 | 500 | 501)
        && (b.contains("response_format") || b.contains("json_schema") || b.contains("schema"))
}

impl Mllm for OpenAiClient {
    fn name(&self) -> String {
        format!("openai-compatible:{}@{}", self.cfg.model, self.cfg.base_url)
    }

    fn takes_images(&self) -> bool {
        self.cfg
            .vision
            .unwrap_or_else(|| guess_vision(&self.cfg.model))
    }

    fn complete(&self, req: &MllmRequest) -> Result<MllmResponse, MllmError> {
        let url = format!(
            "{}/chat/completions",
            self.cfg.base_url.trim_end_matches('/')
        );
        let mut attempt = 0u32;
        loop {
            let format = self.current_format();
            let body = self.body(req, format).to_string();
            let t0 = Instant::now();
            let mut call = self
                .agent
                .post(&url)
                .header("Content-Type", "application/json");
            if let Some(key) = &self.api_key {
                call = call.header("Authorization", &format!("Bearer {key}"));
            }
            let result = call.send(body.as_str());
            let (failure, retry_after) = match result {
                Ok(mut resp) => {
                    let status = resp.status().as_u16();
                    let retry_after = resp
                        .headers()
                        .get("retry-after")
                        .and_then(|v| v.to_str().ok())
                        .and_then(|v| v.trim().parse::<f64>().ok());
                    let text = resp.body_mut().read_to_string().unwrap_or_default();
                    if status == 200 {
                        let latency_ms = t0.elapsed().as_secs_f64() * 1e3;
                        return parse_completion(&url, &text, latency_ms, &self.cfg.model);
                    }
                    if req.schema.is_some()
                        && format_rejected(status, &text)
                        && let Some(next) = format.step_down()
                    {
                        tracing::info!(
                            ?format,
                            ?next,
                            status,
                            "server refused the answer format; stepping down"
                        );
                        *self.format.lock().expect("format lock") = next;
                        continue;
                    }
                    if status == 429 || status >= 500 {
                        (Failure::Status(status, snippet(&text)), retry_after)
                    } else {
                        return Err(MllmError::Http {
                            url,
                            status,
                            body: snippet(&text),
                        });
                    }
                }
                Err(ureq::Error::Timeout(_)) => (Failure::Timeout, None),
                Err(e) => (Failure::Transport(e.to_string()), None),
            };
            if attempt >= self.cfg.max_retries {
                let attempts = attempt + 1;
                return Err(match failure {
                    Failure::Timeout => MllmError::Timeout {
                        url,
                        timeout_s: self.cfg.timeout_s,
                        attempts,
                    },
                    Failure::Status(status, body) => MllmError::Http {
                        url,
                        status,
                        body: format!("{body} (after {attempts} attempts)"),
                    },
                    Failure::Transport(message) => MllmError::Connection {
                        url,
                        message,
                        attempts,
                    },
                });
            }
            let wait = self.backoff(attempt, retry_after);
            tracing::warn!(?failure, attempt, wait_s = wait.as_secs_f64(), "retrying");
            std::thread::sleep(wait);
            attempt += 1;
        }
    }
}

/// Why a call failed in a way that a retry may fix.
#[derive(Debug)]
enum Failure {
    Status(u16, String),
    Timeout,
    Transport(String),
}

fn snippet(s: &str) -> String {
    s.chars().take(300).collect()
}

fn parse_completion(
    url: &str,
    text: &str,
    latency_ms: f64,
    fallback_model: &str,
) -> Result<MllmResponse, MllmError> {
    let bad = |m: &str| MllmError::Protocol {
        url: url.into(),
        message: m.into(),
    };
    let v: Value = serde_json::from_str(text)
        .map_err(|e| bad(&format!("not JSON ({e}); body starts {:?}", snippet(text))))?;
    let content = v["choices"][0]["message"]["content"]
        .as_str()
        .ok_or_else(|| bad("no choices[0].message.content"))?;
    let usage = Usage {
        prompt_tokens: v["usage"]["prompt_tokens"].as_u64().unwrap_or(0),
        completion_tokens: v["usage"]["completion_tokens"].as_u64().unwrap_or(0),
    };
    let model = v["model"].as_str().unwrap_or(fallback_model).to_string();
    Ok(MllmResponse {
        text: content.to_string(),
        usage,
        latency_ms,
        model,
    })
}
