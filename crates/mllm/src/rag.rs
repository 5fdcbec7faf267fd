//! Retrieval-augmented generation (eq. 5): Q'_db = the database chunks q_db^i whose embeddings
//! are most cosine-similar to the query's, top-k above a threshold.
//!
//! The default embedding is lexical and needs nothing: TF-IDF vectors (log-scaled term
//! frequency, smoothed inverse document frequency) over the chunks, so eq. 5's cosine works as
//! written. Dense embeddings plug in through [`Embedder`]: an OpenAI-compatible `/v1/embeddings`
//! endpoint ([`OpenAiEmbedder`]), or any in-process model.

use std::collections::HashMap;
use std::time::Duration;

use serde::{Deserialize, Serialize};
use serde_json::json;

use crate::error::MllmError;

/// Retrieval settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RagConfig {
    /// Chunks returned at most.
    pub top_k: usize,
    /// Least cosine similarity of a returned chunk.
    pub threshold: f32,
    /// Longest chunk in words; longer entries are split at sentence ends.
    pub max_chunk_words: usize,
}

impl Default for RagConfig {
    fn default() -> RagConfig {
        RagConfig {
            top_k: 5,
            threshold: 0.05,
            max_chunk_words: 60,
        }
    }
}

/// A retrieved chunk with its similarity.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Retrieved {
    /// Index of the chunk.
    pub index: usize,
    /// The chunk text.
    pub text: String,
    /// Cosine similarity to the query.
    pub score: f32,
}

/// Splits database entries into chunks: one per entry, long entries cut at sentence ends so
/// that no chunk exceeds `max_words` (a single longer sentence stays whole).
///
/// ```
/// use mllm_search_mllm::rag::chunk;
/// let c = chunk(&["08:00 ward round. 09:00 surgery in the operating room.".into()], 4);
/// assert_eq!(c, vec!["08:00 ward round.", "09:00 surgery in the operating room."]);
/// ```
pub fn chunk(entries: &[String], max_words: usize) -> Vec<String> {
    let mut out = Vec::new();
    for e in entries {
        let e = e.trim();
        if e.is_empty() {
            continue;
        }
        if e.split_whitespace().count() <= max_words {
            out.push(e.to_string());
            continue;
        }
        let mut cur = String::new();
        for sentence in e.split_inclusive(['.', ';', '!', '?']) {
            let s = sentence.trim();
            if s.is_empty() {
                continue;
            }
            let words = cur.split_whitespace().count() + s.split_whitespace().count();
            if !cur.is_empty() && words > max_words {
                out.push(std::mem::take(&mut cur));
            }
            if !cur.is_empty() {
                cur.push(' ');
            }
            cur.push_str(s);
        }
        if !cur.is_empty() {
            out.push(cur);
        }
    }
    out
}

const STOPWORDS: &[&str] = &[
    "a", "an", "and", "are", "as", "at", "be", "by", "for", "from", "has", "have", "he", "her",
    "his", "in", "is", "it", "its", "of", "on", "or", "she", "that", "the", "their", "they",
    "this", "to", "was", "were", "will", "with", "who", "find", "please", "i", "you", "me", "my",
];

/// Lower-case word tokens without stopwords; a trailing plural `s` is dropped so "rooms" meets
/// "room".
pub fn tokens(text: &str) -> Vec<String> {
    text.split(|c: char| !c.is_alphanumeric() && c != ':')
        .map(|t| t.trim_matches(':').to_lowercase())
        .filter(|t| !t.is_empty() && !STOPWORDS.contains(&t.as_str()))
        .map(|t| {
            if t.len() > 3 && t.ends_with('s') && !t.ends_with("ss") {
                t[..t.len() - 1].to_string()
            } else {
                t
            }
        })
        .collect()
}

/// Cosine similarity of two dense vectors (0 when either is zero).
pub fn cosine(a: &[f32], b: &[f32]) -> f32 {
    let (mut dot, mut na, mut nb) = (0f32, 0f32, 0f32);
    for (x, y) in a.iter().zip(b) {
        dot += x * y;
        na += x * x;
        nb += y * y;
    }
    if na == 0.0 || nb == 0.0 {
        0.0
    } else {
        dot / (na.sqrt() * nb.sqrt())
    }
}

/// Turns texts into dense vectors (an embedding model).
pub trait Embedder: Send + Sync {
    /// Name for results.
    fn name(&self) -> String;
    /// One vector per text.
    fn embed(&self, texts: &[String]) -> Result<Vec<Vec<f32>>, MllmError>;
}

/// An index of chunks that answers eq. 5.
pub enum Index {
    /// TF-IDF over the chunks.
    Lexical {
        /// Chunk texts.
        chunks: Vec<String>,
        /// Smoothed IDF per term.
        idf: HashMap<String, f32>,
        /// Sparse unit vectors of the chunks.
        vectors: Vec<HashMap<String, f32>>,
    },
    /// Dense vectors from an embedder.
    Dense {
        /// Chunk texts.
        chunks: Vec<String>,
        /// Embeddings of the chunks.
        vectors: Vec<Vec<f32>>,
    },
}

fn tfidf(tokens: &[String], idf: &HashMap<String, f32>) -> HashMap<String, f32> {
    let mut tf: HashMap<String, f32> = HashMap::new();
    for t in tokens {
        *tf.entry(t.clone()).or_insert(0.0) += 1.0;
    }
    let mut v: HashMap<String, f32> = tf
        .into_iter()
        .filter_map(|(t, c)| idf.get(&t).map(|w| (t, (1.0 + c.ln()) * w)))
        .collect();
    let norm = v.values().map(|x| x * x).sum::<f32>().sqrt();
    if norm > 0.0 {
        v.values_mut().for_each(|x| *x /= norm);
    }
    v
}

impl Index {
    /// The lexical index of `chunks`.
    pub fn lexical(chunks: Vec<String>) -> Index {
        let toks: Vec<Vec<String>> = chunks.iter().map(|c| tokens(c)).collect();
        let n = chunks.len() as f32;
        let mut df: HashMap<String, f32> = HashMap::new();
        for t in &toks {
            let mut seen: Vec<&String> = t.iter().collect();
            seen.sort();
            seen.dedup();
            for s in seen {
                *df.entry(s.clone()).or_insert(0.0) += 1.0;
            }
        }
        let idf: HashMap<String, f32> = df
            .into_iter()
            .map(|(t, d)| (t, ((n + 1.0) / (d + 1.0)).ln() + 1.0))
            .collect();
        let vectors = toks.iter().map(|t| tfidf(t, &idf)).collect();
        Index::Lexical {
            chunks,
            idf,
            vectors,
        }
    }

    /// A dense index of `chunks` made with `embedder`.
    pub fn dense(chunks: Vec<String>, embedder: &dyn Embedder) -> Result<Index, MllmError> {
        let vectors = if chunks.is_empty() {
            Vec::new()
        } else {
            embedder.embed(&chunks)?
        };
        Ok(Index::Dense { chunks, vectors })
    }

    /// The chunks.
    pub fn chunks(&self) -> &[String] {
        match self {
            Index::Lexical { chunks, .. } | Index::Dense { chunks, .. } => chunks,
        }
    }

    /// Eq. 5: the top-k chunks by cosine similarity to `query`, best first, at least
    /// `threshold` similar; ties keep database order. `embedder` is needed for dense indexes.
    pub fn retrieve(
        &self,
        query: &str,
        cfg: &RagConfig,
        embedder: Option<&dyn Embedder>,
    ) -> Result<Vec<Retrieved>, MllmError> {
        let scores: Vec<f32> = match self {
            Index::Lexical { idf, vectors, .. } => {
                let q = tfidf(&tokens(query), idf);
                vectors
                    .iter()
                    .map(|v| {
                        q.iter()
                            .map(|(t, w)| w * v.get(t).copied().unwrap_or(0.0))
                            .sum()
                    })
                    .collect()
            }
            Index::Dense { vectors, .. } => {
                let e = embedder.ok_or_else(|| {
                    MllmError::Config("a dense index needs its embedder to embed the query".into())
                })?;
                let q = e.embed(&[query.to_string()])?.pop().unwrap_or_default();
                vectors.iter().map(|v| cosine(&q, v)).collect()
            }
        };
        let mut order: Vec<usize> = (0..scores.len())
            .filter(|&i| scores[i] >= cfg.threshold)
            .collect();
        order.sort_by(|&a, &b| scores[b].total_cmp(&scores[a]).then(a.cmp(&b)));
        order.truncate(cfg.top_k);
        Ok(order
            .into_iter()
            .map(|i| Retrieved {
                index: i,
                text: self.chunks()[i].clone(),
                score: scores[i],
            })
            .collect())
    }
}

/// Embeddings from an OpenAI-compatible `/v1/embeddings` endpoint.
pub struct OpenAiEmbedder {
    /// Base URL up to `/v1`.
    pub base_url: String,
    /// Embedding model name.
    pub model: String,
    api_key: Option<String>,
    agent: ureq::Agent,
}

impl OpenAiEmbedder {
    /// A client; the key (if any) is read from `api_key_env`.
    pub fn new(
        base_url: &str,
        model: &str,
        api_key_env: Option<&str>,
        timeout_s: f64,
    ) -> Result<OpenAiEmbedder, MllmError> {
        let api_key =
            match api_key_env {
                Some(v) => Some(std::env::var(v).map_err(|_| {
                    MllmError::Config(format!("the API key variable {v} is not set"))
                })?),
                None => None,
            };
        let agent: ureq::Agent = ureq::Agent::config_builder()
            .timeout_global(Some(Duration::from_secs_f64(timeout_s)))
            .http_status_as_error(false)
            .build()
            .into();
        Ok(OpenAiEmbedder {
            base_url: base_url.trim_end_matches('/').into(),
            model: model.into(),
            api_key,
            agent,
        })
    }
}

impl Embedder for OpenAiEmbedder {
    fn name(&self) -> String {
        format!("embeddings:{}@{}", self.model, self.base_url)
    }

    fn embed(&self, texts: &[String]) -> Result<Vec<Vec<f32>>, MllmError> {
        let url = format!("{}/embeddings", self.base_url);
        let mut call = self
            .agent
            .post(&url)
            .header("Content-Type", "application/json");
        if let Some(k) = &self.api_key {
            call = call.header("Authorization", &format!("Bearer {k}"));
        }
        let body = json!({"model": self.model, "input": texts}).to_string();
        let mut resp = call
            .send(body.as_str())
            .map_err(|e| MllmError::Connection {
                url: url.clone(),
                message: e.to_string(),
                attempts: 1,
            })?;
        let status = resp.status().as_u16();
        let text = resp.body_mut().read_to_string().unwrap_or_default();
        if status != 200 {
            return Err(MllmError::Http {
                url,
                status,
                body: text.chars().take(300).collect(),
            });
        }
        let v: serde_json::Value =
            serde_json::from_str(&text).map_err(|e| MllmError::Protocol {
                url: url.clone(),
                message: e.to_string(),
            })?;
        let data = v["data"].as_array().ok_or_else(|| MllmError::Protocol {
            url: url.clone(),
            message: "no data array".into(),
        })?;
        let mut out = vec![Vec::new(); texts.len()];
        for (i, d) in data.iter().enumerate() {
            let idx = d["index"].as_u64().map_or(i, |x| x as usize);
            let e = d["embedding"]
                .as_array()
                .ok_or_else(|| MllmError::Protocol {
                    url: url.clone(),
                    message: "no embedding".into(),
                })?;
            if idx < out.len() {
                out[idx] = e
                    .iter()
                    .filter_map(|x| x.as_f64())
                    .map(|x| x as f32)
                    .collect();
            }
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lexical_retrieval_finds_the_relevant_entries() {
        let db: Vec<String> = [
            "Dr. Alice Chen: 08:00-10:00 ward round in the Patient Ward (West).",
            "Dr. Alice Chen: 10:00-12:00 surgery in the Operating Room.",
            "Cafeteria closed for renovation on Monday.",
            "Bob Smith, visitor log: arrived 09:30 to see patient in ICU bed 3.",
        ]
        .map(String::from)
        .to_vec();
        let idx = Index::lexical(chunk(&db, 60));
        let r = idx
            .retrieve(
                "Where is Dr. Alice Chen during surgery?",
                &RagConfig {
                    top_k: 2,
                    ..RagConfig::default()
                },
                None,
            )
            .unwrap();
        assert_eq!(r.len(), 2);
        assert_eq!(r[0].index, 1, "{r:?}");
        assert!(r.iter().all(|x| x.text.contains("Alice")));
        let none = idx.retrieve("zebra", &RagConfig::default(), None).unwrap();
        assert!(none.is_empty());
    }

    #[test]
    fn cosine_basics() {
        assert!((cosine(&[1.0, 0.0], &[1.0, 0.0]) - 1.0).abs() < 1e-6);
        assert_eq!(cosine(&[1.0, 0.0], &[0.0, 1.0]), 0.0);
        assert_eq!(cosine(&[0.0, 0.0], &[1.0, 1.0]), 0.0);
    }
}
