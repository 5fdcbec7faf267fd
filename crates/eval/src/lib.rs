//! Evaluation of MLLM-Search (section V): scenarios as files, one episode run end to end, and
//! the Table I benchmark.

pub mod bench;
pub mod error;
pub mod plot;
pub mod runner;
pub mod scenario;

pub use error::EvalError;
pub use scenario::Scenario;
