//! ENE on our native environments against the reference's ENE on
//! gymnasium (bench-peers' control cases): the cases, and their quality at
//! equal generations, judged by a rank test.

use plan_experiments::stats::{MedianCi, mann_whitney_p};
use serde::Serialize;

use crate::control::{self, ControlRun, PolicyKind, Task};

/// The cases compared: CartPole with PLAN genomes; Pendulum with MLP
/// genomes (which can solve it) and with PLAN genomes (which cannot, so
/// only the cost of a generation compares).
pub const CASES: [(Task, PolicyKind); 3] = {
    let [cartpole, _, _, pendulum] = control::TASKS;
    // The reference needs about 1.5 s a Pendulum generation at pop 50 × 3
    // episodes: a smaller budget than reproduce-paper's.
    let pendulum = Task {
        population: 50,
        episodes: 3,
        ..pendulum
    };
    [
        (cartpole, PolicyKind::Plan),
        (
            Task {
                generations: 200,
                ..pendulum
            },
            PolicyKind::Mlp,
        ),
        (
            Task {
                generations: 20,
                ..pendulum
            },
            PolicyKind::Plan,
        ),
    ]
};

/// Quality at equal generations: each run's best held-out return within
/// the generations the reference's run of the same seed reached (its
/// wall-clock budget may cut it short of the generation budget), capped at
/// the threshold.
#[derive(Debug, Serialize)]
pub struct Quality {
    /// Our scores' median and interval.
    pub ours: Option<MedianCi>,
    /// The reference's.
    pub reference: Option<MedianCi>,
    /// Our scores, seed by seed.
    pub ours_scores: Vec<f64>,
    /// The reference's.
    pub reference_scores: Vec<f64>,
    /// Two-sided Mann–Whitney p-value of ours against the reference's.
    pub p_value: Option<f64>,
    /// Ours lower at p < 0.05: the failure the search-quality issue
    /// forbids.
    pub ours_significantly_worse: bool,
}

impl Quality {
    /// `ours` and `reference`, runs of the same seeds in order, on `task`.
    pub fn of(task: &Task, ours: &[ControlRun], reference: &[ControlRun]) -> Self {
        let r: Vec<f64> = reference
            .iter()
            .map(|r| r.best_held_out.min(task.threshold))
            .collect();
        let o: Vec<f64> = ours
            .iter()
            .zip(reference)
            .map(|(o, r)| {
                o.curve
                    .iter()
                    .take(r.generations.max(1))
                    .map(|p| p.held_out)
                    .fold(f64::NEG_INFINITY, f64::max)
                    .min(task.threshold)
            })
            .collect();
        let p_value = mann_whitney_p(&o, &r);
        let (mo, mr) = (MedianCi::of(&o), MedianCi::of(&r));
        Self {
            ours_significantly_worse: p_value.is_some_and(|p| p < 0.05)
                && mo.zip(mr).is_some_and(|(o, r)| o.median < r.median),
            ours: mo,
            reference: mr,
            ours_scores: o,
            reference_scores: r,
            p_value,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::Point;

    /// A run whose generations logged `curve` (held-out returns).
    fn run(curve: &[f64]) -> ControlRun {
        ControlRun {
            seed: 0,
            generations: curve.len(),
            seconds: 1.0,
            solved_generation: None,
            solved_seconds: None,
            best_held_out: curve.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            test_return: None,
            env_steps: None,
            curve: curve
                .iter()
                .map(|&held_out| Point {
                    seconds: 0.0,
                    env_steps: 0,
                    held_out,
                })
                .collect(),
        }
    }

    #[test]
    fn ours_is_judged_within_the_reference_s_generations_and_capped_at_the_threshold() {
        let (task, _) = CASES[0];
        // Ours reaches 10 000 only after the reference's two generations:
        // within them it has 100 + seed, the reference 400 + seed.
        let ours: Vec<ControlRun> = (0..6)
            .map(|s| run(&[50.0, 100.0 + s as f64, 10_000.0]))
            .collect();
        let reference: Vec<ControlRun> = (0..6).map(|s| run(&[400.0 + s as f64, 0.0])).collect();
        let q = Quality::of(&task, &ours, &reference);
        assert_eq!(
            q.ours_scores,
            (0..6).map(|s| 100.0 + s as f64).collect::<Vec<_>>()
        );
        assert!(q.p_value.is_some_and(|p| p < 0.05) && q.ours_significantly_worse);
        // Past the threshold both are the threshold: no difference.
        let high: Vec<ControlRun> = (0..6).map(|s| run(&[1e6 + s as f64])).collect();
        let q = Quality::of(&task, &high, &high);
        assert!(q.ours_scores.iter().all(|&s| s == task.threshold));
        assert!(!q.ours_significantly_worse);
    }
}
