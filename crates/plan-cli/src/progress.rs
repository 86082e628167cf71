//! The training progress bar: drawn only on a terminal, never with --quiet.

use std::io::IsTerminal;

use ene_train::{GenerationRecord, Observer};
use indicatif::{ProgressBar, ProgressStyle};

/// Shows generation, best accuracy, loss and ETA.
pub(crate) struct Progress {
    bar: Option<ProgressBar>,
}

impl Progress {
    pub(crate) fn new(generations: usize, quiet: bool) -> Self {
        let bar = (!quiet && std::io::stderr().is_terminal()).then(|| {
            let bar = ProgressBar::new(generations as u64);
            let style = ProgressStyle::with_template("{bar:30} gen {pos}/{len}  {msg}  eta {eta}")
                .unwrap_or_else(|_| ProgressStyle::default_bar());
            bar.set_style(style);
            bar
        });
        Self { bar }
    }

    pub(crate) fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}

impl Observer for Progress {
    fn on_generation(&mut self, r: &GenerationRecord) {
        if let Some(b) = &self.bar {
            b.set_position(r.generation as u64 + 1);
            b.set_message(format!("acc {:.4}  loss {:.4}", r.accuracy, r.loss));
        }
    }
}
