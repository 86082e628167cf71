//! A run's progress on stderr: a bar on a terminal (the run against its
//! budget, in steps, seconds or generations, with the best training and
//! held-out returns and steps per second), one line a generation elsewhere
//! (a log file keeps every line), nothing with `--quiet`.

use std::io::IsTerminal;

use ene_control::{RunLog, RunState};
use indicatif::{ProgressBar, ProgressStyle};

use crate::train::Verbosity;
use crate::train_args::{DEFAULT_GENERATIONS, TrainArgs};

/// What the bar measures the run against: the budget that bounds it.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Budget {
    Steps(u64),
    Seconds(f64),
    Generations(usize),
}

impl Budget {
    fn of(args: &TrainArgs) -> Self {
        match (args.steps, args.time_budget(), args.generation_budget()) {
            (Some(n), ..) => Budget::Steps(n),
            (None, Some(s), _) => Budget::Seconds(s),
            // Without steps or seconds there is always a generation budget.
            (None, None, g) => Budget::Generations(g.unwrap_or(DEFAULT_GENERATIONS)),
        }
    }

    /// The bar's length and its position after `generation` generations,
    /// `steps` steps and `seconds` seconds.
    fn length(self) -> u64 {
        match self {
            Budget::Steps(n) => n,
            Budget::Seconds(s) => s.ceil() as u64,
            Budget::Generations(g) => g as u64,
        }
    }

    fn position(self, generation: usize, steps: u64, seconds: f64) -> u64 {
        let at = match self {
            Budget::Steps(_) => steps,
            Budget::Seconds(_) => seconds as u64,
            Budget::Generations(_) => generation as u64,
        };
        at.min(self.length())
    }
}

/// Reports one run's generations.
pub(crate) struct Progress {
    seed: u64,
    verbosity: Verbosity,
    budget: Budget,
    bar: Option<ProgressBar>,
}

impl Progress {
    pub(crate) fn new(args: &TrainArgs, seed: u64, verbosity: Verbosity) -> Self {
        let budget = Budget::of(args);
        let bar =
            (verbosity == Verbosity::Progress && std::io::stderr().is_terminal()).then(|| {
                let bar = ProgressBar::new(budget.length());
                let style = ProgressStyle::with_template(
                    "seed {prefix} {bar:30} {percent:>3}%  {msg}  {elapsed} (eta {eta})",
                )
                .unwrap_or_else(|_| ProgressStyle::default_bar());
                bar.set_style(style);
                bar.set_prefix(seed.to_string());
                bar
            });
        Self {
            seed,
            verbosity,
            budget,
            bar,
        }
    }

    /// Says the run continues after `generation` generations.
    pub(crate) fn resuming<G>(&self, state: &RunState<G>) {
        match &self.bar {
            Some(_) => self.update(state),
            None if self.verbosity == Verbosity::Progress => {
                eprintln!(
                    "seed {}: resuming after generation {}",
                    self.seed, state.generation
                );
            }
            None => {}
        }
    }

    /// Shows the run after its latest generation.
    pub(crate) fn update<G>(&self, state: &RunState<G>) {
        let Some(last) = state.history.last() else {
            return;
        };
        let steps = state.env_steps.last().copied().unwrap_or(0);
        let seconds = last.elapsed_seconds;
        let held_out = state
            .held_out_returns
            .last()
            .map(|h| format!(", held-out {h:.1}"))
            .unwrap_or_default();
        let rate = if seconds > 0.0 {
            format!(", {:.0} steps/s", steps as f64 / seconds)
        } else {
            String::new()
        };
        match (&self.bar, self.verbosity) {
            (Some(b), _) => {
                b.set_position(self.budget.position(state.generation, steps, seconds));
                b.set_message(format!(
                    "gen {}, best training {:.1}{held_out}{rate}",
                    last.generation, last.best_fitness
                ));
            }
            (None, Verbosity::Progress) => eprintln!(
                "  generation {:>3}: best training return {:>9.1}{held_out} ({steps} steps, {seconds:.0} s)",
                last.generation, last.best_fitness
            ),
            (None, Verbosity::Quiet) => {}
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bar_measures_the_budget_that_bounds_the_run() {
        assert_eq!(Budget::Steps(1000).position(3, 400, 9.0), 400);
        assert_eq!(Budget::Steps(1000).position(3, 4000, 9.0), 1000);
        assert_eq!(Budget::Seconds(60.0).position(3, 400, 9.5), 9);
        assert_eq!(Budget::Generations(10).position(3, 400, 9.0), 3);
        assert_eq!(Budget::Seconds(0.5).length(), 1);
    }
}
