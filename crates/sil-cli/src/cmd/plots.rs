//! The SVG figures: ρ over turns (the demo's and the paper's Fig. 4) and
//! grouped bars (the paper's Fig. 5, task success per domain and variant).

use anyhow::Result;
use plotters::prelude::*;
use std::path::Path;

type DrawResult<'a> = std::result::Result<(), Box<dyn std::error::Error + 'a>>;

/// Lines of ρ per turn, one per named run, with the threshold τ drawn.
pub fn rho_curves(title: &str, runs: &[(&str, Vec<f32>)], tau: f32, out: &Path) -> Result<()> {
    let axes = Axes {
        x: "turn",
        y: "ρ",
        y_max: 1.0,
    };
    curves(
        title,
        &axes,
        runs,
        Some((&format!("τ_mis = {tau}"), tau)),
        out,
    )
}

/// The axes of a line plot.
pub struct Axes<'a> {
    /// What x counts (1, 2, …).
    pub x: &'a str,
    /// What y is.
    pub y: &'a str,
    /// The top of the y axis (the bottom is 0).
    pub y_max: f32,
}

/// Lines of values over 1, 2, …, one per named run, with an optional
/// labelled horizontal line.
pub fn curves(
    title: &str,
    axes: &Axes<'_>,
    runs: &[(&str, Vec<f32>)],
    line: Option<(&str, f32)>,
    out: &Path,
) -> Result<()> {
    let n = runs.iter().map(|(_, r)| r.len()).max().unwrap_or(1).max(2);
    let root = SVGBackend::new(out, (760, 380)).into_drawing_area();
    let draw = || -> DrawResult<'_> {
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(32)
            .y_label_area_size(40)
            .build_cartesian_2d(1f32..n as f32, 0f32..axes.y_max)?;
        chart
            .configure_mesh()
            .x_labels(n.min(20))
            .x_label_formatter(&|x| format!("{x:.0}"))
            .x_desc(axes.x)
            .y_desc(axes.y)
            .draw()?;
        if let Some((label, at)) = line {
            chart
                .draw_series(LineSeries::new(
                    [(1.0, at), (n as f32, at)],
                    RED.mix(0.6).stroke_width(1),
                ))?
                .label(label)
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 18, y)], RED.mix(0.6)));
        }
        for (i, (name, rho)) in runs.iter().enumerate() {
            let color = Palette99::pick(i).to_rgba();
            let points: Vec<(f32, f32)> = rho
                .iter()
                .enumerate()
                .map(|(t, r)| ((t + 1) as f32, *r))
                .collect();
            chart
                .draw_series(LineSeries::new(points.clone(), color.stroke_width(2)))?
                .label(*name)
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 18, y)], color));
            chart.draw_series(
                points
                    .into_iter()
                    .map(|p| Circle::new(p, 3, color.filled())),
            )?;
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()?;
        root.present()?;
        Ok(())
    };
    draw().map_err(|e| anyhow::anyhow!("plotting {}: {e}", out.display()))
}

/// Bars of `values[series][group]` (0..1), grouped by `groups`, one colour per series.
pub fn grouped_bars(
    title: &str,
    y_desc: &str,
    groups: &[&str],
    series: &[(&str, Vec<f64>)],
    out: &Path,
) -> Result<()> {
    let root = SVGBackend::new(out, (900, 420)).into_drawing_area();
    let k = series.len().max(1) as f64;
    let draw = || -> DrawResult<'_> {
        root.fill(&WHITE)?;
        // The legend gets its own column, clear of the bars.
        let (plot, legend) = root.split_horizontally(760);
        for (s, (name, _)) in series.iter().enumerate() {
            let color = Palette99::pick(s).to_rgba();
            let y = 40 + 20 * s as i32;
            legend.draw(&Rectangle::new([(6, y), (18, y + 12)], color.filled()))?;
            legend.draw(&Text::new(name.to_string(), (24, y), ("sans-serif", 13)))?;
        }
        let mut chart = ChartBuilder::on(&plot)
            .caption(title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(32)
            .y_label_area_size(44)
            .build_cartesian_2d(0f64..groups.len() as f64, 0f64..100f64)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(groups.len() * 2 + 1)
            .x_label_formatter(&|x| {
                let i = x.floor() as usize;
                if (x - i as f64 - 0.5).abs() < 0.01 {
                    groups.get(i).map_or(String::new(), |g| g.to_string())
                } else {
                    String::new()
                }
            })
            .y_desc(y_desc)
            .draw()?;
        for (s, (_, values)) in series.iter().enumerate() {
            let color = Palette99::pick(s).to_rgba();
            let width = 0.8 / k;
            chart.draw_series(values.iter().enumerate().map(|(g, v)| {
                let x0 = g as f64 + 0.1 + s as f64 * width;
                Rectangle::new([(x0, 0.0), (x0 + width * 0.9, v * 100.0)], color.filled())
            }))?;
        }
        root.present()?;
        Ok(())
    };
    draw().map_err(|e| anyhow::anyhow!("plotting {}: {e}", out.display()))
}
