//! A training run's history: fitness, accuracy and loss per generation.

use std::path::Path;

use ene_evolve::GenerationRecord;
use plotters::prelude::*;

use crate::{PlotError, fonts, plot_err};

/// A named, coloured line of (generation, value) points.
type Line<'a> = (&'a str, Vec<(usize, f64)>, RGBColor);

/// Two panels side by side: best and mean fitness; accuracy and loss of
/// the best genome, per generation.
pub fn history(records: &[GenerationRecord], title: &str, path: &Path) -> Result<(), PlotError> {
    fonts();
    let root = BitMapBackend::new(path, (1000, 420)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_err(path, e))?;
    let root = root
        .titled(title, ("sans-serif", 18))
        .map_err(|e| plot_err(path, e))?;
    let (left, right) = root.split_horizontally(500);
    let n = records.len().max(2);
    let series = |f: fn(&GenerationRecord) -> f64| -> Vec<(usize, f64)> {
        records.iter().map(|r| (r.generation, f(r))).collect()
    };
    let panels: [(&_, &str, Vec<Line<'_>>); 2] = [
        (
            &left,
            "fitness (WALS)",
            vec![
                ("best", series(|r| r.best_fitness), RED),
                ("mean", series(|r| r.mean_fitness), BLUE),
            ],
        ),
        (
            &right,
            "best genome",
            vec![
                ("accuracy", series(|r| r.accuracy), GREEN),
                ("loss", series(|r| r.loss.min(5.0)), MAGENTA),
            ],
        ),
    ];
    for (area, caption, lines) in panels {
        let (lo, hi) = lines
            .iter()
            .flat_map(|(_, s, _)| s.iter().map(|p| p.1))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            });
        let pad = ((hi - lo) * 0.1).max(1e-3);
        let mut chart = ChartBuilder::on(area)
            .caption(caption, ("sans-serif", 15))
            .margin(12)
            .x_label_area_size(32)
            .y_label_area_size(48)
            .build_cartesian_2d(0..n - 1, (lo - pad)..(hi + pad))
            .map_err(|e| plot_err(path, e))?;
        chart
            .configure_mesh()
            .x_desc("generation")
            .label_style(("sans-serif", 12))
            .draw()
            .map_err(|e| plot_err(path, e))?;
        for (name, points, colour) in lines {
            chart
                .draw_series(LineSeries::new(points, colour.stroke_width(2)))
                .map_err(|e| plot_err(path, e))?
                .label(name)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 16, y)], colour.stroke_width(2))
                });
        }
        chart
            .configure_series_labels()
            .label_font(("sans-serif", 12))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(|e| plot_err(path, e))?;
    }
    root.present().map_err(|e| plot_err(path, e))
}
