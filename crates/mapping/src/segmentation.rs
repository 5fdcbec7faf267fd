//! Open segmentation (the OS module of section IV-A-1): given an RGB frame and the object labels
//! the OD-VLM found in it, one mask per label, as Grounded SAM gives them.
//!
//! Two segmenters share the [`Segmenter`] trait: [`GroundTruthSegmenter`] reads the simulator's
//! label image (exact, for experiments that should not depend on a vision model), and
//! [`HttpSegmenter`] asks a Grounded-SAM-style server over HTTP (wire format in
//! `docs/segmentation.md`). [`labels_from_masks`] turns either one's masks back into a label
//! image for the semantic map.

use std::io::Cursor;
use std::time::Duration;

use base64::Engine;
use image::RgbImage;
use serde_json::{Value, json};

use crate::scene::NONE;

/// Grounding DINO's usual box threshold (Grounded-SAM demo default).
pub const DEFAULT_BOX_THRESHOLD: f32 = 0.35;
/// Grounding DINO's usual text threshold (Grounded-SAM demo default).
pub const DEFAULT_TEXT_THRESHOLD: f32 = 0.25;
/// Largest response body read, bytes (run-length lists of many masks can be long).
pub const MAX_RESPONSE_BYTES: u64 = 256 * 1024 * 1024;

/// The simulator's answer key for one frame, for segmenters that read it instead of pixels.
#[derive(Clone, Copy, Debug)]
pub struct GroundTruthView<'a> {
    /// Label index per pixel, row-major (`y * width + x`), [`NONE`] for nothing.
    pub labels: &'a [u16],
    /// Label names by index (the scene's `labels`: 0 wall, 1 person, then objects).
    pub names: &'a [String],
}

/// One segmented object: which label, how sure, and which pixels.
#[derive(Clone, Debug, PartialEq)]
pub struct Mask {
    /// The label the segmenter gave it (for the HTTP segmenter, as the server names it).
    pub label: String,
    /// Confidence, higher is surer (1 for ground truth; Grounding DINO's box score otherwise).
    pub score: f32,
    /// Bounding box `[x0, y0, x1, y1]` in pixels, x1/y1 exclusive.
    pub bbox: [f32; 4],
    /// Image width, pixels.
    pub width: u32,
    /// Image height, pixels.
    pub height: u32,
    /// Whether each pixel belongs to the object, row-major (`y * width + x`).
    pub pixels: Vec<bool>,
}

impl Mask {
    /// Whether pixel (x, y) is in the mask (false outside the image).
    pub fn get(&self, x: u32, y: u32) -> bool {
        x < self.width && y < self.height && self.pixels[(y * self.width + x) as usize]
    }

    /// Number of pixels in the mask.
    pub fn area(&self) -> usize {
        self.pixels.iter().filter(|&&p| p).count()
    }

    /// Tight bounding box `[x0, y0, x1, y1]` (x1/y1 exclusive) of the set pixels; all zero if none.
    pub fn tight_bbox(&self) -> [f32; 4] {
        tight_bbox(&self.pixels, self.width, self.height)
    }
}

fn tight_bbox(pixels: &[bool], width: u32, height: u32) -> [f32; 4] {
    let (mut x0, mut y0, mut x1, mut y1) = (u32::MAX, u32::MAX, 0, 0);
    for y in 0..height {
        for x in 0..width {
            if pixels[(y * width + x) as usize] {
                x0 = x0.min(x);
                y0 = y0.min(y);
                x1 = x1.max(x + 1);
                y1 = y1.max(y + 1);
            }
        }
    }
    if x0 == u32::MAX {
        [0.0; 4]
    } else {
        [x0 as f32, y0 as f32, x1 as f32, y1 as f32]
    }
}

/// What can go wrong when segmenting; each says enough to act on without a debugger.
#[derive(Debug, thiserror::Error)]
pub enum SegmentationError {
    /// A segmenter that reads ground truth was called without it.
    #[error("the {segmenter} segmenter needs the simulator's label image, and none was given")]
    MissingTruth {
        /// Segmenter name.
        segmenter: String,
    },
    /// The ground-truth label image does not have one label per image pixel.
    #[error("the label image has {got} pixels but the {width}x{height} image has {}", width * height)]
    TruthSize {
        /// Image width.
        width: usize,
        /// Image height.
        height: usize,
        /// Length of the label image.
        got: usize,
    },
    /// The segmenter is configured wrongly (bad URL, bad threshold).
    #[error("{0}")]
    Config(String),
    /// The frame could not be encoded as PNG.
    #[error("cannot encode the frame as PNG: {0}")]
    Encode(String),
    /// The server could not be reached or the connection broke.
    #[error("cannot reach the segmentation server {url}: {message}")]
    Connection {
        /// Endpoint.
        url: String,
        /// Transport error.
        message: String,
    },
    /// The server did not answer within the timeout.
    #[error("the segmentation server {url} did not answer within {timeout_s} s")]
    Timeout {
        /// Endpoint.
        url: String,
        /// Timeout, seconds.
        timeout_s: f64,
    },
    /// The server answered with an HTTP error status.
    #[error("the segmentation server {url} answered HTTP {status}: {body}")]
    Http {
        /// Endpoint.
        url: String,
        /// HTTP status.
        status: u16,
        /// Start of the response body.
        body: String,
    },
    /// The server's body is not JSON.
    #[error(
        "the segmentation server {url} sent a body that is not JSON ({message}); it starts {body:?}"
    )]
    NotJson {
        /// Endpoint.
        url: String,
        /// Parser error.
        message: String,
        /// Start of the body.
        body: String,
    },
    /// A field of the response is missing or malformed.
    #[error("the segmentation server {url} sent a malformed response: {field} {message}")]
    Malformed {
        /// Endpoint.
        url: String,
        /// JSON path of the field (`masks[2].mask.counts`).
        field: String,
        /// What is wrong with it.
        message: String,
    },
    /// A mask's size is not the image's.
    #[error(
        "the segmentation server {url} sent mask {index} of size {mask_height}x{mask_width} (h x w) for an image of {image_height}x{image_width}"
    )]
    MaskSize {
        /// Endpoint.
        url: String,
        /// Index of the mask in `masks`.
        index: usize,
        /// Mask height.
        mask_height: u32,
        /// Mask width.
        mask_width: u32,
        /// Image height.
        image_height: u32,
        /// Image width.
        image_width: u32,
    },
}

/// Something that segments prompted labels in a frame (the OS module), so the mapping tour can
/// use ground truth or a real model without knowing which.
pub trait Segmenter: Send + Sync {
    /// Name that goes into results, so nobody mistakes ground truth for a model.
    fn name(&self) -> String;

    /// Masks for the prompted labels found in `image`, at most one per label for ground truth
    /// and any number for a model (labels it does not find give none). `truth` is the
    /// simulator's label image; segmenters that look at pixels ignore it.
    fn segment(
        &self,
        image: &RgbImage,
        prompts: &[String],
        truth: Option<&GroundTruthView>,
    ) -> Result<Vec<Mask>, SegmentationError>;
}

/// Segments from the simulator's label image: exact masks, one per prompted label present, so
/// experiments can isolate the planner from perception errors.
#[derive(Clone, Debug, Default)]
pub struct GroundTruthSegmenter;

impl Segmenter for GroundTruthSegmenter {
    fn name(&self) -> String {
        "ground-truth".into()
    }

    /// One mask (score 1) per distinct prompted label that names a scene label and covers at
    /// least one pixel, in prompt order; labels compare trimmed and case-insensitively.
    fn segment(
        &self,
        image: &RgbImage,
        prompts: &[String],
        truth: Option<&GroundTruthView>,
    ) -> Result<Vec<Mask>, SegmentationError> {
        let truth = truth.ok_or_else(|| SegmentationError::MissingTruth {
            segmenter: self.name(),
        })?;
        let (w, h) = image.dimensions();
        if truth.labels.len() != (w as usize) * (h as usize) {
            return Err(SegmentationError::TruthSize {
                width: w as usize,
                height: h as usize,
                got: truth.labels.len(),
            });
        }
        let norm = |s: &str| s.trim().to_lowercase();
        let mut done: Vec<u16> = Vec::new();
        let mut masks = Vec::new();
        for prompt in prompts {
            let p = norm(prompt);
            let Some(index) = truth.names.iter().position(|n| norm(n) == p) else {
                continue;
            };
            let index = index as u16;
            if index == NONE || done.contains(&index) {
                continue;
            }
            done.push(index);
            let pixels: Vec<bool> = truth.labels.iter().map(|&l| l == index).collect();
            if !pixels.contains(&true) {
                continue;
            }
            masks.push(Mask {
                label: truth.names[index as usize].clone(),
                score: 1.0,
                bbox: tight_bbox(&pixels, w, h),
                width: w,
                height: h,
                pixels,
            });
        }
        Ok(masks)
    }
}

/// Client of a Grounded-SAM-style segmentation server (`POST {base_url}/segment`, see
/// `docs/segmentation.md`), the paper's OS module on real pixels.
#[derive(Debug)]
pub struct HttpSegmenter {
    base_url: String,
    timeout: Duration,
    box_threshold: f32,
    text_threshold: f32,
    agent: ureq::Agent,
}

impl HttpSegmenter {
    /// A client of the server at `base_url` (`http://host:port`, without `/segment`), each call
    /// bounded by `timeout`, with the default thresholds.
    pub fn new(base_url: &str, timeout: Duration) -> Result<HttpSegmenter, SegmentationError> {
        if !(base_url.starts_with("http://") || base_url.starts_with("https://")) {
            return Err(SegmentationError::Config(format!(
                "the segmentation server URL must start with http:// or https://, got {base_url:?}"
            )));
        }
        if timeout.is_zero() {
            return Err(SegmentationError::Config(
                "the segmentation timeout must be positive".into(),
            ));
        }
        let agent: ureq::Agent = ureq::Agent::config_builder()
            .timeout_global(Some(timeout))
            .http_status_as_error(false)
            .build()
            .into();
        Ok(HttpSegmenter {
            base_url: base_url.trim_end_matches('/').to_string(),
            timeout,
            box_threshold: DEFAULT_BOX_THRESHOLD,
            text_threshold: DEFAULT_TEXT_THRESHOLD,
            agent,
        })
    }

    /// The same client with other Grounding DINO thresholds (each in [0, 1]).
    pub fn with_thresholds(
        mut self,
        box_threshold: f32,
        text_threshold: f32,
    ) -> Result<HttpSegmenter, SegmentationError> {
        for (name, t) in [("box", box_threshold), ("text", text_threshold)] {
            if !(0.0..=1.0).contains(&t) {
                return Err(SegmentationError::Config(format!(
                    "the {name} threshold must be in [0, 1], got {t}"
                )));
            }
        }
        self.box_threshold = box_threshold;
        self.text_threshold = text_threshold;
        Ok(self)
    }

    /// Server base URL, as given (without a trailing slash).
    pub fn base_url(&self) -> &str {
        &self.base_url
    }

    /// Per-call timeout.
    pub fn timeout(&self) -> Duration {
        self.timeout
    }

    /// The endpoint called.
    pub fn url(&self) -> String {
        format!("{}/segment", self.base_url)
    }

    /// The JSON request body for a frame (public so tests and docs can show it).
    pub fn request_body(
        &self,
        image: &RgbImage,
        prompts: &[String],
    ) -> Result<Value, SegmentationError> {
        let mut png = Vec::new();
        image
            .write_to(&mut Cursor::new(&mut png), image::ImageFormat::Png)
            .map_err(|e| SegmentationError::Encode(e.to_string()))?;
        Ok(json!({
            "image": base64::engine::general_purpose::STANDARD.encode(&png),
            "prompts": prompts,
            "box_threshold": self.box_threshold,
            "text_threshold": self.text_threshold,
        }))
    }
}

impl Segmenter for HttpSegmenter {
    fn name(&self) -> String {
        format!("grounded-sam-http@{}", self.base_url)
    }

    /// Posts the frame and prompts (no call when there are no prompts) and decodes the masks;
    /// no retries: a failed frame is the caller's to skip or repeat.
    fn segment(
        &self,
        image: &RgbImage,
        prompts: &[String],
        _truth: Option<&GroundTruthView>,
    ) -> Result<Vec<Mask>, SegmentationError> {
        if prompts.is_empty() {
            return Ok(Vec::new());
        }
        let url = self.url();
        let body = self.request_body(image, prompts)?;
        let result = self
            .agent
            .post(&url)
            .header("Content-Type", "application/json")
            .send_json(&body);
        let mut resp = match result {
            Ok(r) => r,
            Err(ureq::Error::Timeout(_)) => {
                return Err(SegmentationError::Timeout {
                    url,
                    timeout_s: self.timeout.as_secs_f64(),
                });
            }
            Err(e) => {
                return Err(SegmentationError::Connection {
                    url,
                    message: e.to_string(),
                });
            }
        };
        let status = resp.status().as_u16();
        let text = match resp
            .body_mut()
            .with_config()
            .limit(MAX_RESPONSE_BYTES)
            .read_to_string()
        {
            Ok(t) => t,
            Err(ureq::Error::Timeout(_)) => {
                return Err(SegmentationError::Timeout {
                    url,
                    timeout_s: self.timeout.as_secs_f64(),
                });
            }
            Err(e) => {
                return Err(SegmentationError::Connection {
                    url,
                    message: format!("reading the body: {e}"),
                });
            }
        };
        if status != 200 {
            return Err(SegmentationError::Http {
                url,
                status,
                body: snippet(&text),
            });
        }
        parse_response(&url, &text, image.width(), image.height())
    }
}

fn snippet(s: &str) -> String {
    s.chars().take(300).collect()
}

/// Decodes a segmentation server's response body (see `docs/segmentation.md`) for an image of
/// `width` x `height`; public so other transports can reuse the checks. `url` only names the
/// source in errors.
pub fn parse_response(
    url: &str,
    text: &str,
    width: u32,
    height: u32,
) -> Result<Vec<Mask>, SegmentationError> {
    let v: Value = serde_json::from_str(text).map_err(|e| SegmentationError::NotJson {
        url: url.into(),
        message: e.to_string(),
        body: snippet(text),
    })?;
    let bad = |field: String, message: &str| SegmentationError::Malformed {
        url: url.into(),
        field,
        message: message.into(),
    };
    let list = v
        .get("masks")
        .ok_or_else(|| bad("masks".into(), "is missing"))?
        .as_array()
        .ok_or_else(|| bad("masks".into(), "is not a list"))?;
    let mut masks = Vec::with_capacity(list.len());
    for (i, m) in list.iter().enumerate() {
        let f = |name: &str| format!("masks[{i}].{name}");
        let label = m
            .get("label")
            .ok_or_else(|| bad(f("label"), "is missing"))?
            .as_str()
            .ok_or_else(|| bad(f("label"), "is not a string"))?
            .trim()
            .to_string();
        let score = m
            .get("score")
            .ok_or_else(|| bad(f("score"), "is missing"))?
            .as_f64()
            .filter(|s| s.is_finite())
            .ok_or_else(|| bad(f("score"), "is not a finite number"))? as f32;
        let rle = m.get("mask").ok_or_else(|| bad(f("mask"), "is missing"))?;
        let size = rle
            .get("size")
            .ok_or_else(|| bad(f("mask.size"), "is missing"))?
            .as_array()
            .filter(|a| a.len() == 2)
            .ok_or_else(|| bad(f("mask.size"), "is not a list [height, width]"))?;
        let dim = |k: usize| {
            size[k]
                .as_u64()
                .and_then(|d| u32::try_from(d).ok())
                .ok_or_else(|| {
                    bad(
                        f("mask.size"),
                        "holds something other than two pixel counts",
                    )
                })
        };
        let (mh, mw) = (dim(0)?, dim(1)?);
        if (mh, mw) != (height, width) {
            return Err(SegmentationError::MaskSize {
                url: url.into(),
                index: i,
                mask_height: mh,
                mask_width: mw,
                image_height: height,
                image_width: width,
            });
        }
        let counts_v = rle
            .get("counts")
            .ok_or_else(|| bad(f("mask.counts"), "is missing"))?;
        if counts_v.is_string() {
            return Err(bad(
                f("mask.counts"),
                "is a string (compressed COCO RLE), which is not accepted; send the run lengths as a list of integers",
            ));
        }
        let counts: Vec<u64> = counts_v
            .as_array()
            .ok_or_else(|| bad(f("mask.counts"), "is not a list of run lengths"))?
            .iter()
            .map(Value::as_u64)
            .collect::<Option<_>>()
            .ok_or_else(|| {
                bad(
                    f("mask.counts"),
                    "holds something other than non-negative integers",
                )
            })?;
        let pixels = rle_decode(&counts, height, width).map_err(|e| bad(f("mask.counts"), &e))?;
        let bbox = match m.get("box") {
            None | Some(Value::Null) => tight_bbox(&pixels, width, height),
            Some(b) => {
                let nums: Option<Vec<f32>> = b.as_array().filter(|a| a.len() == 4).and_then(|a| {
                    a.iter()
                        .map(|x| x.as_f64().filter(|x| x.is_finite()).map(|x| x as f32))
                        .collect()
                });
                let nums =
                    nums.ok_or_else(|| bad(f("box"), "is not four numbers [x0, y0, x1, y1]"))?;
                [nums[0], nums[1], nums[2], nums[3]]
            }
        };
        masks.push(Mask {
            label,
            score,
            bbox,
            width,
            height,
            pixels,
        });
    }
    Ok(masks)
}

/// Decodes an uncompressed COCO run-length encoding: run lengths alternating between 0s and 1s,
/// starting with 0s, over the pixels in column-major order (down each column, left to right),
/// into a row-major pixel list. The runs must cover exactly `height * width` pixels.
pub fn rle_decode(counts: &[u64], height: u32, width: u32) -> Result<Vec<bool>, String> {
    let (h, w) = (height as u64, width as u64);
    let total = h * w;
    let sum = counts
        .iter()
        .try_fold(0u64, |s, &c| s.checked_add(c))
        .ok_or("run lengths overflow")?;
    if sum != total {
        return Err(format!(
            "run lengths add up to {sum} pixels, but a {height}x{width} mask has {total}"
        ));
    }
    let mut pixels = vec![false; total as usize];
    let mut k = 0u64;
    for (run, &c) in counts.iter().enumerate() {
        let on = run % 2 == 1;
        if on {
            for j in k..k + c {
                let (x, y) = (j / h, j % h);
                pixels[(y * w + x) as usize] = true;
            }
        }
        k += c;
    }
    Ok(pixels)
}

/// Paints masks into a label image (row-major, [`NONE`] where no mask is), so the semantic map
/// takes either segmenter's output: where masks overlap the highest score wins (the earlier mask
/// on a tie); masks whose label `label_index` does not know, or whose size is not
/// `width` x `height`, are skipped.
pub fn labels_from_masks(
    masks: &[Mask],
    width: u32,
    height: u32,
    label_index: &dyn Fn(&str) -> Option<u16>,
) -> Vec<u16> {
    let n = (width as usize) * (height as usize);
    let mut out = vec![NONE; n];
    let mut order: Vec<(usize, u16)> = masks
        .iter()
        .enumerate()
        .filter(|(_, m)| m.width == width && m.height == height && m.pixels.len() == n)
        .filter_map(|(i, m)| label_index(&m.label).map(|l| (i, l)))
        .filter(|&(_, l)| l != NONE)
        .collect();
    // Stable sort: best score first, earlier mask first on a tie; then the first to claim a
    // pixel keeps it.
    order.sort_by(|a, b| masks[b.0].score.total_cmp(&masks[a.0].score));
    let mut taken = vec![false; n];
    for (i, label) in order {
        for (k, &p) in masks[i].pixels.iter().enumerate() {
            if p && !taken[k] {
                taken[k] = true;
                out[k] = label;
            }
        }
    }
    out
}
