//! S-SLAM (section IV-A-1 of the paper): segmented depth frames are back-projected with the
//! pinhole model into labelled 3D points, the points vote into voxels (grid cell x height bin x
//! label), and the voxels are summed over height into a 2D semantic map M_sem, from which object
//! instances are cut as connected components.
//!
//! The map follows moving objects ("existing objects that have changed locations"): every
//! depth return also traces the free space between the camera and the return (the 2D cells
//! the ray crosses, exactly, and in each the height bins the ray spans there) and takes one
//! vote away from every labelled voxel it passed through. A voxel's evidence for a label is
//! thus a running count of hits minus misses that never goes below zero (clamped at each
//! update, so misses collected before an object arrives do not hide it). Three details keep
//! static things from being worn away:
//! - the trace stops one cell plus about two noise standard deviations short of a return, so
//!   that noisy returns from one surface do not erase each other (floor returns, which have no
//!   surface to spare, are traced up to the noise only, which is what clears the floor-level
//!   bin where a person stood);
//! - a ray clears a voxel only if it passes below the highest point seen in it, so rays that
//!   skim over a bed's top or a 2 cm rug in the same 10 cm bin leave them alone;
//! - pixels without a return clear nothing (out of range, too close, or a dropout).

use std::collections::HashMap;
use std::io::Cursor;

use image::{Rgb, RgbImage};
use mllm_search_map::GridGeometry;
use serde::{Deserialize, Serialize};
use serde_json::json;

use crate::depth_camera::{CAMERA_HEIGHT, CameraIntrinsics, Frame, label_color};
use crate::scene::NONE;

/// Default height of a voxel, metres.
pub const VOXEL_Z: f64 = 0.1;
/// Default top of the voxel grid, metres (the walls' height).
pub const MAX_Z: f64 = 2.5;
/// Default least summed evidence for a cell to carry a label in [`SemanticMap::label_map`]:
/// three points, so that a single stray point (depth noise at an edge) labels nothing.
pub const MIN_EVIDENCE: f32 = 3.0;

/// Default least size of an instance in [`SemanticMap::to_json`], cells (0.025 m^2 at 0.05 m):
/// smaller components are noise or slivers of an object seen past an edge.
pub const MIN_INSTANCE_CELLS: usize = 10;

/// One object instance cut from the semantic map: what region and waypoint planners assign
/// to regions (O_r) and show the MLLM.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ObjectInstance {
    /// Label name.
    pub label: String,
    /// Mean of its cells' centres, world metres.
    pub centroid: (f64, f64),
    /// Bounding box of its cells, world metres: xmin, ymin, xmax, ymax.
    pub bbox: [f64; 4],
    /// Number of grid cells.
    pub cells: usize,
    /// Highest point seen in its voxels with evidence, metres.
    pub height: f64,
}

/// Evidence of one label over the height bins of one cell.
#[derive(Clone, Debug)]
struct Column {
    label: u16,
    evidence: Vec<u16>,
    /// Per bin, the highest hit seen in it as a fraction of the bin (0..=255): a ray passing
    /// above it says nothing about the voxel (a rug's 2 cm in a 10 cm bin, a bed's top).
    top: Vec<u8>,
}

/// The semantic map being built: voxel evidence per label, kept sparse (only cells that ever
/// held a labelled point store anything).
#[derive(Clone, Debug)]
pub struct SemanticMap {
    /// Grid the map is drawn on (normally the occupancy grid's).
    pub geometry: GridGeometry,
    /// Label names, indexed by the frames' label values.
    pub labels: Vec<String>,
    /// Height of a voxel, metres.
    pub voxel_z: f64,
    /// Top of the voxel grid, metres; points above it are dropped.
    pub max_z: f64,
    /// Least summed evidence of a label in a cell for [`SemanticMap::label_map`].
    pub min_evidence: f32,
    /// Free-space tracing stops this far short of a return, per metre of range, on top of one
    /// cell: about two standard deviations of the default depth noise (0.01 m per m), so that
    /// noisy returns from one surface do not erase each other.
    pub free_margin_per_m: f64,
    /// Whether returns clear the labelled voxels their rays crossed (on by default; off gives
    /// raw hit counts, for a static scene or for measuring what the camera saw).
    pub clear_free_space: bool,
    /// Least cells of an instance written by [`SemanticMap::to_json`].
    pub min_instance_cells: usize,
    bins: usize,
    columns: HashMap<usize, Vec<Column>>,
    /// Per cell, bit b set if some label has evidence in height bin b (skips the map look-up
    /// for the many cells free-space rays cross).
    occupied: Vec<u64>,
    observations: Vec<u32>,
    frames: usize,
}

impl SemanticMap {
    /// An empty map over `geometry` for frames labelled with indices into `labels`, with
    /// voxels `voxel_z` tall up to `max_z` (the paper's setting: 0.1 m and 2.5 m; at most 64
    /// bins).
    pub fn new(
        geometry: GridGeometry,
        labels: Vec<String>,
        voxel_z: f64,
        max_z: f64,
    ) -> SemanticMap {
        assert!(
            voxel_z > 0.0 && max_z > 0.0,
            "voxel_z and max_z must be positive"
        );
        let bins = (max_z / voxel_z).round().max(1.0) as usize;
        assert!(bins <= 64, "at most 64 height bins ({bins} asked)");
        SemanticMap {
            geometry,
            labels,
            voxel_z,
            max_z,
            min_evidence: MIN_EVIDENCE,
            free_margin_per_m: 0.02,
            clear_free_space: true,
            min_instance_cells: MIN_INSTANCE_CELLS,
            bins,
            columns: HashMap::new(),
            occupied: vec![0; geometry.len()],
            observations: vec![0; geometry.len()],
            frames: 0,
        }
    }

    /// Number of height bins.
    pub fn bins(&self) -> usize {
        self.bins
    }

    /// Number of frames integrated so far.
    pub fn frames(&self) -> usize {
        self.frames
    }

    /// Per cell (row-major, row 0 at the bottom), how many labelled or floor returns fell in
    /// it (ceiling returns and lost labels above the floor are not counted): which part of the
    /// floor plan the camera has seen.
    pub fn observations(&self) -> &[u32] {
        &self.observations
    }

    /// Adds one frame: every labelled return is back-projected (camera at the frame's pose,
    /// [`CAMERA_HEIGHT`] up, looking along theta) and votes for its label in its voxel; floor,
    /// unlabelled pixels and points off the grid or at or above `max_z` add no vote. Every
    /// return, labelled or not, also takes a vote away from the labelled voxels its ray
    /// crossed before it (see the module documentation), unless `clear_free_space` is off.
    pub fn integrate(&mut self, frame: &Frame, intrinsics: &CameraIntrinsics) {
        assert_eq!(
            (frame.width, frame.height),
            (intrinsics.width, intrinsics.height),
            "frame and intrinsics differ in size"
        );
        let g = self.geometry;
        let pose = frame.pose;
        let (s, c) = pose.theta.sin_cos();
        for v in 0..frame.height {
            for u in 0..frame.width {
                let k = v * frame.width + u;
                let z = frame.depth[k] as f64;
                // No return says nothing (out of range, too close, or a dropout).
                if z <= 0.0 {
                    continue;
                }
                let (xn, yn) = intrinsics.normalised(u, v);
                // Camera frame: x right, y down, z forward; world: forward along theta, left
                // along theta + 90 degrees.
                let (xc, yc) = (xn * z, yn * z);
                let wx = pose.x + c * z + s * xc;
                let wy = pose.y + s * z - c * xc;
                let wz = CAMERA_HEIGHT - yc;
                let d = z * (1.0 + xn * xn).sqrt();
                // A floor return has no surface of its own to spare: trace it up to the noise.
                let floor = frame.labels[k] == NONE && wz < self.voxel_z;
                let margin = if floor { 0.0 } else { g.resolution } + self.free_margin_per_m * d;
                if self.clear_free_space && d > margin {
                    let f = (d - margin) / d;
                    self.trace_free(
                        (pose.x, pose.y, CAMERA_HEIGHT),
                        (
                            pose.x + f * (wx - pose.x),
                            pose.y + f * (wy - pose.y),
                            CAMERA_HEIGHT + f * (wz - CAMERA_HEIGHT),
                        ),
                    );
                }
                let Some((cx, cy)) = g.world_to_cell(wx, wy) else {
                    continue;
                };
                let cell = g.index(cx, cy);
                let label = frame.labels[k];
                if floor || (label != NONE && wz < self.max_z) {
                    self.observations[cell] = self.observations[cell].saturating_add(1);
                }
                if label == NONE || (label as usize) >= self.labels.len() || wz >= self.max_z {
                    continue;
                }
                let bin = ((wz.max(0.0) / self.voxel_z) as usize).min(self.bins - 1);
                let frac = (wz.max(0.0) / self.voxel_z - bin as f64).clamp(0.0, 1.0);
                self.add_hit(cell, bin, label, (frac * 255.0).ceil() as u8);
            }
        }
        self.frames += 1;
    }

    fn add_hit(&mut self, cell: usize, bin: usize, label: u16, top: u8) {
        let bins = self.bins;
        let cols = self.columns.entry(cell).or_default();
        let col = match cols.iter().position(|c| c.label == label) {
            Some(i) => &mut cols[i],
            None => {
                cols.push(Column {
                    label,
                    evidence: vec![0; bins],
                    top: vec![0; bins],
                });
                cols.last_mut().expect("just pushed")
            }
        };
        col.evidence[bin] = col.evidence[bin].saturating_add(1);
        col.top[bin] = col.top[bin].max(top);
        self.occupied[cell] |= 1 << bin;
    }

    /// One miss for every labelled voxel on the segment a-b (world x, y, z), cells visited
    /// exactly (Amanatides-Woo), every height bin the segment spans inside a cell; the part
    /// above `max_z` is cut off first.
    fn trace_free(&mut self, a: (f64, f64, f64), mut b: (f64, f64, f64)) {
        let g = self.geometry;
        if a.2 >= self.max_z {
            return;
        }
        if b.2 > self.max_z {
            let f = (self.max_z - a.2) / (b.2 - a.2);
            b = (a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1), self.max_z);
        }
        let (fx0, fy0) = g.world_to_cell_f(a.0, a.1);
        let (fx1, fy1) = g.world_to_cell_f(b.0, b.1);
        let (dx, dy) = (fx1 - fx0, fy1 - fy0);
        let (mut ix, mut iy) = (fx0.floor() as i64, fy0.floor() as i64);
        let step_x = if dx > 0.0 { 1 } else { -1 };
        let step_y = if dy > 0.0 { 1 } else { -1 };
        let t_delta_x = if dx != 0.0 {
            1.0 / dx.abs()
        } else {
            f64::INFINITY
        };
        let t_delta_y = if dy != 0.0 {
            1.0 / dy.abs()
        } else {
            f64::INFINITY
        };
        let mut t_max_x = if dx > 0.0 {
            (ix as f64 + 1.0 - fx0) / dx
        } else if dx < 0.0 {
            (fx0 - ix as f64) / -dx
        } else {
            f64::INFINITY
        };
        let mut t_max_y = if dy > 0.0 {
            (iy as f64 + 1.0 - fy0) / dy
        } else if dy < 0.0 {
            (fy0 - iy as f64) / -dy
        } else {
            f64::INFINITY
        };
        let mut t = 0.0;
        loop {
            let t_next = t_max_x.min(t_max_y).min(1.0);
            if ix < 0 || iy < 0 || ix as usize >= g.width || iy as usize >= g.height {
                break;
            }
            let cell = g.index(ix as usize, iy as usize);
            if self.occupied[cell] != 0 {
                let (h0, h1) = (a.2 + t * (b.2 - a.2), a.2 + t_next * (b.2 - a.2));
                self.miss(cell, h0.min(h1), h0.max(h1));
            }
            if t_next >= 1.0 {
                break;
            }
            if t_max_x < t_max_y {
                ix += step_x;
                t = t_max_x;
                t_max_x += t_delta_x;
            } else {
                iy += step_y;
                t = t_max_y;
                t_max_y += t_delta_y;
            }
        }
    }

    /// One miss in `cell` for the bins spanning heights lo..=hi, in each voxel whose highest
    /// hit the ray passed below.
    fn miss(&mut self, cell: usize, lo: f64, hi: f64) {
        if hi < 0.0 || lo >= self.max_z {
            return;
        }
        let b0 = ((lo.max(0.0) / self.voxel_z) as usize).min(self.bins - 1);
        let b1 = ((hi.max(0.0) / self.voxel_z) as usize).min(self.bins - 1);
        let span: u64 = if b1 - b0 >= 63 {
            u64::MAX
        } else {
            ((1u64 << (b1 - b0 + 1)) - 1) << b0
        };
        if self.occupied[cell] & span == 0 {
            return;
        }
        let Some(cols) = self.columns.get_mut(&cell) else {
            return;
        };
        let mut still = 0u64;
        let vz = self.voxel_z;
        for col in cols.iter_mut() {
            for b in b0..=b1 {
                if col.evidence[b] == 0 || lo >= (b as f64 + col.top[b] as f64 / 255.0) * vz {
                    continue;
                }
                col.evidence[b] -= 1;
                if col.evidence[b] == 0 {
                    col.top[b] = 0;
                }
            }
        }
        cols.retain(|c| c.evidence.iter().any(|&e| e > 0));
        for col in cols.iter() {
            for (b, &e) in col.evidence.iter().enumerate() {
                if e > 0 {
                    still |= 1 << b;
                }
            }
        }
        self.occupied[cell] = still;
        if cols.is_empty() {
            self.columns.remove(&cell);
        }
    }

    /// Index of a label name, if known.
    pub fn label_index(&self, name: &str) -> Option<u16> {
        self.labels.iter().position(|l| l == name).map(|i| i as u16)
    }

    /// Evidence of a label in one voxel (cell index, height bin), for tests and inspection.
    pub fn voxel(&self, cell: usize, bin: usize, label: u16) -> u16 {
        self.columns
            .get(&cell)
            .and_then(|cols| cols.iter().find(|c| c.label == label))
            .map_or(0, |c| c.evidence.get(bin).copied().unwrap_or(0))
    }

    /// The paper's "summed over height": per cell (row-major, row 0 at the bottom) the sum of
    /// the label's evidence over all height bins.
    pub fn layer(&self, label: u16) -> Vec<f32> {
        let mut out = vec![0f32; self.geometry.len()];
        for (&cell, cols) in &self.columns {
            if let Some(c) = cols.iter().find(|c| c.label == label) {
                out[cell] = c.evidence.iter().map(|&e| e as f32).sum();
            }
        }
        out
    }

    /// The 2D semantic map M_sem: per cell (row-major, row 0 at the bottom) the label with the
    /// largest evidence summed over height among those with at least `min_evidence`
    /// ([`MIN_EVIDENCE`] = 3 points by default), else [`NONE`]. Walls give way: a cell is
    /// "wall" only if no other label reaches `min_evidence` there, since things on or in walls
    /// (paintings, elevator doors, a TV) are a few cells thick and would be outvoted by the
    /// wall above them in the sum over height, while walls are the occupancy map's business.
    pub fn label_map(&self) -> Vec<u16> {
        let wall = self.label_index("wall");
        let mut out = vec![NONE; self.geometry.len()];
        for (&cell, cols) in &self.columns {
            let mut best = (NONE, 0f32);
            for c in cols {
                let sum: f32 = c.evidence.iter().map(|&e| e as f32).sum();
                if sum < self.min_evidence {
                    continue;
                }
                let better = match (
                    Some(c.label) == wall,
                    best.0 != NONE && Some(best.0) == wall,
                ) {
                    (false, true) => true,
                    (true, false) => best.0 == NONE,
                    _ => sum > best.1,
                };
                if better {
                    best = (c.label, sum);
                }
            }
            out[cell] = best.0;
        }
        out
    }

    /// Object instances: 8-connected components of each label's cells in
    /// [`SemanticMap::label_map`] with at least `min_cells` cells, walls and people left out
    /// (they are not objects the planners reason about), in row-major order of first cell.
    pub fn instances(&self, min_cells: usize) -> Vec<ObjectInstance> {
        let g = self.geometry;
        let map = self.label_map();
        let skip: Vec<bool> = self
            .labels
            .iter()
            .map(|l| l == "wall" || l == "person")
            .collect();
        let mut seen = vec![false; map.len()];
        let mut out = Vec::new();
        let mut stack = Vec::new();
        let mut cells = Vec::new();
        for start in 0..map.len() {
            let label = map[start];
            if seen[start] || label == NONE || skip.get(label as usize).copied().unwrap_or(true) {
                continue;
            }
            cells.clear();
            seen[start] = true;
            stack.push(start);
            while let Some(k) = stack.pop() {
                cells.push(k);
                let (cx, cy) = ((k % g.width) as i64, (k / g.width) as i64);
                for ny in cy - 1..=cy + 1 {
                    for nx in cx - 1..=cx + 1 {
                        if nx < 0 || ny < 0 || nx as usize >= g.width || ny as usize >= g.height {
                            continue;
                        }
                        let n = g.index(nx as usize, ny as usize);
                        if !seen[n] && map[n] == label {
                            seen[n] = true;
                            stack.push(n);
                        }
                    }
                }
            }
            if cells.len() < min_cells {
                continue;
            }
            let (mut sx, mut sy) = (0.0, 0.0);
            let mut bbox = [
                f64::INFINITY,
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::NEG_INFINITY,
            ];
            let mut top = 0f64;
            for &k in &cells {
                let (x, y) = g.cell_to_world(k % g.width, k / g.width);
                sx += x;
                sy += y;
                bbox = [
                    bbox[0].min(x),
                    bbox[1].min(y),
                    bbox[2].max(x),
                    bbox[3].max(y),
                ];
                if let Some(col) = self
                    .columns
                    .get(&k)
                    .and_then(|cols| cols.iter().find(|c| c.label == label))
                    && let Some(b) = col.evidence.iter().rposition(|&e| e > 0)
                {
                    top = top.max((b as f64 + col.top[b] as f64 / 255.0) * self.voxel_z);
                }
            }
            let n = cells.len() as f64;
            let h = g.resolution / 2.0;
            out.push(ObjectInstance {
                label: self.labels[label as usize].clone(),
                centroid: (sx / n, sy / n),
                bbox: [bbox[0] - h, bbox[1] - h, bbox[2] + h, bbox[3] + h],
                cells: cells.len(),
                height: top,
            });
        }
        out
    }

    /// The map as JSON for other tools: labels, grid geometry, voxel settings and the object
    /// instances of at least `min_instance_cells` cells.
    pub fn to_json(&self) -> serde_json::Value {
        json!({
            "labels": self.labels,
            "geometry": self.geometry,
            "voxel_z": self.voxel_z,
            "max_z": self.max_z,
            "min_evidence": self.min_evidence,
            "min_instance_cells": self.min_instance_cells,
            "frames": self.frames,
            "instances": self.instances(self.min_instance_cells),
        })
    }

    /// A PNG picture of [`SemanticMap::label_map`]: one palette colour per label
    /// ([`label_color`]), walls dark grey, cells the camera saw without a label white, unseen
    /// cells light grey; a legend of the labels present (bitmap font, upper case) on the right.
    pub fn render_png(&self) -> Vec<u8> {
        let g = self.geometry;
        let map = self.label_map();
        let scale = (600 / g.width.max(g.height).max(1)).clamp(1, 8) as u32;
        let wall = self.label_index("wall");
        let color = |l: u16| -> Rgb<u8> {
            if Some(l) == wall {
                Rgb([60, 60, 60])
            } else {
                Rgb(label_color(l))
            }
        };
        let mut present: Vec<u16> = map.iter().copied().filter(|&l| l != NONE).collect();
        present.sort_unstable();
        present.dedup();
        // Legend layout: rows of 2x-scaled text, as many columns as needed to fit the height.
        let (map_w, map_h) = (g.width as u32 * scale, g.height as u32 * scale);
        let row_h = 20u32;
        let rows_per_col = ((map_h.max(200) - 10) / row_h).max(1);
        let ncols = (present.len() as u32).div_ceil(rows_per_col).max(1);
        let max_chars = present
            .iter()
            .map(|&l| self.labels[l as usize].chars().count())
            .max()
            .unwrap_or(0) as u32;
        let col_w = 30 + max_chars * 12 + 10;
        let (img_w, img_h) = (map_w + 10 + ncols * col_w, map_h.max(200));
        let mut img = RgbImage::from_pixel(img_w, img_h, Rgb([255, 255, 255]));
        for cy in 0..g.height {
            for cx in 0..g.width {
                let k = g.index(cx, cy);
                let px = match map[k] {
                    NONE if self.observations[k] == 0 => Rgb([205, 205, 205]),
                    NONE => Rgb([255, 255, 255]),
                    l => color(l),
                };
                // Row 0 of the grid is the bottom of the picture.
                let y0 = (g.height - 1 - cy) as u32 * scale;
                for dy in 0..scale {
                    for dx in 0..scale {
                        img.put_pixel(cx as u32 * scale + dx, y0 + dy, px);
                    }
                }
            }
        }
        for (i, &l) in present.iter().enumerate() {
            let (col, row) = (i as u32 / rows_per_col, i as u32 % rows_per_col);
            let (x, y) = (map_w + 10 + col * col_w, 5 + row * row_h);
            for dy in 0..14 {
                for dx in 0..20 {
                    img.put_pixel(x + dx, y + dy, color(l));
                }
            }
            draw_text(
                &mut img,
                x + 26,
                y,
                2,
                &self.labels[l as usize],
                Rgb([20, 20, 20]),
            );
        }
        let mut buf = Vec::new();
        image::DynamicImage::ImageRgb8(img)
            .write_to(&mut Cursor::new(&mut buf), image::ImageFormat::Png)
            .expect("PNG encoding to memory cannot fail");
        buf
    }
}

/// 5 x 7 bitmap glyphs (upper case, digits, a little punctuation): the legend needs text and
/// the crate has no font dependency.
const GLYPHS: &[(char, [&str; 7])] = &[
    (
        'A',
        [
            ".###.", "#...#", "#...#", "#####", "#...#", "#...#", "#...#",
        ],
    ),
    (
        'B',
        [
            "####.", "#...#", "#...#", "####.", "#...#", "#...#", "####.",
        ],
    ),
    (
        'C',
        [
            ".###.", "#...#", "#....", "#....", "#....", "#...#", ".###.",
        ],
    ),
    (
        'D',
        [
            "####.", "#...#", "#...#", "#...#", "#...#", "#...#", "####.",
        ],
    ),
    (
        'E',
        [
            "#####", "#....", "#....", "####.", "#....", "#....", "#####",
        ],
    ),
    (
        'F',
        [
            "#####", "#....", "#....", "####.", "#....", "#....", "#....",
        ],
    ),
    (
        'G',
        [
            ".###.", "#...#", "#....", "#.###", "#...#", "#...#", ".####",
        ],
    ),
    (
        'H',
        [
            "#...#", "#...#", "#...#", "#####", "#...#", "#...#", "#...#",
        ],
    ),
    (
        'I',
        [
            ".###.", "..#..", "..#..", "..#..", "..#..", "..#..", ".###.",
        ],
    ),
    (
        'J',
        [
            "..###", "...#.", "...#.", "...#.", "...#.", "#..#.", ".##..",
        ],
    ),
    (
        'K',
        [
            "#...#", "#..#.", "#.#..", "##...", "#.#..", "#..#.", "#...#",
        ],
    ),
    (
        'L',
        [
            "#....", "#....", "#....", "#....", "#....", "#....", "#####",
        ],
    ),
    (
        'M',
        [
            "#...#", "##.##", "#.#.#", "#.#.#", "#...#", "#...#", "#...#",
        ],
    ),
    (
        'N',
        [
            "#...#", "#...#", "##..#", "#.#.#", "#..##", "#...#", "#...#",
        ],
    ),
    (
        'O',
        [
            ".###.", "#...#", "#...#", "#...#", "#...#", "#...#", ".###.",
        ],
    ),
    (
        'P',
        [
            "####.", "#...#", "#...#", "####.", "#....", "#....", "#....",
        ],
    ),
    (
        'Q',
        [
            ".###.", "#...#", "#...#", "#...#", "#.#.#", "#..#.", ".##.#",
        ],
    ),
    (
        'R',
        [
            "####.", "#...#", "#...#", "####.", "#.#..", "#..#.", "#...#",
        ],
    ),
    (
        'S',
        [
            ".####", "#....", "#....", ".###.", "....#", "....#", "####.",
        ],
    ),
    (
        'T',
        [
            "#####", "..#..", "..#..", "..#..", "..#..", "..#..", "..#..",
        ],
    ),
    (
        'U',
        [
            "#...#", "#...#", "#...#", "#...#", "#...#", "#...#", ".###.",
        ],
    ),
    (
        'V',
        [
            "#...#", "#...#", "#...#", "#...#", "#...#", ".#.#.", "..#..",
        ],
    ),
    (
        'W',
        [
            "#...#", "#...#", "#...#", "#.#.#", "#.#.#", "#.#.#", ".#.#.",
        ],
    ),
    (
        'X',
        [
            "#...#", "#...#", ".#.#.", "..#..", ".#.#.", "#...#", "#...#",
        ],
    ),
    (
        'Y',
        [
            "#...#", "#...#", ".#.#.", "..#..", "..#..", "..#..", "..#..",
        ],
    ),
    (
        'Z',
        [
            "#####", "....#", "...#.", "..#..", ".#...", "#....", "#####",
        ],
    ),
    (
        '0',
        [
            ".###.", "#...#", "#..##", "#.#.#", "##..#", "#...#", ".###.",
        ],
    ),
    (
        '1',
        [
            "..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###.",
        ],
    ),
    (
        '2',
        [
            ".###.", "#...#", "....#", "...#.", "..#..", ".#...", "#####",
        ],
    ),
    (
        '3',
        [
            "#####", "...#.", "..#..", "...#.", "....#", "#...#", ".###.",
        ],
    ),
    (
        '4',
        [
            "...#.", "..##.", ".#.#.", "#..#.", "#####", "...#.", "...#.",
        ],
    ),
    (
        '5',
        [
            "#####", "#....", "####.", "....#", "....#", "#...#", ".###.",
        ],
    ),
    (
        '6',
        [
            "..##.", ".#...", "#....", "####.", "#...#", "#...#", ".###.",
        ],
    ),
    (
        '7',
        [
            "#####", "....#", "...#.", "..#..", ".#...", ".#...", ".#...",
        ],
    ),
    (
        '8',
        [
            ".###.", "#...#", "#...#", ".###.", "#...#", "#...#", ".###.",
        ],
    ),
    (
        '9',
        [
            ".###.", "#...#", "#...#", ".####", "....#", "...#.", ".##..",
        ],
    ),
    (
        '-',
        [
            ".....", ".....", ".....", "#####", ".....", ".....", ".....",
        ],
    ),
    (
        '_',
        [
            ".....", ".....", ".....", ".....", ".....", ".....", "#####",
        ],
    ),
    (
        '.',
        [
            ".....", ".....", ".....", ".....", ".....", ".##..", ".##..",
        ],
    ),
    (
        '/',
        [
            "....#", "...#.", "...#.", "..#..", ".#...", ".#...", "#....",
        ],
    ),
    (
        '?',
        [
            ".###.", "#...#", "....#", "...#.", "..#..", ".....", "..#..",
        ],
    ),
];

/// Draws `text` upper-cased with the 5 x 7 glyphs at `scale` pixels per dot, top-left at (x, y);
/// spaces advance, unknown characters draw as '?', pixels off the image are skipped.
fn draw_text(img: &mut RgbImage, x: u32, y: u32, scale: u32, text: &str, color: Rgb<u8>) {
    let mut pen = x;
    for ch in text.chars().flat_map(char::to_uppercase) {
        if ch != ' ' {
            let glyph = GLYPHS
                .iter()
                .find(|(c, _)| *c == ch)
                .or_else(|| GLYPHS.iter().find(|(c, _)| *c == '?'))
                .map(|(_, g)| g)
                .expect("'?' glyph exists");
            for (gy, row) in glyph.iter().enumerate() {
                for (gx, b) in row.bytes().enumerate() {
                    if b != b'#' {
                        continue;
                    }
                    for dy in 0..scale {
                        for dx in 0..scale {
                            let (px, py) =
                                (pen + gx as u32 * scale + dx, y + gy as u32 * scale + dy);
                            if px < img.width() && py < img.height() {
                                img.put_pixel(px, py, color);
                            }
                        }
                    }
                }
            }
        }
        pen += 6 * scale;
    }
}
