//! # plan-plot
//!
//! Pictures where people would rather look than read, as PNG files drawn
//! with plotters and the DejaVu Sans font shipped by the `dejavu` crate (so
//! text renders on machines without system fonts):
//!
//! - [`heatmap`]: a PLAN model's weights, classes × features, with a
//!   colour scale and, with [`Cells::Values`], each weight written in its
//!   cell;
//! - [`class_images`]: each class's weight row as a W×H image (what each
//!   digit "looks like", the paper's figure);
//! - [`decision_boundaries`]: panels of 2-D data sets with the regions each
//!   model predicts;
//! - [`history`]: best/mean fitness, accuracy and loss per generation;
//! - [`line_panels`]: any grid of line charts, e.g. control returns
//!   against wall-clock seconds;
//! - [`ratio_bars`]: ratios as bars on a log scale, each against its goal
//!   (`cargo xtask bench-peers`: how many times faster than the reference);
//! - [`word_bars`]: each class's strongest words, a panel per class (what
//!   a text model learned; `plan explain` on a model of documents).
//!
//! The `plan explain` command and `cargo xtask reproduce-paper` share them.
//!
//! ```
//! use plan_core::{Dataset, Matrix, PlanModel};
//! use plan_plot::{heatmap, Cells};
//!
//! let x = Matrix::from_rows(&[[0.0, 1.0], [0.2, 0.9], [1.0, 0.0], [0.8, 0.1]])?;
//! let model = PlanModel::params().fit(&Dataset::new(x, ["b", "b", "a", "a"])?)?;
//! let path = std::env::temp_dir().join(format!("plan-plot-doc-{}.png", std::process::id()));
//! let (labels, features) = (["a".to_owned(), "b".to_owned()], ["x".to_owned(), "y".to_owned()]);
//! heatmap(&model, &labels, &features, Cells::Values, &path)?;
//! assert!(std::fs::read(&path)?.starts_with(b"\x89PNG"));
//! # std::fs::remove_file(&path)?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod bars;
mod boundaries;
mod history;
mod lines;
mod scenes;
mod weights;
mod words;

use std::path::Path;
use std::sync::Once;

use plotters::style::{FontStyle, register_font};
use thiserror::Error;

pub use bars::{Bar, ratio_bars};
pub use boundaries::{Panel, decision_boundaries};
pub use history::history;
pub use lines::{Band, LinePanel, Series, line_panels};
pub use scenes::{scene_gif, scene_strip};
pub use weights::{Cells, class_images, heatmap};
pub use words::{WordPanel, word_bars};

/// A picture that could not be drawn or written.
#[derive(Debug, Error)]
#[error("{path}: cannot draw: {reason}")]
pub struct PlotError {
    /// The PNG file.
    pub path: String,
    /// Why.
    pub reason: String,
}

fn plot_err(path: &Path, e: impl std::fmt::Display) -> PlotError {
    PlotError {
        path: path.display().to_string(),
        reason: e.to_string(),
    }
}

/// A picture being drawn: plotters writes a temporary file beside `path`
/// (ending in `.png`, which is how plotters picks the format), renamed over
/// `path` by [`Output::commit`]; dropped before that, it removes the
/// temporary. So a failed or interrupted drawing never leaves a partial
/// picture, nor replaces the previous one (plan-io's atomic write).
struct Output {
    target: plan_io::AtomicPath,
    path: std::path::PathBuf,
}

impl Output {
    fn new(path: &Path) -> Result<Self, PlotError> {
        Self::with_suffix(path, ".png")
    }

    /// A picture whose temporary file ends in `suffix` (`.gif`: plotters
    /// picks the format by it).
    fn with_suffix(path: &Path, suffix: &str) -> Result<Self, PlotError> {
        Ok(Self {
            target: plan_io::AtomicPath::new(path, suffix).map_err(|e| plot_err(path, e))?,
            path: path.to_owned(),
        })
    }

    fn tmp(&self) -> &Path {
        self.target.tmp()
    }

    fn commit(self) -> Result<(), PlotError> {
        self.target.commit().map_err(|e| plot_err(&self.path, e))
    }
}

/// Registers the shipped DejaVu Sans as plotters' sans-serif font once.
fn fonts() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let _ = register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular());
    });
}
