//! Typed errors of the MLLM layer.

/// What can go wrong when asking a model; each says enough to act on without a debugger.
#[derive(Debug, thiserror::Error)]
pub enum MllmError {
    /// The server could not be reached or the connection broke, after all retries.
    #[error("cannot reach {url}: {message} (after {attempts} attempts)")]
    Connection {
        /// Endpoint.
        url: String,
        /// Last transport error.
        message: String,
        /// Attempts made.
        attempts: u32,
    },
    /// The call took longer than the configured timeout, after all retries.
    #[error("{url} did not answer within {timeout_s} s (after {attempts} attempts)")]
    Timeout {
        /// Endpoint.
        url: String,
        /// Per-call timeout.
        timeout_s: f64,
        /// Attempts made.
        attempts: u32,
    },
    /// The server answered with an HTTP error that retrying does not fix.
    #[error("{url} answered HTTP {status}: {body}")]
    Http {
        /// Endpoint.
        url: String,
        /// HTTP status.
        status: u16,
        /// Start of the response body.
        body: String,
    },
    /// The server's reply is not the OpenAI chat-completion shape.
    #[error("{url} sent a reply that is not a chat completion: {message}")]
    Protocol {
        /// Endpoint.
        url: String,
        /// What was missing or malformed.
        message: String,
    },
    /// The model never gave a usable answer, even after re-asking.
    #[error(
        "the model's answer to the {purpose} request was unusable after {attempts} attempts: {last_error}"
    )]
    InvalidAnswer {
        /// What the request was for.
        purpose: String,
        /// Attempts made (1 + re-asks).
        attempts: u32,
        /// Why the last answer was rejected.
        last_error: String,
        /// The last answer's text.
        last_text: String,
    },
    /// Replay was asked for a request that the recording does not hold.
    #[error(
        "request {hash} ({purpose}) is not in the replay recording {dir}: the experiment asked something the recorded run did not"
    )]
    NotRecorded {
        /// Canonical request hash.
        hash: String,
        /// What the request was for.
        purpose: String,
        /// Recording folder.
        dir: String,
    },
    /// Configuration is wrong (missing key variable, bad URL, unreadable file).
    #[error("{0}")]
    Config(String),
    /// A transcript or recording could not be read or written.
    #[error("{action} {path}: {message}")]
    Io {
        /// "reading" or "writing".
        action: &'static str,
        /// The file.
        path: String,
        /// Why.
        message: String,
    },
}
