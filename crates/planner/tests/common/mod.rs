//! Test helpers shared by the planner's integration tests.

use std::sync::Mutex;

use mllm_search_mllm::{Mllm, MllmError, MllmRequest, MllmResponse, Usage};

/// Answers from a script, one text per call (the last repeats); counts calls.
pub struct Scripted(Mutex<Vec<String>>, Mutex<u32>);

impl Scripted {
    pub fn new(answers: &[String]) -> Scripted {
        Scripted(Mutex::new(answers.to_vec()), Mutex::new(0))
    }
    #[allow(dead_code)]
    pub fn calls(&self) -> u32 {
        *self.1.lock().unwrap()
    }
}

impl Mllm for Scripted {
    fn name(&self) -> String {
        "scripted".into()
    }
    fn takes_images(&self) -> bool {
        false
    }
    fn complete(&self, _: &MllmRequest) -> Result<MllmResponse, MllmError> {
        *self.1.lock().unwrap() += 1;
        let mut s = self.0.lock().unwrap();
        let text = if s.len() > 1 {
            s.remove(0)
        } else {
            s[0].clone()
        };
        Ok(MllmResponse {
            text,
            usage: Usage::default(),
            latency_ms: 0.0,
            model: "scripted".into(),
        })
    }
}
