//! Simulated RGB-D camera: a pinhole depth image with per-pixel scene labels, rendered from the
//! 2.5D [`Scene`] by casting one horizontal ray per image column and intersecting each pixel's
//! elevation with what the ray meets (front faces, the tops of things lower than the camera,
//! the floor, and a ceiling on top of the walls, so that rays looking up return too, as they
//! do indoors).
//!
//! The simulator has no photo-realistic RGB: [`to_rgb`] paints the label image with a fixed
//! palette shaded by depth, which is what segmentation servers are sent in simulation.

use image::{Rgb, RgbImage};
use mllm_search_sim::robot::Pose;
use rand::RngExt;
use rand::rngs::ChaCha8Rng;

use crate::scene::{self, Hit, NONE, PERSON_RADIUS, Scene, WALL_HEIGHT};

/// Height of the camera's optical centre above the floor, metres (a camera on a mast of a
/// Jackal-sized robot, at about the height of a table top and a seated person's face).
pub const CAMERA_HEIGHT: f64 = 1.0;
/// Largest z-depth the camera reports, metres (beyond it pixels have no return, as with a
/// structured-light or stereo depth camera).
pub const MAX_RANGE: f64 = 6.0;
/// Smallest z-depth the camera reports, metres (nearer surfaces give no return).
pub const MIN_RANGE: f64 = 0.1;

/// Pinhole intrinsics in pixels: what back-projection needs to turn a depth pixel into a point.
///
/// The camera looks along the robot's heading with no pitch or roll; image x grows to the
/// right, image y downwards (row 0 is the top of the image), and pixel (u, v) is centred at
/// (u + 0.5, v + 0.5).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CameraIntrinsics {
    /// Image width, pixels.
    pub width: usize,
    /// Image height, pixels.
    pub height: usize,
    /// Focal length along x, pixels.
    pub fx: f64,
    /// Focal length along y, pixels.
    pub fy: f64,
    /// Principal point x, pixels from the left edge.
    pub cx: f64,
    /// Principal point y, pixels from the top edge.
    pub cy: f64,
}

impl Default for CameraIntrinsics {
    /// A 160 x 120 camera with a 90 degree horizontal field of view (fx = fy = 80 px, so the
    /// vertical field of view is 2 atan(60/80) = 73.7 degrees) and the principal point at the
    /// image centre: small enough to render and integrate hundreds of frames in a test.
    fn default() -> CameraIntrinsics {
        let (width, height) = (160usize, 120usize);
        let fx = (width as f64 / 2.0) / (45f64.to_radians()).tan();
        CameraIntrinsics {
            width,
            height,
            fx,
            fy: fx,
            cx: width as f64 / 2.0,
            cy: height as f64 / 2.0,
        }
    }
}

impl CameraIntrinsics {
    /// Normalised image coordinates (x right, y down, at unit z-depth) of the centre of pixel
    /// (u, v).
    pub fn normalised(&self, u: usize, v: usize) -> (f64, f64) {
        (
            (u as f64 + 0.5 - self.cx) / self.fx,
            (v as f64 + 0.5 - self.cy) / self.fy,
        )
    }
}

/// Sensor noise of the simulated camera, so that mapping is tested on imperfect data.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct DepthNoise {
    /// Standard deviation of the depth error per metre of depth (Gaussian, proportional to the
    /// distance as for stereo and structured-light sensors).
    pub sd_per_m: f64,
    /// Probability that a pixel's label is replaced by [`NONE`] (a segmentation miss).
    pub label_flip: f64,
}

impl Default for DepthNoise {
    /// 0.01 m of depth noise per metre and 2% of labels lost.
    fn default() -> DepthNoise {
        DepthNoise {
            sd_per_m: 0.01,
            label_flip: 0.02,
        }
    }
}

impl DepthNoise {
    /// No noise at all, for tests that check geometry.
    pub fn none() -> DepthNoise {
        DepthNoise {
            sd_per_m: 0.0,
            label_flip: 0.0,
        }
    }
}

/// One segmented depth image: what S-SLAM integrates.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// Image width, pixels.
    pub width: usize,
    /// Image height, pixels.
    pub height: usize,
    /// Row-major from the top row: z-depth in metres along the optical axis (not the range
    /// along the pixel's ray); 0 means no return.
    pub depth: Vec<f32>,
    /// Row-major from the top row: label index into [`Scene::labels`], [`NONE`] for floor,
    /// ceiling, no return or a lost label.
    pub labels: Vec<u16>,
    /// Pose of the robot (and camera) when the frame was taken.
    pub pose: Pose,
}

impl Frame {
    /// Depth of pixel (u, v), metres (0 = no return).
    pub fn depth_at(&self, u: usize, v: usize) -> f32 {
        self.depth[v * self.width + u]
    }

    /// Label of pixel (u, v).
    pub fn label_at(&self, u: usize, v: usize) -> u16 {
        self.labels[v * self.width + u]
    }
}

/// What one pixel's ray meets: in-plane distance and label, or `None` for no return.
fn pixel_hit(
    scene: &Scene,
    hits: &[Hit],
    origin: (f64, f64),
    dir: (f64, f64),
    tan_e: f64,
    max_d: f64,
    people: &[(f64, f64)],
) -> Option<(f64, u16)> {
    let down = tan_e < 0.0;
    // Where the ray meets the floor or, going up, the ceiling on top of the walls.
    let d_plane = if down {
        CAMERA_HEIGHT / -tan_e
    } else if tan_e > 0.0 {
        (WALL_HEIGHT - CAMERA_HEIGHT) / tan_e
    } else {
        f64::INFINITY
    };
    for (i, h) in hits.iter().enumerate() {
        if d_plane < h.distance {
            break;
        }
        let z = CAMERA_HEIGHT + tan_e * h.distance;
        let top = h.occupant.top;
        if z <= top {
            return Some((h.distance, h.occupant.label));
        }
        // Above its front face: a downward ray may still come down onto its top.
        if down && top < CAMERA_HEIGHT {
            let d_top = (CAMERA_HEIGHT - top) / -tan_e;
            let next = hits.get(i + 1).map_or(f64::INFINITY, |n| n.distance);
            if d_top < next && d_top <= max_d {
                let (px, py) = (origin.0 + dir.0 * d_top, origin.1 + dir.1 * d_top);
                let inside = if h.occupant.label == scene::PERSON && h.occupant.object.is_none() {
                    people
                        .iter()
                        .any(|&(qx, qy)| (px - qx).hypot(py - qy) <= PERSON_RADIUS)
                } else {
                    scene.at(px, py).is_some_and(|o| {
                        o.label == h.occupant.label && o.object == h.occupant.object
                    })
                };
                if inside {
                    return Some((d_top, h.occupant.label));
                }
            }
        }
    }
    if d_plane <= max_d && !scene.outside(origin.0 + dir.0 * d_plane, origin.1 + dir.1 * d_plane) {
        return Some((d_plane, NONE));
    }
    None
}

/// Standard normal sample (Box-Muller; rand_distr is not a dependency).
fn gaussian(rng: &mut ChaCha8Rng) -> f64 {
    let u1: f64 = rng.random::<f64>().max(1e-12);
    let u2: f64 = rng.random::<f64>();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// Renders the depth and label image seen from `pose` with people standing at `people`: one
/// horizontal [`scene::cast`] per column at the column's bearing; per pixel the first hit whose
/// height interval [0, top] contains the ray's height there (or whose top the ray comes down
/// onto), else the floor if the ray points down and reaches it, or the ceiling at
/// [`WALL_HEIGHT`] if it points up (both label [`NONE`]), else no return (nothing within range,
/// or the camera inside something: a hit nearer than [`MIN_RANGE`]). Depth is z-depth, kept
/// only between [`MIN_RANGE`] and [`MAX_RANGE`], with Gaussian noise of `noise.sd_per_m` per
/// metre; labels are lost with probability `noise.label_flip`.
pub fn render(
    scene: &Scene,
    pose: Pose,
    people: &[(f64, f64)],
    intrinsics: &CameraIntrinsics,
    noise: &DepthNoise,
    rng: &mut ChaCha8Rng,
) -> Frame {
    let (w, h) = (intrinsics.width, intrinsics.height);
    let mut depth = vec![0f32; w * h];
    let mut labels = vec![NONE; w * h];
    for u in 0..w {
        let (xn, _) = intrinsics.normalised(u, 0);
        // Image x is to the right, bearings grow to the left (counter-clockwise).
        let bearing = pose.theta - xn.atan();
        let dir = (bearing.cos(), bearing.sin());
        // In-plane distance per metre of z-depth along this column.
        let stretch = (1.0 + xn * xn).sqrt();
        let max_d = MAX_RANGE * stretch;
        let hits = scene::cast(scene, pose.x, pose.y, bearing, max_d, people);
        for v in 0..h {
            let (_, yn) = intrinsics.normalised(u, v);
            let tan_e = -yn / stretch;
            let Some((d, label)) =
                pixel_hit(scene, &hits, (pose.x, pose.y), dir, tan_e, max_d, people)
            else {
                continue;
            };
            let mut z = d / stretch;
            if !(MIN_RANGE..=MAX_RANGE).contains(&z) {
                continue;
            }
            if noise.sd_per_m > 0.0 {
                z += gaussian(rng) * noise.sd_per_m * z;
                if z <= 0.0 {
                    continue;
                }
            }
            let k = v * w + u;
            depth[k] = z as f32;
            labels[k] = if label != NONE
                && noise.label_flip > 0.0
                && rng.random::<f64>() < noise.label_flip
            {
                NONE
            } else {
                label
            };
        }
    }
    Frame {
        width: w,
        height: h,
        depth,
        labels,
        pose,
    }
}

/// Fixed palette of label colours (index = label), walls first.
const PALETTE: [[u8; 3]; 20] = [
    [120, 120, 120],
    [230, 60, 60],
    [60, 120, 230],
    [60, 180, 75],
    [245, 130, 48],
    [145, 30, 180],
    [70, 240, 240],
    [240, 50, 230],
    [210, 245, 60],
    [250, 190, 212],
    [0, 128, 128],
    [220, 190, 255],
    [170, 110, 40],
    [255, 250, 200],
    [128, 0, 0],
    [170, 255, 195],
    [128, 128, 0],
    [255, 215, 180],
    [0, 0, 128],
    [255, 225, 25],
];

/// Colour of label index `label` in camera pictures and semantic maps (cycling a fixed
/// palette; index 0, walls, is grey).
pub fn label_color(label: u16) -> [u8; 3] {
    PALETTE[label as usize % PALETTE.len()]
}

/// A stand-in colour image of a frame, since the simulator has no photo-realistic RGB: each
/// label's palette colour ([`label_color`]) shaded darker with depth, the floor light grey
/// shaded the same way, pixels with no return black. `_scene` is where the label names live
/// (kept for a future textured renderer).
pub fn to_rgb(frame: &Frame, _scene: &Scene) -> RgbImage {
    RgbImage::from_fn(frame.width as u32, frame.height as u32, |u, v| {
        let k = v as usize * frame.width + u as usize;
        let d = frame.depth[k] as f64;
        if d <= 0.0 {
            return Rgb([0, 0, 0]);
        }
        let base = if frame.labels[k] == NONE {
            [200, 200, 190]
        } else {
            label_color(frame.labels[k])
        };
        let shade = 1.0 - 0.6 * (d / MAX_RANGE).clamp(0.0, 1.0);
        Rgb(base.map(|c| (c as f64 * shade).round() as u8))
    })
}
