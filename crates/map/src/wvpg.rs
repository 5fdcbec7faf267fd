//! Waypoint Visual Prompt Generation (WVPG): the waypoint map M_wp as a PNG, the image the MLLM
//! sees. Numbered markers ("1", "2", ...) sit on the occupancy map with the graph's edges,
//! region labels L_r, a legend and a scale bar. The font is embedded (DejaVu), so the picture is
//! the same on every machine.
//!
//! The image is laid out for its final size (default 1024 px on the longest side, what vision
//! models are given), not drawn large and shrunk, so that text stays crisp.

use ab_glyph::{FontRef, PxScale};
use image::{Rgb, RgbImage};
use imageproc::drawing::{
    draw_filled_circle_mut, draw_filled_rect_mut, draw_hollow_circle_mut, draw_line_segment_mut,
    draw_text_mut, text_size,
};
use imageproc::rect::Rect;

use crate::grid::{Cell, OccupancyGrid};
use crate::tmg::WaypointGraph;

/// Options of the rendered waypoint map.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderOptions {
    /// Longest side of the image, pixels.
    pub max_side: u32,
    /// Title line at the top (e.g. the environment name).
    pub title: String,
    /// Whether to draw the graph's edges.
    pub edges: bool,
}

impl Default for RenderOptions {
    fn default() -> RenderOptions {
        RenderOptions {
            max_side: 1024,
            title: String::new(),
            edges: true,
        }
    }
}

/// Region fill colours: light, distinct hues that keep black walls and dark markers readable.
const PALETTE: [[u8; 3]; 16] = [
    [255, 179, 186],
    [255, 223, 186],
    [255, 255, 166],
    [186, 255, 201],
    [186, 225, 255],
    [214, 190, 255],
    [255, 196, 240],
    [200, 240, 230],
    [240, 210, 170],
    [190, 210, 150],
    [170, 220, 240],
    [250, 170, 140],
    [220, 220, 255],
    [240, 240, 200],
    [160, 230, 190],
    [230, 190, 210],
];

const WALL: Rgb<u8> = Rgb([30, 30, 30]);
const UNKNOWN_PX: Rgb<u8> = Rgb([205, 205, 205]);
const FREE_PX: Rgb<u8> = Rgb([255, 255, 255]);
const EDGE: Rgb<u8> = Rgb([110, 130, 160]);
const MARKER: Rgb<u8> = Rgb([200, 30, 40]);
const TEXT: Rgb<u8> = Rgb([20, 20, 20]);
const WHITE: Rgb<u8> = Rgb([255, 255, 255]);

/// Colour of region `i` on the map and in the legend.
pub fn region_color(i: usize) -> [u8; 3] {
    PALETTE[i % PALETTE.len()]
}

struct Layout {
    /// Pixels per metre.
    scale: f64,
    /// World window [x0, y0, x1, y1] shown.
    window: [f64; 4],
    /// Pixel offset of the map's top-left corner.
    map_origin: (i32, i32),
    /// Map size in pixels.
    map_size: (u32, u32),
    /// Legend box (x, y, w, h).
    legend: (i32, i32, u32, u32),
    image: (u32, u32),
}

fn known_window(grid: &OccupancyGrid) -> [f64; 4] {
    let g = grid.geometry;
    let (mut x0, mut y0, mut x1, mut y1) = (usize::MAX, usize::MAX, 0, 0);
    for cy in 0..g.height {
        for cx in 0..g.width {
            if grid.cell(cx, cy) != Cell::Unknown {
                x0 = x0.min(cx);
                x1 = x1.max(cx);
                y0 = y0.min(cy);
                y1 = y1.max(cy);
            }
        }
    }
    if x0 == usize::MAX {
        let (w, h) = g.extent();
        return [g.origin.x, g.origin.y, g.origin.x + w, g.origin.y + h];
    }
    let m = 0.5;
    let (ax, ay) = g.cell_to_world(x0, y0);
    let (bx, by) = g.cell_to_world(x1, y1);
    let r = g.resolution / 2.0;
    [ax - r - m, ay - r - m, bx + r + m, by + r + m]
}

const PAD: i32 = 8;
const LEGEND_ROW: u32 = 18;

/// Legend columns for a landscape map: three, more when there are many regions.
fn legend_columns(n_regions: usize) -> usize {
    n_regions.div_ceil(8).clamp(3, 6)
}
const TITLE_H: i32 = 26;

fn layout(window: [f64; 4], n_regions: usize, max_side: u32) -> Layout {
    let (mw, mh) = (window[2] - window[0], window[3] - window[1]);
    let side = max_side as f64;
    if mh >= mw {
        // Portrait: legend on the right.
        let legend_w = 250.0;
        let scale_h = (side - (2 * PAD + TITLE_H) as f64) / mh;
        let scale_w = (side - legend_w - (3 * PAD) as f64) / mw;
        let scale = scale_h.min(scale_w);
        let (pw, ph) = ((mw * scale).round() as u32, (mh * scale).round() as u32);
        let img_w = pw + legend_w as u32 + 3 * PAD as u32;
        let img_h = ph + 2 * PAD as u32 + TITLE_H as u32;
        Layout {
            scale,
            window,
            map_origin: (PAD, PAD + TITLE_H),
            map_size: (pw, ph),
            legend: (2 * PAD + pw as i32, PAD + TITLE_H, legend_w as u32, ph),
            image: (img_w, img_h),
        }
    } else {
        // Landscape: legend below, regions in columns.
        let cols = legend_columns(n_regions);
        let rows = n_regions.div_ceil(cols).max(1) as u32;
        let legend_h = LEGEND_ROW * rows + 100;
        let scale_w = (side - (2 * PAD) as f64) / mw;
        let scale_h = (side - (3 * PAD + TITLE_H) as f64 - legend_h as f64) / mh;
        let scale = scale_w.min(scale_h);
        let (pw, ph) = ((mw * scale).round() as u32, (mh * scale).round() as u32);
        let img_w = pw + 2 * PAD as u32;
        let img_h = ph + legend_h + 3 * PAD as u32 + TITLE_H as u32;
        Layout {
            scale,
            window,
            map_origin: (PAD, PAD + TITLE_H),
            map_size: (pw, ph),
            legend: (PAD, 2 * PAD + TITLE_H + ph as i32, pw, legend_h),
            image: (img_w, img_h),
        }
    }
}

impl Layout {
    fn to_px(&self, x: f64, y: f64) -> (f32, f32) {
        let px = self.map_origin.0 as f64 + (x - self.window[0]) * self.scale;
        let py = self.map_origin.1 as f64 + (self.window[3] - y) * self.scale;
        (px as f32, py as f32)
    }
}

fn blend(a: [u8; 3], b: [u8; 3], t: f32) -> Rgb<u8> {
    Rgb([0, 1, 2].map(|i| (a[i] as f32 * (1.0 - t) + b[i] as f32 * t).round() as u8))
}

fn text_with_halo(
    img: &mut RgbImage,
    color: Rgb<u8>,
    x: i32,
    y: i32,
    scale: f32,
    font: &FontRef,
    s: &str,
) {
    for (dx, dy) in [
        (-1, -1),
        (0, -1),
        (1, -1),
        (-1, 0),
        (1, 0),
        (-1, 1),
        (0, 1),
        (1, 1),
    ] {
        draw_text_mut(img, WHITE, x + dx, y + dy, scale, font, s);
    }
    draw_text_mut(img, color, x, y, scale, font, s);
}

/// Renders the waypoint map.
pub fn render_waypoint_map(
    grid: &OccupancyGrid,
    graph: &WaypointGraph,
    opts: &RenderOptions,
) -> RgbImage {
    render_with_layout(grid, graph, opts).0
}

fn render_with_layout(
    grid: &OccupancyGrid,
    graph: &WaypointGraph,
    opts: &RenderOptions,
) -> (RgbImage, Layout) {
    let bold = FontRef::try_from_slice(dejavu::sans::bold()).expect("embedded DejaVu Sans Bold");
    let cond = FontRef::try_from_slice(dejavu::sans_condensed::bold())
        .expect("embedded DejaVu Sans Condensed Bold");
    let regular = FontRef::try_from_slice(dejavu::sans::regular()).expect("embedded DejaVu Sans");
    let g = grid.geometry;
    let lay = layout(
        known_window(grid),
        graph.regions.len(),
        opts.max_side.max(200),
    );
    let mut img = RgbImage::from_pixel(lay.image.0, lay.image.1, WHITE);
    // Region of every grid cell, for tinting.
    let mut region_of = vec![u16::MAX; g.len()];
    for (ri, r) in graph.regions.iter().enumerate().rev() {
        for p in &r.polygons {
            p.for_each_cell(&g, |cx, cy| region_of[g.index(cx, cy)] = ri as u16);
        }
    }
    // Map: each pixel samples the grid cell under its centre.
    let (mx, my) = lay.map_origin;
    for py in 0..lay.map_size.1 {
        for px in 0..lay.map_size.0 {
            let wx = lay.window[0] + (px as f64 + 0.5) / lay.scale;
            let wy = lay.window[3] - (py as f64 + 0.5) / lay.scale;
            let color = match g.world_to_cell(wx, wy) {
                None => UNKNOWN_PX,
                Some((cx, cy)) => match grid.cell(cx, cy) {
                    Cell::Occupied => WALL,
                    Cell::Unknown => UNKNOWN_PX,
                    Cell::Free => match region_of[g.index(cx, cy)] {
                        u16::MAX => FREE_PX,
                        r => blend([255, 255, 255], region_color(r as usize), 0.75),
                    },
                },
            };
            img.put_pixel((mx + px as i32) as u32, (my + py as i32) as u32, color);
        }
    }
    // Edges.
    if opts.edges {
        for e in &graph.edges {
            let (a, b) = (&graph.waypoints[e.a - 1], &graph.waypoints[e.b - 1]);
            draw_line_segment_mut(&mut img, lay.to_px(a.x, a.y), lay.to_px(b.x, b.y), EDGE);
        }
    }
    // Marker size follows the map scale but never drops below legible.
    let num_scale = (lay.scale as f32 * 0.62).clamp(10.0, 15.0);
    let (dw, _) = text_size(num_scale, &bold, "00");
    let radius = (dw as i32 / 2 + 3).max(7);
    let anchors: Vec<(f32, f32)> = graph
        .waypoints
        .iter()
        .map(|w| lay.to_px(w.x, w.y))
        .collect();
    let markers = spread_markers(&anchors, radius as f32, &lay);
    // Region labels: the largest polygon of every region is labelled, the others only where the
    // label fits inside; each label goes to the candidate spot that covers the fewest markers and
    // no other label.
    let label_scale = (lay.scale as f32 * 0.75).clamp(11.0, 15.0);
    let mut placed: Vec<[f32; 4]> = Vec::new();
    let overlap =
        |a: &[f32; 4], b: &[f32; 4]| a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
    for r in &graph.regions {
        let mut polys: Vec<&crate::polygon::Polygon> = r.polygons.iter().collect();
        polys.sort_by(|a, b| b.area().total_cmp(&a.area()));
        for (pi, p) in polys.into_iter().enumerate() {
            let bb = p.bbox();
            let (bw, bh) = ((bb[2] - bb[0]) * lay.scale, (bb[3] - bb[1]) * lay.scale);
            let mut s = label_scale;
            let (tw, th) = text_size(s, &cond, &r.name);
            let (mut tw, mut th) = (tw as f32, th as f32);
            if tw as f64 > bw {
                if pi > 0 {
                    continue;
                }
                s = (label_scale * (bw / tw as f64) as f32).max(10.0);
                let (a, b) = text_size(s, &cond, &r.name);
                (tw, th) = (a as f32, b as f32);
            }
            if pi > 0 && (th as f64) > bh {
                continue;
            }
            let c = p.centroid();
            let mut best: Option<((usize, usize, i32), [f32; 4])> = None;
            let steps = 8;
            for iy in 0..=steps {
                for ix in 0..=steps {
                    let fx = ix as f64 / steps as f64;
                    let fy = iy as f64 / steps as f64;
                    let wx = bb[0] + fx * (bb[2] - bb[0]);
                    let wy = bb[1] + fy * (bb[3] - bb[1]);
                    if !p.contains(wx, wy) {
                        continue;
                    }
                    let (px, py) = lay.to_px(wx, wy);
                    // Keep the label on the map even when it is wider than its room.
                    let (mx0, mx1) = (
                        lay.map_origin.0 as f32 + 1.0,
                        (lay.map_origin.0 + lay.map_size.0 as i32) as f32 - 1.0,
                    );
                    let px = px.clamp(mx0 + tw / 2.0, (mx1 - tw / 2.0).max(mx0 + tw / 2.0));
                    let rect = [px - tw / 2.0, py - th / 2.0, px + tw / 2.0, py + th / 2.0];
                    let rad = radius as f32;
                    let hits = markers
                        .iter()
                        .filter(|m| overlap(&rect, &[m.0 - rad, m.1 - rad, m.0 + rad, m.1 + rad]))
                        .count();
                    let clash = placed.iter().filter(|q| overlap(&rect, q)).count();
                    let (cx, cy) = lay.to_px(c[0], c[1]);
                    let off = ((px - cx).abs() + (py - cy).abs()) as i32;
                    let key = (clash, hits, off);
                    if best.is_none_or(|(k, _)| key < k) {
                        best = Some((key, rect));
                    }
                }
            }
            if let Some(((clash, _, _), rect)) = best {
                if clash > 0 && pi > 0 {
                    continue;
                }
                text_with_halo(
                    &mut img,
                    TEXT,
                    rect[0] as i32,
                    rect[1] as i32 - 2,
                    s,
                    &cond,
                    &r.name,
                );
                placed.push(rect);
            }
        }
    }
    // Waypoint markers with their numbers; a marker pushed off its spot keeps a leader line
    // to where the waypoint really is.
    for (&(ax, ay), &(px, py)) in anchors.iter().zip(&markers) {
        if (ax - px).hypot(ay - py) > 2.0 {
            draw_line_segment_mut(&mut img, (ax, ay), (px, py), MARKER);
            draw_filled_circle_mut(&mut img, (ax.round() as i32, ay.round() as i32), 2, MARKER);
        }
    }
    for (w, &(px, py)) in graph.waypoints.iter().zip(&markers) {
        let c = (px.round() as i32, py.round() as i32);
        draw_filled_circle_mut(&mut img, c, radius, MARKER);
        draw_hollow_circle_mut(&mut img, c, radius, WHITE);
        let label = w.id.to_string();
        let (tw, th) = text_size(num_scale, &bold, &label);
        let s = if tw as i32 > 2 * radius - 2 {
            num_scale * (2 * radius - 2) as f32 / tw as f32
        } else {
            num_scale
        };
        let (tw, th2) = text_size(s, &bold, &label);
        let _ = th;
        draw_text_mut(
            &mut img,
            WHITE,
            c.0 - tw as i32 / 2,
            c.1 - th2 as i32 / 2 - 1,
            s,
            &bold,
            &label,
        );
    }
    // Title.
    let title = if opts.title.is_empty() {
        "Waypoint map".to_string()
    } else {
        opts.title.clone()
    };
    let title = truncate_to(&bold, 18.0, &title, lay.image.0 as i32 - 2 * PAD);
    draw_text_mut(&mut img, TEXT, PAD, 4, 18.0, &bold, &title);
    draw_legend(&mut img, &lay, graph, &regular, &bold, radius);
    (img, lay)
}

/// What an episode adds to the waypoint map in the style of the paper's Fig. 7.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct EpisodeOverlay {
    /// Robot positions over time (drawn red).
    pub robot_path: Vec<(f64, f64)>,
    /// Target positions over time (drawn green).
    pub target_path: Vec<(f64, f64)>,
    /// Other people's positions over time (drawn thin blue).
    pub other_paths: Vec<Vec<(f64, f64)>>,
    /// Regions searched, in order (numbered on the picture).
    pub visited: Vec<String>,
    /// Where the target was found, if it was.
    pub found_at: Option<(f64, f64)>,
    /// One line under the title (method, outcome).
    pub caption: String,
}

const ROBOT_PATH: Rgb<u8> = Rgb([220, 20, 30]);
const TARGET_PATH: Rgb<u8> = Rgb([20, 150, 40]);
const OTHER_PATH: Rgb<u8> = Rgb([60, 90, 200]);

fn thick_polyline(img: &mut RgbImage, lay: &Layout, pts: &[(f64, f64)], color: Rgb<u8>) {
    for w in pts.windows(2) {
        let (a, b) = (lay.to_px(w[0].0, w[0].1), lay.to_px(w[1].0, w[1].1));
        for (ox, oy) in [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0)] {
            draw_line_segment_mut(
                img,
                (a.0 + ox - 0.5, a.1 + oy - 0.5),
                (b.0 + ox - 0.5, b.1 + oy - 0.5),
                color,
            );
        }
    }
}

/// Renders an episode: the waypoint map (edges left out), the robot's path in red, the target's
/// in green, other people's in thin blue, the searched regions numbered in order, and a ring where the target was found.
pub fn render_episode(
    grid: &OccupancyGrid,
    graph: &WaypointGraph,
    overlay: &EpisodeOverlay,
    opts: &RenderOptions,
) -> RgbImage {
    let base = RenderOptions {
        edges: false,
        ..opts.clone()
    };
    let (mut img, lay) = render_with_layout(grid, graph, &base);
    let bold = FontRef::try_from_slice(dejavu::sans::bold()).expect("embedded DejaVu Sans Bold");
    for path in &overlay.other_paths {
        for w in path.windows(2) {
            draw_line_segment_mut(
                &mut img,
                lay.to_px(w[0].0, w[0].1),
                lay.to_px(w[1].0, w[1].1),
                OTHER_PATH,
            );
        }
    }
    thick_polyline(&mut img, &lay, &overlay.target_path, TARGET_PATH);
    thick_polyline(&mut img, &lay, &overlay.robot_path, ROBOT_PATH);
    if let Some(&(x, y)) = overlay.robot_path.first() {
        let (px, py) = lay.to_px(x, y);
        draw_filled_rect_mut(
            &mut img,
            Rect::at(px as i32 - 6, py as i32 - 6).of_size(12, 12),
            ROBOT_PATH,
        );
        text_with_halo(
            &mut img,
            ROBOT_PATH,
            px as i32 + 8,
            py as i32 - 8,
            14.0,
            &bold,
            "start",
        );
    }
    if let Some((x, y)) = overlay.found_at {
        let (px, py) = lay.to_px(x, y);
        for r in [10, 11, 12] {
            draw_hollow_circle_mut(&mut img, (px as i32, py as i32), r, TARGET_PATH);
        }
        text_with_halo(
            &mut img,
            TARGET_PATH,
            px as i32 + 14,
            py as i32 - 8,
            14.0,
            &bold,
            "found",
        );
    }
    for (k, name) in overlay.visited.iter().enumerate() {
        if let Some(r) = graph
            .regions
            .iter()
            .find(|r| &r.name == name || &r.id == name)
            && let Some(p) = r
                .polygons
                .iter()
                .max_by(|a, b| a.area().total_cmp(&b.area()))
        {
            let bb = p.bbox();
            let (px, py) = lay.to_px(bb[0], bb[3]);
            let label = format!("{}", k + 1);
            draw_filled_circle_mut(
                &mut img,
                (px as i32 + 11, py as i32 + 11),
                10,
                Rgb([30, 30, 30]),
            );
            draw_text_mut(
                &mut img,
                WHITE,
                px as i32 + 6 - 3 * (label.len() as i32 - 1),
                py as i32 + 3,
                14.0,
                &bold,
                &label,
            );
        }
    }
    let caption = truncate_to(&bold, 13.0, &overlay.caption, lay.image.0 as i32 - 260);
    draw_text_mut(
        &mut img,
        TEXT,
        (lay.image.0 as i32 - 8 - text_size(13.0, &bold, &caption).0 as i32).max(PAD),
        8,
        13.0,
        &bold,
        &caption,
    );
    img
}

/// Pushes overlapping markers apart (a few rounds of pairwise repulsion), keeping them on the
/// map, so that every number stays readable.
fn spread_markers(anchors: &[(f32, f32)], radius: f32, lay: &Layout) -> Vec<(f32, f32)> {
    let mut pos = anchors.to_vec();
    if pos.len() > 3000 {
        return pos;
    }
    let min_d = 2.0 * radius + 1.0;
    let (x0, y0) = (
        lay.map_origin.0 as f32 + radius,
        lay.map_origin.1 as f32 + radius,
    );
    let (x1, y1) = (
        x0 + lay.map_size.0 as f32 - 2.0 * radius,
        y0 + lay.map_size.1 as f32 - 2.0 * radius,
    );
    for _ in 0..30 {
        let mut moved = false;
        for i in 0..pos.len() {
            for j in i + 1..pos.len() {
                let (dx, dy) = (pos[j].0 - pos[i].0, pos[j].1 - pos[i].1);
                let d = dx.hypot(dy);
                if d >= min_d {
                    continue;
                }
                moved = true;
                // Coincident markers split along a fixed direction so the result is repeatable.
                let (ux, uy) = if d < 1e-3 {
                    (1.0, 0.0)
                } else {
                    (dx / d, dy / d)
                };
                let push = (min_d - d) / 2.0 + 0.1;
                pos[i] = (
                    (pos[i].0 - ux * push).clamp(x0, x1),
                    (pos[i].1 - uy * push).clamp(y0, y1),
                );
                pos[j] = (
                    (pos[j].0 + ux * push).clamp(x0, x1),
                    (pos[j].1 + uy * push).clamp(y0, y1),
                );
            }
        }
        if !moved {
            break;
        }
    }
    pos
}

/// The waypoint map encoded as PNG bytes, as sent to a model.
pub fn render_png(grid: &OccupancyGrid, graph: &WaypointGraph, opts: &RenderOptions) -> Vec<u8> {
    let img = render_waypoint_map(grid, graph, opts);
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::Png)
        .expect("PNG encoding to memory");
    out.into_inner()
}

fn draw_legend(
    img: &mut RgbImage,
    lay: &Layout,
    graph: &WaypointGraph,
    font: &FontRef,
    bold: &FontRef,
    radius: i32,
) {
    let (lx, ly, lw, _lh) = lay.legend;
    let fs = 13.0;
    let mut y = ly + 2;
    let portrait = lw < lay.map_size.0 || lay.legend.1 == lay.map_origin.1;
    // Markers and edges.
    let c = (lx + radius + 2, y + radius);
    draw_filled_circle_mut(img, c, radius, MARKER);
    draw_text_mut(img, WHITE, c.0 - 4, c.1 - 7, 12.0, bold, "7");
    draw_text_mut(
        img,
        TEXT,
        lx + 2 * radius + 10,
        y + radius - 8,
        fs,
        font,
        "waypoint 7 (go-to target)",
    );
    y += 2 * radius + 6;
    draw_line_segment_mut(
        img,
        (lx as f32 + 2.0, y as f32 + 8.0),
        (lx as f32 + 2.0 * radius as f32 + 2.0, y as f32 + 8.0),
        EDGE,
    );
    draw_text_mut(
        img,
        TEXT,
        lx + 2 * radius + 10,
        y,
        fs,
        font,
        "edge: direct path, no obstacle",
    );
    y += 20;
    // Scale bar: a round length near a fifth of the map width.
    let target = lay.map_size.0 as f64 / lay.scale / 5.0;
    let len_m = [1.0, 2.0, 5.0, 10.0, 20.0, 50.0]
        .into_iter()
        .rfind(|&l| l <= target.max(1.0))
        .unwrap_or(1.0);
    let len_px = (len_m * lay.scale) as i32;
    let by = y + 6;
    draw_filled_rect_mut(
        img,
        Rect::at(lx + 2, by).of_size(len_px.max(1) as u32, 5),
        TEXT,
    );
    draw_filled_rect_mut(
        img,
        Rect::at(lx + 2 + len_px / 2, by + 1).of_size((len_px / 2).max(1) as u32, 3),
        WHITE,
    );
    draw_text_mut(
        img,
        TEXT,
        lx + len_px + 10,
        y,
        fs,
        font,
        &format!("{len_m} m    N up, x east"),
    );
    y += 22;
    // Regions.
    draw_text_mut(img, TEXT, lx + 2, y, fs, bold, "Regions");
    y += 18;
    let n = graph.regions.len() as i32;
    let cols = if portrait {
        // As many columns as it takes to fit the legend's height.
        let rows_fit = ((lay.legend.3 as i32 - (y - ly)) / LEGEND_ROW as i32).max(1);
        (n + rows_fit - 1) / rows_fit
    } else {
        legend_columns(graph.regions.len()) as i32
    }
    .max(1);
    let col_w = lw as i32 / cols;
    for (i, r) in graph.regions.iter().enumerate() {
        let (col, row) = (i as i32 % cols, i as i32 / cols);
        let (x, yy) = (lx + 2 + col * col_w, y + row * LEGEND_ROW as i32);
        let [a, b, cc] = region_color(i);
        draw_filled_rect_mut(img, Rect::at(x, yy + 2).of_size(14, 13), Rgb([a, b, cc]));
        let name = truncate_to(font, fs, &r.name, col_w - 26);
        draw_text_mut(img, TEXT, x + 20, yy, fs, font, &name);
    }
}

fn truncate_to(font: &FontRef, scale: f32, s: &str, max_w: i32) -> String {
    if (text_size(PxScale::from(scale), font, s).0 as i32) <= max_w {
        return s.to_string();
    }
    let mut out: String = s.to_string();
    while !out.is_empty() && text_size(scale, font, &format!("{out}…")).0 as i32 > max_w {
        out.pop();
    }
    format!("{out}…")
}
