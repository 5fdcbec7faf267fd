//! MLLM layer of MLLM-Search: the one interface the planners ask a multimodal LLM through.
//!
//! A request is system text, user text, PNG images and an optional JSON Schema; a backend
//! answers it (an OpenAI-compatible server, a replayed transcript, or the offline reasoner);
//! [`ask::ask`] turns the answer into checked JSON, re-asking with the error when the answer
//! does not parse, does not follow the schema, or names things that do not exist. Every call can
//! be recorded and replayed exactly, and is metered (calls, tokens, re-asks, latency, cost).
//! [`rag`] retrieves the database entries relevant to a query (eq. 5).

#![warn(missing_docs)]

pub mod ask;
pub mod backend;
pub mod error;
pub mod evidence;
pub mod extract;
pub mod meter;
pub mod offline;
pub mod openai;
pub mod rag;
pub mod record;
pub mod request;
pub mod schema;
pub mod task;

pub use backend::Mllm;
pub use error::MllmError;
pub use request::{MllmRequest, MllmResponse, PngImage, Usage};
#[cfg(feature = "minilm")]
pub mod minilm;
