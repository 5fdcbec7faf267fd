//! The interface every answering backend implements.

use crate::error::MllmError;
use crate::request::{MllmRequest, MllmResponse};

/// Something that answers MLLM requests: a server, a recording, or the offline reasoner.
pub trait Mllm: Send + Sync {
    /// Name that goes into every result, so nobody mistakes one backend for another.
    fn name(&self) -> String;
    /// Whether the backend looks at images; if not, planners send the text rendering of the map.
    fn takes_images(&self) -> bool;
    /// Answers one request (one HTTP call, one replayed record).
    fn complete(&self, request: &MllmRequest) -> Result<MllmResponse, MllmError>;
}
