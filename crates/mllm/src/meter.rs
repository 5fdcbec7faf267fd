//! Metering: calls, tokens, re-asks, latency and cost per decision and per episode.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::ask::Answer;

/// Price of a model in US dollars per million tokens.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Price {
    /// Per million prompt tokens.
    pub input_per_mtok: f64,
    /// Per million completion tokens.
    pub output_per_mtok: f64,
}

/// Prices by model name; a YAML or JSON map `{model: {input_per_mtok, output_per_mtok}}`.
/// Models not in the table cost 0 (local servers, the offline reasoner).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct PriceTable(pub BTreeMap<String, Price>);

impl PriceTable {
    /// List prices of the hosted models the paper used, as published at the time of writing;
    /// override them with a price file when they change.
    pub fn defaults() -> PriceTable {
        let mut t = BTreeMap::new();
        t.insert(
            "gpt-4o".into(),
            Price {
                input_per_mtok: 2.50,
                output_per_mtok: 10.00,
            },
        );
        t.insert(
            "gpt-4o-mini".into(),
            Price {
                input_per_mtok: 0.15,
                output_per_mtok: 0.60,
            },
        );
        PriceTable(t)
    }

    /// Cost of a number of tokens with a model; the longest table key that prefixes the model
    /// name wins (`gpt-4o-2024-08-06` is priced as `gpt-4o`).
    pub fn cost(&self, model: &str, prompt: u64, completion: u64) -> f64 {
        let best = self
            .0
            .iter()
            .filter(|(k, _)| model.starts_with(k.as_str()))
            .max_by_key(|(k, _)| k.len());
        best.map_or(0.0, |(_, p)| {
            (prompt as f64 * p.input_per_mtok + completion as f64 * p.output_per_mtok) / 1e6
        })
    }
}

/// Running totals, for one decision or a whole episode.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Meter {
    /// Decisions asked.
    pub decisions: u64,
    /// HTTP (or replayed) calls.
    pub calls: u64,
    /// Re-asks among the calls.
    pub reasks: u64,
    /// Prompt tokens.
    pub prompt_tokens: u64,
    /// Completion tokens.
    pub completion_tokens: u64,
    /// Milliseconds spent waiting for answers.
    pub latency_ms: f64,
    /// US dollars.
    pub cost_usd: f64,
}

impl Meter {
    /// Adds one decision's answer.
    pub fn add(&mut self, answer: &Answer, prices: &PriceTable) {
        self.decisions += 1;
        self.calls += answer.attempts.len() as u64;
        self.reasks += answer.reasks as u64;
        for a in &answer.attempts {
            let u = a.response.usage;
            self.prompt_tokens += u.prompt_tokens;
            self.completion_tokens += u.completion_tokens;
            self.latency_ms += a.response.latency_ms;
            self.cost_usd += prices.cost(&a.response.model, u.prompt_tokens, u.completion_tokens);
        }
    }

    /// Adds another meter (decision totals into episode totals).
    pub fn merge(&mut self, o: &Meter) {
        self.decisions += o.decisions;
        self.calls += o.calls;
        self.reasks += o.reasks;
        self.prompt_tokens += o.prompt_tokens;
        self.completion_tokens += o.completion_tokens;
        self.latency_ms += o.latency_ms;
        self.cost_usd += o.cost_usd;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn longest_prefix_prices() {
        let t = PriceTable::defaults();
        assert!((t.cost("gpt-4o-2024-08-06", 1_000_000, 0) - 2.5).abs() < 1e-12);
        assert!((t.cost("gpt-4o-mini", 0, 1_000_000) - 0.6).abs() < 1e-12);
        assert_eq!(t.cost("smollm2", 1000, 1000), 0.0);
    }
}
