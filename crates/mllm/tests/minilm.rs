//! all-MiniLM-L6-v2 in-process (feature `minilm`): unit-length 384-d embeddings whose cosine
//! ranks related sentences above unrelated ones, and a dense RAG index built on them.
#![cfg(feature = "minilm")]

use mllm_search_mllm::minilm::MiniLm;
use mllm_search_mllm::rag::{Embedder, Index, RagConfig, cosine};

fn model() -> Option<MiniLm> {
    let dir = MiniLm::default_dir().filter(|d| d.join("model.safetensors").is_file());
    match dir {
        Some(d) => Some(MiniLm::load(&d).unwrap()),
        None if std::env::var_os("MLLM_SEARCH_SKIP_LOCAL_LLM").is_some() => {
            eprintln!(
                "SKIPPED: all-MiniLM-L6-v2 not installed (MLLM_SEARCH_SKIP_LOCAL_LLM is set)"
            );
            None
        }
        None => panic!(
            "all-MiniLM-L6-v2 not found: run scripts/install-local-llm.sh or set MLLM_SEARCH_MINILM to its model folder"
        ),
    }
}

#[test]
fn embeddings_are_unit_vectors_that_rank_meaning() {
    let Some(m) = model() else { return };
    let texts: Vec<String> = [
        "The surgeon is operating in theatre two.",
        "A doctor performs surgery in the operating room.",
        "The vending machine in the lobby sells snacks.",
    ]
    .map(String::from)
    .to_vec();
    let e = m.embed(&texts).unwrap();
    assert_eq!(e.len(), 3);
    for v in &e {
        assert_eq!(v.len(), 384);
        let n: f32 = v.iter().map(|x| x * x).sum::<f32>().sqrt();
        assert!((n - 1.0).abs() < 1e-4, "norm {n}");
    }
    let related = cosine(&e[0], &e[1]);
    let unrelated = cosine(&e[0], &e[2]);
    assert!(
        related > unrelated + 0.2,
        "related {related} unrelated {unrelated}"
    );
    let many: Vec<String> = (0..64)
        .map(|i| {
            format!(
                "Schedule entry {i}: a meeting in room {i} at 10:{:02}.",
                i % 60
            )
        })
        .collect();
    let t0 = std::time::Instant::now();
    m.embed(&many).unwrap();
    eprintln!(
        "all-MiniLM-L6-v2: {:.1} ms per sentence over 64 short sentences",
        t0.elapsed().as_secs_f64() * 1e3 / 64.0
    );
    // Batching must not change a sentence's embedding.
    let alone = m.embed(&texts[..1]).unwrap();
    assert!(cosine(&alone[0], &e[0]) > 0.9999);
}

#[test]
fn dense_retrieval_finds_paraphrases() {
    let Some(m) = model() else { return };
    let db: Vec<String> = [
        "Dr. Rivera is in surgery until noon.",
        "The cafeteria serves lunch from 12:00.",
        "Visitors must sign in at reception.",
    ]
    .map(String::from)
    .to_vec();
    let idx = Index::dense(db, &m).unwrap();
    let r = idx
        .retrieve(
            "Which doctor is operating right now?",
            &RagConfig {
                top_k: 1,
                threshold: 0.0,
                ..RagConfig::default()
            },
            Some(&m),
        )
        .unwrap();
    assert_eq!(r[0].index, 0, "{r:?}");
}
