//! Table I as grouped bar charts (SR, SPL, ST per environment and schedule type, one bar per
//! method), drawn with plotters to PNG and SVG with the embedded DejaVu font.

use std::sync::Once;

use mllm_search_planner::method::Method;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::bench::Table;
use crate::scenario::ScheduleType;

static FONT: Once = Once::new();

fn register() {
    FONT.call_once(|| {
        // The embedded DejaVu Sans (no system fonts); a failure would only lose the labels.
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            dejavu::sans::regular(),
        );
    });
}

/// A colour per method, the baselines in greys.
fn colour(m: Method) -> RGBColor {
    match m {
        Method::MllmSearch => RGBColor(200, 30, 40),
        Method::SingleStage => RGBColor(240, 130, 40),
        Method::NoLikelihood => RGBColor(230, 190, 40),
        Method::NoProximity => RGBColor(120, 180, 60),
        Method::NoRecency => RGBColor(40, 150, 140),
        Method::NoScores => RGBColor(60, 110, 200),
        Method::NoScot => RGBColor(140, 80, 190),
        Method::Mdp => RGBColor(90, 90, 90),
        Method::Hmm => RGBColor(150, 150, 150),
        Method::RandomWalk => RGBColor(200, 200, 200),
    }
}

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, t: &Table) -> Result<(), String> {
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(err)?;
    let mut envs: Vec<String> = t.keys().map(|k| k.1.clone()).collect();
    envs.sort();
    envs.dedup();
    let mut methods: Vec<Method> = t.keys().map(|k| k.0).collect();
    methods.sort();
    methods.dedup();
    let (body, legend) = root.split_vertically(root.dim_in_pixel().1.saturating_sub(70));
    let panels = body.split_evenly((envs.len().max(1), 3));
    let metrics: [(&str, f64); 3] = [("SR", 1.0), ("SPL", 1.0), ("ST (min, successful)", 0.0)];
    let st_max = t
        .values()
        .map(|c| c.st_min)
        .filter(|x| x.is_finite())
        .fold(1.0, f64::max)
        * 1.1;
    for (i, env) in envs.iter().enumerate() {
        for (j, (metric, top)) in metrics.iter().enumerate() {
            let area = &panels[i * 3 + j];
            let ymax = if *top > 0.0 { *top } else { st_max };
            let mut chart = ChartBuilder::on(area)
                .caption(format!("{env}: {metric}"), ("sans-serif", 18))
                .margin(8)
                .x_label_area_size(28)
                .y_label_area_size(40)
                .build_cartesian_2d(0f64..4f64, 0f64..ymax)
                .map_err(err)?;
            chart
                .configure_mesh()
                .disable_x_mesh()
                .x_labels(9)
                .x_label_formatter(&|x| {
                    // Labels at the group centres (0.5, 1.5, ...), none at the edges.
                    let k = x - 0.5;
                    if (k - k.round()).abs() > 1e-6 {
                        return String::new();
                    }
                    ScheduleType::ALL
                        .get(k.round() as usize)
                        .map(|s| s.key().to_string())
                        .unwrap_or_default()
                })
                .label_style(("sans-serif", 13))
                .draw()
                .map_err(err)?;
            let w = 0.8 / methods.len().max(1) as f64;
            for (g, s) in ScheduleType::ALL.iter().enumerate() {
                for (k, &m) in methods.iter().enumerate() {
                    let Some(c) = t.get(&(m, env.clone(), *s)) else {
                        continue;
                    };
                    let v = match j {
                        0 => c.sr,
                        1 => c.spl,
                        _ => c.st_min,
                    };
                    if !v.is_finite() {
                        continue;
                    }
                    let x0 = g as f64 + 0.1 + k as f64 * w;
                    chart
                        .draw_series(std::iter::once(Rectangle::new(
                            [(x0, 0.0), (x0 + w * 0.9, v)],
                            colour(m).filled(),
                        )))
                        .map_err(err)?;
                }
            }
        }
    }
    let n = methods.len().max(1);
    let cols = n.div_ceil(2);
    let cell = legend.dim_in_pixel().0 as i32 / cols as i32;
    for (k, &m) in methods.iter().enumerate() {
        let (x, y) = ((k % cols) as i32 * cell + 12, (k / cols) as i32 * 30 + 10);
        legend
            .draw(&Rectangle::new(
                [(x, y), (x + 16, y + 16)],
                colour(m).filled(),
            ))
            .map_err(err)?;
        legend
            .draw(&Text::new(
                m.label().to_string(),
                (x + 22, y + 1),
                ("sans-serif", 14),
            ))
            .map_err(err)?;
    }
    root.present().map_err(err)?;
    Ok(())
}

/// Size of the figure, pixels.
const SIZE: (u32, u32) = (1500, 820);

/// The chart as PNG bytes.
pub fn table_png(t: &Table) -> Result<Vec<u8>, String> {
    register();
    let mut buf = vec![255u8; (SIZE.0 * SIZE.1 * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buf, SIZE).into_drawing_area();
        draw(&root, t)?;
    }
    let img = image::RgbImage::from_raw(SIZE.0, SIZE.1, buf).ok_or("chart buffer size")?;
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::Png)
        .map_err(|e| e.to_string())?;
    Ok(out.into_inner())
}

/// The chart as SVG text.
pub fn table_svg(t: &Table) -> Result<String, String> {
    register();
    let mut s = String::new();
    {
        let root = SVGBackend::with_string(&mut s, SIZE).into_drawing_area();
        draw(&root, t)?;
    }
    Ok(s)
}
