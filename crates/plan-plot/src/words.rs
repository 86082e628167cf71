//! Each class's strongest words as bars, one panel per class side by side:
//! what a text model learned, as a reader wants to see it.

use std::path::Path;

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::{PlotError, fonts, plot_err};

/// One panel of [`word_bars`]: a class and its words with their weights,
/// the strongest first.
#[derive(Debug, Clone)]
pub struct WordPanel {
    /// The class.
    pub class: String,
    /// Its words and their weights.
    pub words: Vec<(String, f32)>,
}

/// Draws each panel's words, top to bottom, as bars from 0 to their weight
/// (blue for a word that speaks for the class, red against it), under
/// `title`, into the PNG file `path`.
pub fn word_bars(title: &str, panels: &[WordPanel], path: &Path) -> Result<(), PlotError> {
    fonts();
    let rows = panels
        .iter()
        .map(|p| p.words.len())
        .max()
        .unwrap_or(0)
        .max(1);
    let width = 320 * panels.len().max(1) as u32;
    let out = crate::Output::new(path)?;
    let tmp = out.tmp().to_owned();
    let root = BitMapBackend::new(&tmp, (width, 70 + 22 * rows as u32 + 40)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_err(path, e))?;
    let root = root
        .titled(title, ("sans-serif", 18))
        .map_err(|e| plot_err(path, e))?;
    let largest = panels
        .iter()
        .flat_map(|p| p.words.iter().map(|(_, w)| w.abs()))
        .filter(|w| w.is_finite())
        .fold(0.0f32, f32::max);
    let reach = f64::from(largest.max(f32::MIN_POSITIVE)) * 1.25;
    let low = if panels.iter().flat_map(|p| &p.words).any(|(_, w)| *w < 0.0) {
        -reach
    } else {
        0.0
    };
    for (area, panel) in root
        .split_evenly((1, panels.len().max(1)))
        .iter()
        .zip(panels)
    {
        let n = panel.words.len().max(1);
        let y = |i: usize| (n - 1 - i) as f64;
        let mut chart = ChartBuilder::on(area)
            .caption(&panel.class, ("sans-serif", 16))
            .margin(10)
            .x_label_area_size(28)
            .y_label_area_size(110)
            .build_cartesian_2d(low..reach, -0.5..(n as f64 - 0.5))
            .map_err(|e| plot_err(path, e))?;
        chart
            .configure_mesh()
            .y_label_formatter(&|v| {
                let k = v.round();
                match (k - v).abs() < 1e-6 && k >= 0.0 && (k as usize) < n {
                    true => panel
                        .words
                        .get(n - 1 - k as usize)
                        .map(|(word, _)| word.clone())
                        .unwrap_or_default(),
                    false => String::new(),
                }
            })
            .y_labels(n)
            .x_labels(4)
            .disable_y_mesh()
            .label_style(("sans-serif", 13))
            .draw()
            .map_err(|e| plot_err(path, e))?;
        for (i, (_, weight)) in panel.words.iter().enumerate() {
            if !weight.is_finite() {
                continue;
            }
            let colour = if *weight >= 0.0 { BLUE } else { RED };
            let w = f64::from(*weight);
            chart
                .draw_series([Rectangle::new(
                    [(0.0, y(i) - 0.38), (w, y(i) + 0.38)],
                    colour.mix(0.7).filled(),
                )])
                .map_err(|e| plot_err(path, e))?;
            chart
                .draw_series([Text::new(
                    format!("{weight:.3}"),
                    (w.max(0.0) + reach * 0.02, y(i)),
                    TextStyle::from(("sans-serif", 11).into_font())
                        .pos(Pos::new(HPos::Left, VPos::Center)),
                )])
                .map_err(|e| plot_err(path, e))?;
        }
    }
    root.present().map_err(|e| plot_err(path, e))?;
    drop(root);
    out.commit()
}
