//! A run's progress on stderr: a bar on a terminal (generation against the
//! budget, best training return, time), one line a generation elsewhere
//! (a log file keeps every line), nothing with `--quiet`.

use std::io::IsTerminal;
use std::time::Instant;

use ene_control::RunLog;
use ene_train::{GenerationRecord, Observer};
use indicatif::{ProgressBar, ProgressStyle};

use crate::train::Verbosity;
use crate::train_args::TrainArgs;

/// Reports one run's generations.
pub(crate) struct Progress {
    seed: u64,
    start: Instant,
    verbosity: Verbosity,
    bar: Option<ProgressBar>,
}

impl Progress {
    pub(crate) fn new(args: &TrainArgs, seed: u64, verbosity: Verbosity) -> Self {
        let bar =
            (verbosity == Verbosity::Progress && std::io::stderr().is_terminal()).then(|| {
                let bar = ProgressBar::new(args.generations as u64);
                let style = ProgressStyle::with_template(
                    "seed {prefix} {bar:30} gen {pos}/{len}  {msg}  {elapsed} (eta {eta})",
                )
                .unwrap_or_else(|_| ProgressStyle::default_bar());
                bar.set_style(style);
                bar.set_prefix(seed.to_string());
                bar
            });
        Self {
            seed,
            start: Instant::now(),
            verbosity,
            bar,
        }
    }

    /// Says the run continues after `generation` generations.
    pub(crate) fn resuming(&self, generation: usize) {
        match &self.bar {
            Some(b) => b.set_position(generation as u64),
            None if self.verbosity == Verbosity::Progress => {
                eprintln!("seed {}: resuming after generation {generation}", self.seed);
            }
            None => {}
        }
    }

    /// Clears the bar and prints the run's summary.
    pub(crate) fn finish(&self, log: &RunLog, test_episodes: u64) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
        if self.verbosity == Verbosity::Quiet {
            return;
        }
        let steps = log.curve.last().map_or(0, |p| p.env_steps);
        eprintln!(
            "seed {}: best held-out return {:.1} after {} generations, {steps} steps, {:.0} s{}{}",
            self.seed,
            log.best_held_out,
            log.curve.len(),
            log.seconds,
            log.solved_generation
                .map(|g| format!(", target reached at generation {g}"))
                .unwrap_or_default(),
            log.test_return
                .map(|t| format!("; its test return {t:.1} on {test_episodes} fresh episodes"))
                .unwrap_or_default()
        );
    }
}

impl Observer for Progress {
    fn on_generation(&mut self, r: &GenerationRecord) {
        match (&self.bar, self.verbosity) {
            (Some(b), _) => {
                b.set_position(r.generation as u64 + 1);
                b.set_message(format!("best training return {:.1}", r.best_fitness));
            }
            (None, Verbosity::Progress) => eprintln!(
                "  generation {:>3}: best training return {:>9.1} ({:.0} s)",
                r.generation,
                r.best_fitness,
                self.start.elapsed().as_secs_f64()
            ),
            (None, Verbosity::Quiet) => {}
        }
    }
}
