//! The tasks of `compare-strategies` and one run of a strategy on one:
//! control tasks at an equal budget of environment steps, classification
//! at an equal budget of genome evaluations, each judged on data it never
//! trained on (held-out episodes; the test split).

use std::path::Path;
use std::process::Command;
use std::time::Instant;

use ene_control::{ControlParams, PolicyGenome, mlp_population, plan_population, train_search};
use ene_env::Environment;
use ene_evolve::{Genome, Search};
use ene_fitness::WalsWeights;
use ene_train::{GenomeScore, PlanGenome, Silent, score_plan_genome};
use plan_activations::{Activation, Potentiation};
use plan_core::{Dataset, Matrix, StandardScaler, split_indices};
use plan_fixtures::{Fixture, HeartSplit};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::Serialize;

use crate::compare_strategy::Strategy;
use crate::control::{HELD_OUT, on_env};
use crate::ene_binary::{EneBinary, Engine};

/// What a policy genome is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Policy {
    /// PLAN: one weight row per action output, no hidden layer.
    Plan,
    /// An MLP with 16 tanh hidden units.
    Mlp,
}

/// The data of a classification task.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Data {
    Heart(HeartSplit),
    /// The 80/20 stratified split of seed 0.
    Fixture(Fixture),
}

/// One task and its budget.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Kind {
    Control {
        env: &'static str,
        policy: Policy,
        threshold: f64,
        /// ENE's population (the others have their own sizes).
        population: usize,
        episodes: usize,
        /// Environment steps of the search, every strategy.
        steps: u64,
    },
    Classify {
        data: Data,
        population: usize,
        /// Genome evaluations, every strategy.
        evaluations: u64,
    },
    /// A task whose physics links a native library: run through `ene
    /// train` (built by the xtask after its setup).
    Native {
        engine: Engine,
        /// `ene train`'s `--env`.
        task: &'static str,
        threshold: Option<f64>,
        population: usize,
        episodes: usize,
        steps: u64,
        /// Further arguments of `ene train`.
        extra: &'static [&'static str],
        /// At most this many seeds (a run takes minutes).
        max_seeds: u64,
    },
}

/// `ene` with the native engines, built on first use.
pub(crate) struct Natives {
    python: String,
    built: Option<EneBinary>,
}

impl Natives {
    pub(crate) fn new(python: &str) -> Self {
        Self {
            python: python.into(),
            built: None,
        }
    }

    /// A command running `ene` with `engine`, or why there is none.
    fn command(&mut self, engine: Engine) -> Result<Command, String> {
        let python = &self.python;
        self.built
            .get_or_insert_with(|| EneBinary::build(python))
            .command(engine)
    }
}

/// A task of the comparison.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Task {
    pub(crate) id: &'static str,
    pub(crate) kind: Kind,
}

const fn control(
    id: &'static str,
    env: &'static str,
    policy: Policy,
    threshold: f64,
    population: usize,
    episodes: usize,
    steps: u64,
) -> Task {
    Task {
        id,
        kind: Kind::Control {
            env,
            policy,
            threshold,
            population,
            episodes,
            steps,
        },
    }
}

const fn classify(id: &'static str, data: Data, population: usize, evaluations: u64) -> Task {
    Task {
        id,
        kind: Kind::Classify {
            data,
            population,
            evaluations,
        },
    }
}

/// Every task, with ENE's population and episodes of reproduce-paper's
/// control rows (pop 50 × 3 episodes; Pendulum 100 × 10; Pusher 50 × 3
/// for 50 generations; LunarLander's PLAN setup, 300 × 3, raw
/// observations) and the paper's heart-disease budget (pop 100 × 100
/// generations).
pub(crate) const TASKS: [Task; 14] = [
    control(
        "cartpole",
        "CartPole-v1",
        Policy::Plan,
        475.0,
        50,
        3,
        1_500_000,
    ),
    control(
        "acrobot",
        "Acrobot-v1",
        Policy::Plan,
        -100.0,
        50,
        3,
        1_500_000,
    ),
    control(
        "mountaincar",
        "MountainCarContinuous-v0",
        Policy::Plan,
        90.0,
        50,
        3,
        3_000_000,
    ),
    control(
        "pendulum-mlp",
        "Pendulum-v1",
        Policy::Mlp,
        -200.0,
        100,
        10,
        20_000_000,
    ),
    control(
        "pendulum-plan",
        "Pendulum-v1",
        Policy::Plan,
        -200.0,
        100,
        10,
        10_000_000,
    ),
    classify("heart-0.2", Data::Heart(HeartSplit::Test20), 100, 10_000),
    classify("heart-0.9", Data::Heart(HeartSplit::Test90), 100, 10_000),
    classify("iris", Data::Fixture(Fixture::Iris), 50, 5_000),
    classify("wine", Data::Fixture(Fixture::Wine), 50, 5_000),
    classify(
        "breast_cancer",
        Data::Fixture(Fixture::BreastCancer),
        50,
        5_000,
    ),
    classify("digits", Data::Fixture(Fixture::Digits), 50, 5_000),
    Task {
        id: "pusher",
        kind: Kind::Native {
            engine: Engine::Mujoco,
            task: "pusher",
            threshold: None,
            population: 50,
            episodes: 3,
            steps: 750_000,
            extra: &[],
            max_seeds: 10,
        },
    },
    // 5 M steps, the budget of ENE's LunarLander bar (200 on 100
    // held-out episodes within 5 M steps); it was 15 M.
    Task {
        id: "lunarlander-plan",
        kind: Kind::Native {
            engine: Engine::Box2d,
            task: "lunarlander",
            threshold: Some(200.0),
            population: 300,
            episodes: 3,
            steps: 5_000_000,
            extra: &["--normalize", "false"],
            max_seeds: 10,
        },
    },
    // reproduce-paper's HalfCheetah-v5 row: PLAN, max-abs actions on raw
    // observations, pop 50 × 1 episode; 3000 is random search's bar.
    Task {
        id: "halfcheetah",
        kind: Kind::Native {
            engine: Engine::Mujoco,
            task: "halfcheetah",
            threshold: Some(3000.0),
            population: 50,
            episodes: 1,
            steps: 10_000_000,
            extra: &["--action-map", "max-abs", "--normalize", "false"],
            max_seeds: 5,
        },
    },
];

/// The share of each budget `--quick` spends.
const QUICK_SHARE: u64 = 4;

impl Task {
    /// The threshold a control task is solved at.
    pub(crate) fn threshold(&self) -> Option<f64> {
        match self.kind {
            Kind::Control { threshold, .. } => Some(threshold),
            Kind::Native { threshold, .. } => threshold,
            Kind::Classify { .. } => None,
        }
    }

    /// The seeds it runs of the `seeds` asked for (a native task's runs
    /// take minutes, so it caps them).
    pub(crate) fn seeds(&self, seeds: u64) -> u64 {
        match self.kind {
            Kind::Native { max_seeds, .. } => seeds.min(max_seeds),
            _ => seeds,
        }
    }

    /// Whether it is scored on returns (a control task).
    pub(crate) fn is_control(&self) -> bool {
        !matches!(self.kind, Kind::Classify { .. })
    }

    /// The budget, for the report.
    pub(crate) fn budget(&self) -> String {
        match self.kind {
            Kind::Control {
                steps, episodes, ..
            }
            | Kind::Native {
                steps, episodes, ..
            } => format!("{steps} environment steps ({episodes} episodes an evaluation)"),
            Kind::Classify { evaluations, .. } => format!("{evaluations} evaluations"),
        }
    }

    /// What the score is.
    pub(crate) fn measure(&self) -> &'static str {
        match self.kind {
            Kind::Control { .. } | Kind::Native { .. } => "mean return over 10 held-out episodes",
            Kind::Classify { .. } => "test accuracy",
        }
    }

    /// What the x axis of its curve counts.
    pub(crate) fn x_label(&self) -> &'static str {
        if self.is_control() {
            "environment steps"
        } else {
            "genome evaluations"
        }
    }

    /// The task on a quarter of its budget: `--quick` checks that every
    /// strategy runs and reports, not how far it gets.
    pub(crate) fn quick(mut self) -> Task {
        match &mut self.kind {
            Kind::Control { steps, .. } | Kind::Native { steps, .. } => *steps /= QUICK_SHARE,
            Kind::Classify { evaluations, .. } => *evaluations /= QUICK_SHARE,
        }
        self
    }

    /// The budget on that axis.
    pub(crate) fn x_budget(&self) -> f64 {
        match self.kind {
            Kind::Control { steps, .. } | Kind::Native { steps, .. } => steps as f64,
            Kind::Classify { evaluations, .. } => evaluations as f64,
        }
    }
}

/// One point of a run's curve: after `evaluations` genome evaluations
/// (`env_steps` steps, for control), the score of the strategy's answer.
#[derive(Debug, Clone, Copy, Serialize)]
pub(crate) struct Point {
    pub(crate) evaluations: u64,
    pub(crate) env_steps: Option<u64>,
    pub(crate) score: f64,
}

impl Point {
    /// Its position on the task's x axis.
    pub(crate) fn x(&self) -> f64 {
        self.env_steps.unwrap_or(self.evaluations) as f64
    }
}

/// One run of one strategy on one task.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct Run {
    pub(crate) seed: u64,
    /// The score of the answer after the whole budget.
    pub(crate) score: f64,
    /// The first point at or past the threshold, if any.
    pub(crate) reached: Option<Point>,
    pub(crate) evaluations: u64,
    pub(crate) env_steps: Option<u64>,
    pub(crate) seconds: f64,
    #[serde(skip)]
    pub(crate) curve: Vec<Point>,
}

impl Run {
    fn of(seed: u64, curve: Vec<Point>, threshold: Option<f64>, seconds: f64) -> Self {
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

/// The runs of `strategy` on `task`, seeds `0..seeds` (at most
/// a native task's `max_seeds`); a native task whose library could
/// not be set up is an `Ok(Err(why))`.
pub(crate) fn runs(
    task: &Task,
    strategy: Strategy,
    seeds: u64,
    natives: &mut Natives,
    out: &Path,
) -> Result<Result<Vec<Run>, String>, String> {
    if let Kind::Native {
        engine,
        task: name,
        threshold,
        population,
        episodes,
        steps,
        extra,
        max_seeds,
    } = task.kind
    {
        let mut cmd = match natives.command(engine) {
            Ok(cmd) => cmd,
            Err(why) => return Ok(Err(why)),
        };
        let Some(flags) = strategy.train_flags() else {
            return Ok(Err(format!(
                "{} is not a flag of `ene train`",
                strategy.id()
            )));
        };
        let json = out.join(format!("{}-{}.json", task.id, strategy.id()));
        cmd.args(["train", "--env", name, "--policy", "plan"])
            .args(&flags)
            .args(["--seeds", &seeds.min(max_seeds).to_string()])
            .args(["--population", &population.to_string()])
            .args(["--episodes", &episodes.to_string()])
            .args(["--generations", "1000000", "--held-out", "10"])
            .args(["--steps", &steps.to_string()])
            .args(extra)
            .arg("--json")
            .arg(&json);
        if let Err(why) =
            crate::native::succeed(&mut cmd, &format!("{} · {}", task.id, strategy.id()))
        {
            return Ok(Err(why));
        }
        let log = crate::native::read_train_log(&json)?;
        let _ = std::fs::remove_file(&json);
        return Ok(Ok(log
            .runs
            .iter()
            .map(|r| {
                let curve = r
                    .curve
                    .iter()
                    .map(|p| Point {
                        evaluations: 0,
                        env_steps: Some(p.env_steps),
                        score: p.held_out,
                    })
                    .collect();
                Run::of(r.seed, curve, threshold, r.seconds)
            })
            .collect()));
    }
    Ok((0..seeds).map(|seed| run(task, strategy, seed)).collect())
}

/// Runs `strategy` on `task` from `seed`.
fn run(task: &Task, strategy: Strategy, seed: u64) -> Result<Run, String> {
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
                .held_out(HELD_OUT)
                .normalize_observations(true)
                .env_step_budget(steps)
                .build()
                .map_err(|e| e.to_string())?;
            on_env!(env, |e| control_run(
                &e, policy, &params, strategy, threshold
            ))
        }
        Kind::Classify {
            data,
            population,
            evaluations,
        } => {
            let (train, test) = load(data)?;
            classify_run(&train, &test, population, evaluations, strategy, seed)
        }
        Kind::Native { .. } => Err(format!("{} runs through its crate's example", task.id)),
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
    let mut search = strategy.search(population, start, params.seed())?;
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
    let mut search: Box<dyn Search<PlanGenome>> = strategy.search(genomes, start, seed)?;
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

    #[test]
    fn every_strategy_spends_the_budget_and_repeats_for_a_seed() {
        let task = classify("iris", Data::Fixture(Fixture::Iris), 10, 200);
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
        let task = control(
            "cartpole",
            "CartPole-v1",
            Policy::Plan,
            475.0,
            20,
            2,
            60_000,
        );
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

    #[test]
    fn quick_keeps_every_task_but_a_quarter_of_its_budget() {
        for task in TASKS {
            let quick = task.quick();
            assert_eq!(quick.id, task.id);
            assert_eq!(quick.x_budget() * 4.0, task.x_budget(), "{}", task.id);
            assert_eq!(quick.threshold(), task.threshold());
        }
    }
}
