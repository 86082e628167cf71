//! A training run's history: fitness, accuracy and loss per generation.

use std::path::Path;

use ene_fitness::GenerationRecord;

use crate::PlotError;
use crate::lines::{LinePanel, Series, line_panels};

/// Two panels side by side: best and mean fitness; accuracy and loss of
/// the best genome, per generation.
pub fn history(records: &[GenerationRecord], title: &str, path: &Path) -> Result<(), PlotError> {
    let series = |name: &str, colour, f: fn(&GenerationRecord) -> f64| Series {
        name: name.into(),
        points: records
            .iter()
            .map(|r| (r.generation as f64, f(r)))
            .collect(),
        colour,
    };
    let panel = |caption: &str, series| LinePanel {
        caption: caption.into(),
        x_label: "generation".into(),
        series,
        reference: None,
        bands: Vec::new(),
    };
    let panels = [
        panel(
            "fitness (WALS)",
            vec![
                series("best", 0, |r| r.best_fitness),
                series("mean", 1, |r| r.mean_fitness),
            ],
        ),
        panel(
            "best genome",
            vec![
                series("accuracy", 2, |r| r.accuracy),
                series("loss", 3, |r| r.loss.min(5.0)),
            ],
        ),
    ];
    line_panels(title, &panels, 2, path)
}
