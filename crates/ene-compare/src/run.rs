//! One run of a strategy on an in-process task: the control tasks through
//! ene-control's loop over any search, classification through one
//! generation loop of its own here (a genome's fitness is WALS on the
//! training split, its score the test accuracy of the search's answer).

use std::time::Instant;

use ene_cli::{WithEnv, held_out_range};
use ene_control::{ControlParams, PolicyGenome, mlp_population, plan_population, train_search};
use ene_env::Environment;
use ene_evolve::{Genome, Search};
use ene_fitness::WalsWeights;
use ene_train::{GenomeScore, PlanGenome, Silent, score_plan_genome};
use plan_activations::{Activation, Potentiation};
use plan_core::{Dataset, Matrix, StandardScaler, split_indices};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::error::CompareError;
use crate::strategy::Strategy;
use crate::task::{Data, Kind, Policy, Task};

/// Held-out episodes that judge a control run's answers.
pub const HELD_OUT: u64 = 10;

/// One point of a run's curve: after `evaluations` genome evaluations
/// (`env_steps` steps, for control), the score of the strategy's answer.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct Point {
    /// Genome evaluations so far (0 for a native run, which logs steps).
    pub evaluations: u64,
    /// Environment steps so far (control).
    pub env_steps: Option<u64>,
    /// The score of the answer.
    pub score: f64,
}

impl Point {
    /// Its position on the task's x axis.
    pub fn x(&self) -> f64 {
        self.env_steps.unwrap_or(self.evaluations) as f64
    }
}

/// One run of one strategy on one task.
#[derive(Debug, Clone, Serialize)]
pub struct Run {
    /// Its seed.
    pub seed: u64,
    /// The score of the answer after the whole budget.
    pub score: f64,
    /// The first point at or past the threshold, if any.
    pub reached: Option<Point>,
    /// The budget it spent.
    pub evaluations: u64,
    /// See `evaluations`.
    pub env_steps: Option<u64>,
    /// Wall-clock seconds.
    pub seconds: f64,
    /// A point per generation.
    #[serde(skip)]
    pub curve: Vec<Point>,
}

impl Run {
    pub(crate) fn of(seed: u64, curve: Vec<Point>, threshold: Option<f64>, seconds: f64) -> Self {
        let last = curve.last().copied().unwrap_or(Point {
            evaluations: 0,
            env_steps: None,
            score: f64::NAN,
        });
        Self {
            seed,
            score: last.score,
            reached: threshold.and_then(|t| curve.iter().find(|p| p.score >= t).copied()),
            evaluations: last.evaluations,
            env_steps: last.env_steps,
            seconds,
            curve,
        }
    }
}

/// Runs `strategy` on an in-process `task` (a classic control task or
/// classification) from `seed`.
pub fn run(task: &Task, strategy: Strategy, seed: u64) -> Result<Run, CompareError> {
    let what = || format!("{} · {} · seed {seed}", task.id, strategy.id());
    match task.kind {
        Kind::Control {
            env,
            policy,
            threshold,
            population,
            episodes,
            steps,
        } => {
            let params = ControlParams::builder()
                .population(population)
                .generations(1_000_000)
                .episodes(episodes)
                .seed(seed)
                .held_out(held_out_range(HELD_OUT))
                .normalize_observations(true)
                .env_step_budget(steps)
                .build()
                .map_err(|e| CompareError::run(what(), e))?;
            let work = ControlWork {
                policy,
                params: &params,
                strategy,
                threshold,
            };
            env.with_env(work)
                .map_err(|e| CompareError::run(what(), e))?
                .map_err(|e| CompareError::run(what(), e))
        }
        Kind::Classify {
            data,
            population,
            evaluations,
        } => {
            let (train, test) = load(data).map_err(|e| CompareError::run(what(), e))?;
            classify_run(&train, &test, population, evaluations, strategy, seed)
                .map_err(|e| CompareError::run(what(), e))
        }
        Kind::Native { task: id, .. } => Err(CompareError::run(
            what(),
            format!("{} runs through `ene train`", id.name()),
        )),
    }
}

/// A control run on whichever environment the task's id names.
struct ControlWork<'a> {
    policy: Policy,
    params: &'a ControlParams,
    strategy: Strategy,
    threshold: f64,
}

impl WithEnv for ControlWork<'_> {
    type Output = Result<Run, String>;

    fn run<E: Environment + Clone + Sync + 'static>(self, env: E) -> Self::Output {
        control_run(
            &env,
            self.policy,
            self.params,
            self.strategy,
            self.threshold,
        )
    }
}

fn control_run<E: Environment + Clone + Sync>(
    env: &E,
    policy: Policy,
    params: &ControlParams,
    strategy: Strategy,
    threshold: f64,
) -> Result<Run, String> {
    let outputs = env.action_space().outputs();
    let inputs = params.features().dim(env.observation_dim());
    let err = |e: &dyn std::fmt::Display| e.to_string();
    match policy {
        Policy::Plan => {
            // The population ene-control's trainers start from.
            let population = plan_population(env, params).map_err(|e| err(&e))?;
            let start = PlanGenome::new(
                Matrix::zeros(outputs, inputs).map_err(|e| err(&e))?,
                &Potentiation::linear(),
            );
            control_with(env, params, strategy, population, start, threshold)
        }
        Policy::Mlp => {
            let population =
                mlp_population(env, &[16], Some(Activation::Tanh), params).map_err(|e| err(&e))?;
            let mut start = population[0].clone();
            start.chromosomes_mut().zero_weights();
            control_with(env, params, strategy, population, start, threshold)
        }
    }
}

fn control_with<E, G>(
    env: &E,
    params: &ControlParams,
    strategy: Strategy,
    population: Vec<G>,
    start: G,
    threshold: f64,
) -> Result<Run, String>
where
    E: Environment + Clone + Sync,
    G: PolicyGenome + 'static,
{
    let t = Instant::now();
    let mut search = strategy
        .search(population, start, params.seed())
        .map_err(|e| e.to_string())?;
    let per_generation = search.ask().len() as u64;
    let result =
        train_search(env, params, search.as_mut(), &mut Silent).map_err(|e| e.to_string())?;
    let curve = result
        .held_out_returns
        .iter()
        .zip(&result.env_steps)
        .enumerate()
        .map(|(g, (&score, &steps))| Point {
            evaluations: (g as u64 + 1) * per_generation,
            env_steps: Some(steps),
            score,
        })
        .collect();
    Ok(Run::of(
        params.seed(),
        curve,
        Some(threshold),
        t.elapsed().as_secs_f64(),
    ))
}

/// The (train, test) split of a data set.
fn load(data: Data) -> Result<(Dataset, Dataset), String> {
    match data {
        Data::Heart(split) => split.load().map_err(|e| e.to_string()),
        Data::Fixture(f) => {
            let d = f.load().map_err(|e| e.to_string())?;
            let (tr, te) = split_indices(&d, 0.2, 0, true).map_err(|e| e.to_string())?;
            let part = |i: &[usize]| d.subset(i).map_err(|e| e.to_string());
            Ok((part(&tr)?, part(&te)?))
        }
    }
}

/// A data set on standard-scaled inputs (the scaler fitted on training).
struct Scaled {
    x: Matrix,
    targets: Vec<usize>,
}

/// ene-train's score of `genome` on `data` (an overflowing genome, or
/// one that does not fit, scores as the worst).
fn score(genome: &PlanGenome, data: &Scaled, classes: &plan_core::Classes) -> GenomeScore {
    score_plan_genome(genome, data.x.view(), &data.targets, classes).unwrap_or(GenomeScore {
        accuracy: 0.0,
        loss: f64::MAX,
    })
}

/// WALS on the training data (the fitness ENE trains PLAN on).
fn fitness(genome: &PlanGenome, data: &Scaled, classes: &plan_core::Classes) -> f64 {
    score(genome, data, classes).fitness(WalsWeights::default())
}

/// Accuracy on `data`.
fn accuracy(genome: &PlanGenome, data: &Scaled, classes: &plan_core::Classes) -> f64 {
    score(genome, data, classes).accuracy
}

fn classify_run(
    train: &Dataset,
    test: &Dataset,
    population: usize,
    evaluations: u64,
    strategy: Strategy,
    seed: u64,
) -> Result<Run, String> {
    let t = Instant::now();
    let err = |e: &dyn std::fmt::Display| e.to_string();
    let scaler = StandardScaler::fit(train.x()).map_err(|e| err(&e))?;
    let scaled = |d: &Dataset| -> Result<Scaled, String> {
        Ok(Scaled {
            x: scaler.transform(d.x()).map_err(|e| err(&e))?,
            targets: d.targets().to_vec(),
        })
    };
    let (tr, te) = (scaled(train)?, scaled(test)?);
    let classes = train.classes();
    let (k, f) = (train.n_classes(), train.n_features());
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let genomes = (0..population)
        .map(|_| PlanGenome::random(k, f, &mut rng))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| err(&e))?;
    let start = PlanGenome::new(
        Matrix::zeros(k, f).map_err(|e| err(&e))?,
        &Potentiation::linear(),
    );
    let mut search: Box<dyn Search<PlanGenome>> =
        strategy.search(genomes, start, seed).map_err(|e| err(&e))?;
    let mut curve = Vec::new();
    while search.evaluations() < evaluations {
        let scores: Vec<f64> = search
            .ask()
            .par_iter()
            .map(|g| fitness(g, &tr, classes))
            .collect();
        search.tell(&scores).map_err(|e| err(&e))?;
        let answer = search.recommend().ok_or("no answer after a tell")?;
        curve.push(Point {
            evaluations: search.evaluations(),
            env_steps: None,
            score: accuracy(&answer, &te, classes),
        });
    }
    Ok(Run::of(seed, curve, None, t.elapsed().as_secs_f64()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use ene_cli::TaskId;
    use plan_fixtures::Fixture;

    #[test]
    fn every_strategy_spends_the_budget_and_repeats_for_a_seed() {
        let task = Task {
            id: "iris",
            kind: Kind::Classify {
                data: Data::Fixture(Fixture::Iris),
                population: 10,
                evaluations: 200,
            },
        };
        for strategy in Strategy::all(false) {
            let a = run(&task, strategy, 3).unwrap_or_else(|e| panic!("{e}"));
            assert!(a.evaluations >= 200, "{}: {}", strategy.id(), a.evaluations);
            assert!((0.0..=1.0).contains(&a.score));
            assert!(
                a.curve
                    .windows(2)
                    .all(|w| w[0].evaluations < w[1].evaluations)
            );
            let b = run(&task, strategy, 3).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(a.score, b.score, "{}", strategy.id());
        }
    }

    #[test]
    fn a_control_run_stops_at_its_step_budget_and_finds_the_threshold() {
        let task = Task {
            id: "cartpole",
            kind: Kind::Control {
                env: TaskId::CartPole,
                policy: Policy::Plan,
                threshold: 475.0,
                population: 20,
                episodes: 2,
                steps: 60_000,
            },
        };
        let r = run(&task, Strategy::Cmaes, 0).unwrap_or_else(|e| panic!("{e}"));
        let steps: Vec<u64> = r.curve.iter().filter_map(|p| p.env_steps).collect();
        assert!(steps.last().is_some_and(|&s| s >= 60_000));
        assert!(steps.len() < 2 || steps[steps.len() - 2] < 60_000);
        // Both outcomes are checked: the first point at the threshold, or
        // none when no point reached it.
        match r.reached {
            Some(p) => {
                assert!(p.score >= 475.0);
                assert!(
                    r.curve
                        .iter()
                        .take_while(|q| q.evaluations < p.evaluations)
                        .all(|q| q.score < 475.0)
                );
            }
            None => assert!(r.curve.iter().all(|q| q.score < 475.0)),
        }
    }
}
