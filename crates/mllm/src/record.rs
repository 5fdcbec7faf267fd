//! Transcripts and exact replay.
//!
//! [`Recorder`] wraps a backend and appends every call to a JSONL transcript: the request as
//! [`MllmRequest::to_record`] gives it (images by hash, never the API key), its canonical hash,
//! the response, tokens and latency. [`Replay`] reads such transcripts back and answers each
//! request with the recorded response for the same hash, so a recorded experiment reruns offline
//! and gives the same decisions; a request the recording lacks is an error, never a fallback.

use std::collections::HashMap;
use std::fs::OpenOptions;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use serde::{Deserialize, Serialize};

use crate::backend::Mllm;
use crate::error::MllmError;
use crate::request::{MllmRequest, MllmResponse};

/// One line of a transcript.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CallRecord {
    /// Canonical request hash (the replay key).
    pub hash: String,
    /// Backend that answered.
    pub backend: String,
    /// The request, images by hash.
    pub request: serde_json::Value,
    /// The response.
    pub response: MllmResponse,
}

/// A backend wrapper that writes every call to a JSONL file.
pub struct Recorder<M: Mllm> {
    inner: M,
    path: PathBuf,
    file: Mutex<std::fs::File>,
}

impl<M: Mllm> Recorder<M> {
    /// Appends to `path` (created with its folder if needed).
    pub fn new(inner: M, path: &Path) -> Result<Recorder<M>, MllmError> {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| io_err("writing", dir, e))?;
        }
        let file = OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
            .map_err(|e| io_err("writing", path, e))?;
        Ok(Recorder {
            inner,
            path: path.to_path_buf(),
            file: Mutex::new(file),
        })
    }

    /// The transcript file.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

fn io_err(action: &'static str, path: &Path, e: impl std::fmt::Display) -> MllmError {
    MllmError::Io {
        action,
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

impl<M: Mllm> Mllm for Recorder<M> {
    fn name(&self) -> String {
        self.inner.name()
    }

    fn takes_images(&self) -> bool {
        self.inner.takes_images()
    }

    fn complete(&self, request: &MllmRequest) -> Result<MllmResponse, MllmError> {
        let response = self.inner.complete(request)?;
        let record = CallRecord {
            hash: request.canonical_hash(),
            backend: self.inner.name(),
            request: request.to_record(),
            response: response.clone(),
        };
        let line = serde_json::to_string(&record).expect("record serialises");
        let mut f = self.file.lock().expect("transcript lock");
        writeln!(f, "{line}").map_err(|e| io_err("writing", &self.path, e))?;
        Ok(response)
    }
}

/// Answers requests from recorded transcripts.
pub struct Replay {
    dir: PathBuf,
    by_hash: HashMap<String, CallRecord>,
    takes_images: bool,
}

impl Replay {
    /// Loads every `*.jsonl` file under `dir` (recursively).
    pub fn open(dir: &Path) -> Result<Replay, MllmError> {
        let mut by_hash = HashMap::new();
        let mut files = Vec::new();
        collect_jsonl(dir, &mut files)?;
        if files.is_empty() {
            return Err(MllmError::Config(format!(
                "{} holds no .jsonl transcripts to replay",
                dir.display()
            )));
        }
        files.sort();
        let mut takes_images = false;
        for f in files {
            let text = std::fs::read_to_string(&f).map_err(|e| io_err("reading", &f, e))?;
            for (i, line) in text
                .lines()
                .enumerate()
                .filter(|(_, l)| !l.trim().is_empty())
            {
                let rec: CallRecord = serde_json::from_str(line).map_err(|e| {
                    io_err(
                        "reading",
                        &f,
                        format!("line {}: {e} (expected a transcript record)", i + 1),
                    )
                })?;
                takes_images |= rec.request["images"]
                    .as_array()
                    .is_some_and(|a| !a.is_empty());
                by_hash.entry(rec.hash.clone()).or_insert(rec);
            }
        }
        Ok(Replay {
            dir: dir.to_path_buf(),
            by_hash,
            takes_images,
        })
    }

    /// Number of distinct recorded requests.
    pub fn len(&self) -> usize {
        self.by_hash.len()
    }

    /// True when nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.by_hash.is_empty()
    }
}

fn collect_jsonl(dir: &Path, out: &mut Vec<PathBuf>) -> Result<(), MllmError> {
    let entries = std::fs::read_dir(dir).map_err(|e| io_err("reading", dir, e))?;
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            collect_jsonl(&p, out)?;
        } else if p.extension().is_some_and(|x| x == "jsonl") {
            out.push(p);
        }
    }
    Ok(())
}

impl Mllm for Replay {
    fn name(&self) -> String {
        let backends: std::collections::BTreeSet<&str> =
            self.by_hash.values().map(|r| r.backend.as_str()).collect();
        format!(
            "replay:{}",
            backends.into_iter().collect::<Vec<_>>().join("+")
        )
    }

    fn takes_images(&self) -> bool {
        self.takes_images
    }

    fn complete(&self, request: &MllmRequest) -> Result<MllmResponse, MllmError> {
        let hash = request.canonical_hash();
        self.by_hash
            .get(&hash)
            .map(|r| r.response.clone())
            .ok_or_else(|| MllmError::NotRecorded {
                hash,
                purpose: request.purpose.clone(),
                dir: self.dir.display().to_string(),
            })
    }
}
