//! Horizontal bars on a log scale: how many times faster one side is, each
//! bar against its goal.

use std::path::Path;

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::{PlotError, fonts, plot_err};

/// One row of [`ratio_bars`].
#[derive(Debug, Clone)]
pub struct Bar {
    /// The row's label.
    pub label: String,
    /// The ratio (positive; others are drawn as no bar).
    pub value: f64,
    /// The value the bar should reach, drawn as a black tick.
    pub goal: Option<f64>,
}

/// Green where a bar reaches its goal, red where it does not, grey where it
/// has none.
const MET: RGBColor = RGBColor(60, 160, 90);
const MISSED: RGBColor = RGBColor(200, 60, 50);
const NO_GOAL: RGBColor = RGBColor(150, 150, 170);

/// Draws `bars`, top to bottom, from 1 to each value on a log axis
/// described by `x_label`, with each goal as a tick, under `title`, into
/// the PNG file `path`.
pub fn ratio_bars(title: &str, x_label: &str, bars: &[Bar], path: &Path) -> Result<(), PlotError> {
    fonts();
    let values = || {
        bars.iter()
            .flat_map(|b| [Some(b.value), b.goal])
            .flatten()
            .filter(|v| v.is_finite() && *v > 0.0)
    };
    // Whole powers of ten around every value, goal and 1 (parity).
    let lo = values().fold(1.0f64, f64::min).log10().floor();
    let hi = values().fold(1.0f64, f64::max).log10().ceil().max(lo + 1.0);
    let (lo, hi) = (10f64.powf(lo), 10f64.powf(hi));
    let n = bars.len();
    let size = (900, 60 + 26 * n.max(1) as u32 + 50);
    let out = crate::Output::new(path)?;
    let tmp = out.tmp().to_owned();
    let root = BitMapBackend::new(&tmp, size).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_err(path, e))?;
    // Row i at the top for i = 0, centred on an integer so that the axis'
    // labels (one per integer) sit beside their bars.
    let y = |i: usize| (n - 1 - i) as f64;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 18))
        .margin(14)
        .x_label_area_size(40)
        .y_label_area_size(190)
        .build_cartesian_2d((lo..hi).log_scale(), -0.5..(n as f64 - 0.5))
        .map_err(|e| plot_err(path, e))?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .x_label_formatter(&|v| format!("{v}×"))
        .y_label_formatter(&|v| {
            let k = v.round();
            match (k - v).abs() < 1e-6 && k >= 0.0 && (k as usize) < n {
                true => bars[n - 1 - k as usize].label.clone(),
                false => String::new(),
            }
        })
        .y_labels(n.max(1))
        .disable_y_mesh()
        .label_style(("sans-serif", 13))
        .draw()
        .map_err(|e| plot_err(path, e))?;
    for (i, b) in bars.iter().enumerate() {
        if !(b.value.is_finite() && b.value > 0.0) {
            continue;
        }
        let colour = match b.goal {
            Some(g) if b.value >= g => MET,
            Some(_) => MISSED,
            None => NO_GOAL,
        };
        chart
            .draw_series([Rectangle::new(
                [(1.0, y(i) - 0.38), (b.value, y(i) + 0.38)],
                colour.filled(),
            )])
            .map_err(|e| plot_err(path, e))?;
        chart
            .draw_series([Text::new(
                format!("{:.1}×", b.value),
                (b.value * 1.04, y(i)),
                TextStyle::from(("sans-serif", 12).into_font())
                    .pos(Pos::new(HPos::Left, VPos::Center)),
            )])
            .map_err(|e| plot_err(path, e))?;
        if let Some(g) = b.goal {
            chart
                .draw_series([PathElement::new(
                    vec![(g, y(i) - 0.48), (g, y(i) + 0.48)],
                    BLACK.stroke_width(3),
                )])
                .map_err(|e| plot_err(path, e))?;
        }
    }
    root.present().map_err(|e| plot_err(path, e))?;
    drop(root);
    out.commit()
}
