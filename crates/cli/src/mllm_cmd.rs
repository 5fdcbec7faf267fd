//! `mllm-search mllm check`: one real region-scoring request for the built-in hospital through
//! the configured backend, printed with its checks, re-asks, tokens and latency.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use clap::Args;
use mllm_search_map::bundle::GraphDocument;
use mllm_search_map::floorplan::Environment;
use mllm_search_map::tmg::{TmgParams, build_waypoint_graph};
use mllm_search_map::wvpg::{RenderOptions, render_png};
use mllm_search_mllm::Mllm;
use mllm_search_mllm::ask::ask;
use mllm_search_mllm::meter::{Meter, PriceTable};
use mllm_search_mllm::offline::OfflineReasoner;
use mllm_search_mllm::openai::{OpenAiClient, OpenAiConfig, ResponseFormat};
use mllm_search_mllm::rag::{Embedder, Index, OpenAiEmbedder, RagConfig, chunk};
use mllm_search_mllm::record::{Recorder, Replay};
use mllm_search_planner::region::{
    MapView, RegionInputs, check_region_answer, pick_region, region_request, region_scores,
};

/// Which model answers: shared by every command that asks one.
#[derive(Args, Clone, Debug)]
pub struct MllmArgs {
    /// `offline` (the embedded rule-based reasoner, default), `openai:MODEL` (key in
    /// OPENAI_API_KEY), or `compatible:MODEL` with --mllm-url.
    #[arg(long, default_value = "offline")]
    pub mllm: String,
    /// Base URL of an OpenAI-compatible server (vLLM, Ollama, llama.cpp), up to /v1.
    #[arg(long)]
    pub mllm_url: Option<String>,
    /// Model name for --mllm-url.
    #[arg(long)]
    pub model: Option<String>,
    /// Environment variable holding the API key for --mllm-url (none for local servers).
    #[arg(long)]
    pub api_key_env: Option<String>,
    /// YAML file with endpoint settings (base_url, model, api_key_env, timeout_s, max_retries,
    /// response_format, vision); flags override it.
    #[arg(long)]
    pub mllm_config: Option<PathBuf>,
    /// Seconds per call.
    #[arg(long)]
    pub timeout: Option<f64>,
    /// Answer-format constraint: auto, json_schema, json_object, text.
    #[arg(long)]
    pub response_format: Option<String>,
    /// Whether the model takes images: yes or no (default: guessed from the model name).
    #[arg(long)]
    pub vision: Option<String>,
    /// Re-asks allowed per decision.
    #[arg(long, default_value_t = mllm_search_mllm::ask::DEFAULT_MAX_REASKS)]
    pub max_reasks: u32,
    /// Append every call to this JSONL transcript.
    #[arg(long)]
    pub transcript: Option<PathBuf>,
    /// Answer from recorded transcripts in this folder instead of a model.
    #[arg(long, conflicts_with_all = ["mllm_url"])]
    pub replay: Option<PathBuf>,
}

impl MllmArgs {
    /// Builds the backend these flags describe.
    pub fn backend(&self) -> Result<Box<dyn Mllm>> {
        if let Some(dir) = &self.replay {
            return Ok(Box::new(Replay::open(dir)?));
        }
        let mut cfg = match &self.mllm_config {
            Some(p) => {
                let text = std::fs::read_to_string(p)
                    .with_context(|| format!("reading {}", p.display()))?;
                Some(
                    serde_saphyr::from_str::<OpenAiConfig>(&text)
                        .map_err(|e| anyhow::anyhow!("{}: {e}", p.display()))?,
                )
            }
            None => None,
        };
        if cfg.is_none() {
            cfg = match (self.mllm.as_str(), &self.mllm_url) {
                (_, Some(url)) => Some(OpenAiConfig {
                    base_url: url.clone(),
                    model: self
                        .model
                        .clone()
                        .or_else(|| self.mllm.strip_prefix("compatible:").map(String::from))
                        .unwrap_or_else(|| "local".into()),
                    api_key_env: self.api_key_env.clone(),
                    ..OpenAiConfig::default()
                }),
                ("offline", None) => None,
                (spec, None) if spec.starts_with("openai:") => {
                    Some(OpenAiConfig::openai(&spec["openai:".len()..]))
                }
                (spec, None) => bail!(
                    "--mllm {spec:?}: expected offline, openai:MODEL, or compatible:MODEL with --mllm-url URL"
                ),
            };
        }
        let Some(mut cfg) = cfg else {
            return wrap(Box::new(OfflineReasoner), &self.transcript);
        };
        if let Some(t) = self.timeout {
            cfg.timeout_s = t;
        }
        if let Some(f) = &self.response_format {
            cfg.response_format = serde_json::from_value::<ResponseFormat>(
                serde_json::Value::String(f.clone()),
            )
            .map_err(|_| {
                anyhow::anyhow!(
                    "--response-format {f:?}: expected auto, json_schema, json_object or text"
                )
            })?;
        }
        if let Some(v) = &self.vision {
            cfg.vision = Some(match v.as_str() {
                "yes" | "true" => true,
                "no" | "false" => false,
                other => bail!("--vision {other:?}: expected yes or no"),
            });
        }
        wrap(Box::new(OpenAiClient::new(cfg)?), &self.transcript)
    }
}

struct Boxed(Box<dyn Mllm>);

impl Mllm for Boxed {
    fn name(&self) -> String {
        self.0.name()
    }
    fn takes_images(&self) -> bool {
        self.0.takes_images()
    }
    fn complete(
        &self,
        r: &mllm_search_mllm::MllmRequest,
    ) -> Result<mllm_search_mllm::MllmResponse, mllm_search_mllm::MllmError> {
        self.0.complete(r)
    }
}

fn wrap(inner: Box<dyn Mllm>, transcript: &Option<PathBuf>) -> Result<Box<dyn Mllm>> {
    Ok(match transcript {
        Some(p) => Box::new(Recorder::new(Boxed(inner), p)?),
        None => inner,
    })
}

/// Arguments of `mllm check`.
#[derive(Args)]
pub struct CheckArgs {
    /// The model to check.
    #[command(flatten)]
    pub mllm: MllmArgs,
    /// How the map is shown: image, text or both (default: image for vision models, else text).
    #[arg(long)]
    pub view: Option<String>,
    /// Retrieval embedding: tfidf (default, needs nothing), minilm[:DIR] (all-MiniLM-L6-v2
    /// in-process; needs the `minilm` build feature), or openai:MODEL / compatible:MODEL with
    /// --embeddings-url.
    #[arg(long, default_value = "tfidf")]
    pub embedder: String,
    /// Base URL of an OpenAI-compatible `/v1/embeddings` server for --embedder compatible:MODEL.
    #[arg(long)]
    pub embeddings_url: Option<String>,
}

/// A retrieval index, the embedder to query it with (none for TF-IDF), and its name.
type Retrieval = (Index, Option<Box<dyn Embedder>>, String);

/// The retrieval index of `chunks` for an `--embedder` choice, and the embedder to query it with.
fn make_index(embedder: &str, url: Option<&str>, chunks: Vec<String>) -> Result<Retrieval> {
    if embedder == "tfidf" {
        return Ok((Index::lexical(chunks), None, "tf-idf".into()));
    }
    let e: Box<dyn Embedder> = if let Some(model) = embedder.strip_prefix("openai:") {
        Box::new(OpenAiEmbedder::new(
            url.unwrap_or("https://api.openai.com/v1"),
            model,
            Some("OPENAI_API_KEY"),
            60.0,
        )?)
    } else if let Some(model) = embedder.strip_prefix("compatible:") {
        let url = url
            .ok_or_else(|| anyhow::anyhow!("--embedder compatible:MODEL needs --embeddings-url"))?;
        Box::new(OpenAiEmbedder::new(url, model, None, 60.0)?)
    } else if embedder == "minilm" || embedder.starts_with("minilm:") {
        minilm_embedder(embedder.strip_prefix("minilm:"))?
    } else {
        bail!(
            "--embedder {embedder:?}: expected tfidf, minilm[:DIR], openai:MODEL or compatible:MODEL"
        )
    };
    let name = e.name();
    let index = Index::dense(chunks, e.as_ref())?;
    Ok((index, Some(e), name))
}

#[cfg(feature = "minilm")]
fn minilm_embedder(dir: Option<&str>) -> Result<Box<dyn Embedder>> {
    use mllm_search_mllm::minilm::MiniLm;
    let dir = dir
        .map(PathBuf::from)
        .or_else(MiniLm::default_dir)
        .ok_or_else(|| {
            anyhow::anyhow!("no model folder: give minilm:DIR or set MLLM_SEARCH_MINILM")
        })?;
    Ok(Box::new(MiniLm::load(&dir)?))
}

#[cfg(not(feature = "minilm"))]
fn minilm_embedder(_dir: Option<&str>) -> Result<Box<dyn Embedder>> {
    bail!(
        "this binary was built without the minilm feature; rebuild with `cargo build --release -p mllm-search --features minilm`"
    )
}

/// The sample search the check sends: a surgeon whose schedule says where she is.
const QUERY: &str = "Find Dr. Maya Rivera, a surgeon with short black hair and glasses, wearing green scrubs. Tell her that the patient in the ICU needs her.";
const DATABASE: [&str; 6] = [
    "Dr. Maya Rivera schedule: 08:00-09:30 ward round in the Patient Ward.",
    "Dr. Maya Rivera schedule: 09:30-11:30 surgery in the Operating Room.",
    "Dr. Maya Rivera schedule: 12:00-12:45 lunch in the Staff Lounge.",
    "Room booking: Exam Rooms reserved 10:00-11:00 for Dr. Okafor.",
    "Facilities: the Recovery Ward is closed for cleaning until 13:00.",
    "Visitor log: 09:55 a family arrived at the Main Lobby for a patient in the ICU.",
];

/// Runs the check.
pub fn check(args: CheckArgs) -> Result<()> {
    let backend = args.mllm.backend()?;
    let env = Environment::builtin("hospital").expect("built-in hospital");
    let grid = env.rasterise(env.resolution);
    let graph = build_waypoint_graph(&grid, &env.regions, &TmgParams::default())?;
    let doc = GraphDocument::new("environment hospital", &graph, &env.objects);
    let view = match args.view.as_deref() {
        None => {
            if backend.takes_images() {
                MapView::Image
            } else {
                MapView::Text
            }
        }
        Some("image") => MapView::Image,
        Some("text") => MapView::Text,
        Some("both") => MapView::Both,
        Some(other) => bail!("--view {other:?}: expected image, text or both"),
    };
    let png = render_png(
        &grid,
        &graph,
        &RenderOptions {
            title: "hospital: waypoint map".into(),
            ..RenderOptions::default()
        },
    );
    let entries: Vec<String> = DATABASE.iter().map(|s| s.to_string()).collect();
    let (index, embedder, embedder_name) = make_index(
        &args.embedder,
        args.embeddings_url.as_deref(),
        chunk(&entries, 60),
    )?;
    // Dense cosines sit higher than TF-IDF ones for unrelated text, so they get a higher floor.
    let rag = RagConfig {
        threshold: if embedder.is_some() {
            0.3
        } else {
            RagConfig::default().threshold
        },
        ..RagConfig::default()
    };
    let context: Vec<String> = index
        .retrieve(QUERY, &rag, embedder.as_deref())?
        .into_iter()
        .map(|r| r.text)
        .collect();
    let start = doc
        .regions
        .iter()
        .find(|r| r.name == "Main Lobby")
        .and_then(|r| r.waypoints.first().copied())
        .unwrap_or(1);
    let inputs = RegionInputs {
        doc: &doc,
        time: "10:15",
        query: QUERY,
        context: &context,
        current_waypoint: start,
        history: &[],
    };
    let request = region_request(&inputs, view, Some(&png));
    let names: Vec<String> = doc.regions.iter().map(|r| r.name.clone()).collect();
    println!("backend     {}", backend.name());
    println!(
        "map view    {view:?}{}",
        if request.images.is_empty() {
            String::new()
        } else {
            format!(" ({} KiB PNG)", png.len() / 1024)
        }
    );
    println!(
        "retrieved   {} of {} database entries ({embedder_name})",
        context.len(),
        entries.len()
    );
    let answer = ask(
        backend.as_ref(),
        &request,
        &check_region_answer(&names),
        args.mllm.max_reasks,
    )?;
    let scores = region_scores(&answer.json);
    println!(
        "\n{:<24} {:>5} {:>5} {:>5} {:>6}  reason",
        "region", "s_l", "s_p", "s_r", "sum"
    );
    for s in &scores {
        let reason: String = s.reason.chars().take(90).collect();
        println!(
            "{:<24} {:>5.1} {:>5.1} {:>5.1} {:>6.1}  {reason}",
            s.region,
            s.likelihood,
            s.proximity,
            s.recency,
            s.sum()
        );
    }
    let chosen = pick_region(&scores, &names).expect("a checked answer scores every region");
    println!("\nnext region {} (sum {:.1})", chosen.region, chosen.sum());
    let mut meter = Meter::default();
    meter.add(&answer, &PriceTable::defaults());
    println!(
        "calls {}  re-asks {}  tokens {} in / {} out  latency {:.0} ms  cost ${:.4}  model {}",
        meter.calls,
        meter.reasks,
        meter.prompt_tokens,
        meter.completion_tokens,
        meter.latency_ms,
        meter.cost_usd,
        answer
            .attempts
            .last()
            .map(|a| a.response.model.as_str())
            .unwrap_or("?")
    );
    Ok(())
}
