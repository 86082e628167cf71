//! The MuJoCo rows of `reproduce-paper`: ENE on HalfCheetah-v5 (and the
//! paper's variant of it), Pusher-v5 and Humanoid-v5, natively. The setup
//! (`setup-mujoco`) runs first; the runs go through ene-mujoco's `train`
//! example, built here with MuJoCo linked (the xtask itself cannot link
//! it: it must build where the library is absent). Without Python or pip,
//! every row says it was skipped, why and how to fix it.

use std::path::Path;
use std::process::Command;

use plan_plot::{LinePanel, Series, line_panels};
use serde::Deserialize;

use crate::control::{ControlEntry, ControlRun, Point};

/// One MuJoCo experiment and its budget.
struct Experiment {
    id: &'static str,
    /// The example's `--task`.
    task: &'static str,
    policy: &'static str,
    describe: &'static str,
    population: usize,
    episodes: usize,
    generations: usize,
    quick_generations: usize,
    threshold: Option<f64>,
    /// Wall-clock cap of a run in the full budget, seconds (a run stops
    /// after the generation that passes it).
    seconds: Option<f64>,
    /// Further arguments of the example.
    extra: &'static [&'static str],
    /// The figure it is drawn in.
    figure: &'static str,
    note: Option<&'static str>,
}

const EXPERIMENTS: [Experiment; 6] = [
    Experiment {
        id: "control-halfcheetah-plan",
        task: "halfcheetah",
        policy: "plan",
        describe: "ENE + PLAN policy (no hidden layer), max-abs actions",
        population: 50,
        episodes: 1,
        generations: 100,
        quick_generations: 15,
        threshold: Some(3000.0),
        seconds: Some(90.0),
        extra: &["--action-map", "max-abs", "--normalize", "false"],
        figure: "control-halfcheetah.png",
        note: None,
    },
    Experiment {
        id: "control-halfcheetah-mlp",
        task: "halfcheetah",
        policy: "mlp",
        describe: "ENE + MLP policy (16 tanh hidden), max-abs actions",
        population: 50,
        episodes: 1,
        generations: 100,
        quick_generations: 15,
        threshold: Some(3000.0),
        seconds: Some(45.0),
        extra: &[
            "--action-map",
            "max-abs",
            "--normalize",
            "false",
            "--hidden",
            "16",
        ],
        figure: "control-halfcheetah.png",
        note: None,
    },
    Experiment {
        id: "control-halfcheetah-paper-plan",
        task: "halfcheetah-paper",
        policy: "plan",
        describe: "ENE + PLAN policy, the paper's setup (timestep 0.003 s, max-abs actions, no activation additions)",
        population: 50,
        episodes: 1,
        generations: 100,
        quick_generations: 15,
        threshold: Some(4000.0),
        seconds: Some(200.0),
        extra: &[],
        figure: "control-halfcheetah-paper.png",
        note: Some(
            "paper (figure 9): about 4000 in about 200 s, as the best training episode of a generation",
        ),
    },
    Experiment {
        id: "control-pusher-plan",
        task: "pusher",
        policy: "plan",
        describe: "ENE + PLAN policy (no hidden layer)",
        population: 50,
        episodes: 3,
        generations: 50,
        quick_generations: 15,
        threshold: None,
        seconds: None,
        extra: &[],
        figure: "control-pusher.png",
        note: None,
    },
    Experiment {
        id: "control-pusher-mlp",
        task: "pusher",
        policy: "mlp",
        describe: "ENE + MLP policy (16 tanh hidden)",
        population: 50,
        episodes: 3,
        generations: 50,
        quick_generations: 15,
        threshold: None,
        seconds: None,
        extra: &["--hidden", "16"],
        figure: "control-pusher.png",
        note: None,
    },
    Experiment {
        id: "control-humanoid-plan",
        task: "humanoid",
        policy: "plan",
        describe: "ENE + PLAN policy (no hidden layer)",
        population: 50,
        episodes: 1,
        generations: 100,
        quick_generations: 8,
        threshold: None,
        seconds: Some(45.0),
        extra: &[],
        figure: "control-humanoid.png",
        note: None,
    },
];

impl Experiment {
    /// The generation budget, full or quick.
    fn generations(&self, quick: bool) -> usize {
        if quick {
            self.quick_generations
        } else {
            self.generations
        }
    }
}

/// The example's JSON (ene-mujoco/examples/train.rs).
#[derive(Deserialize)]
struct Output {
    env: String,
    runs: Vec<Run>,
}

#[derive(Deserialize)]
struct Run {
    seed: u64,
    seconds: f64,
    solved_generation: Option<usize>,
    best_held_out: f64,
    curve: Vec<Generation>,
}

#[derive(Deserialize)]
struct Generation {
    seconds: f64,
    env_steps: u64,
    held_out: f64,
    best_training: f64,
}

/// The MuJoCo rows: `seeds` runs each, capped at 3 (these runs take
/// minutes), or one run on the quick budgets if `quick`.
pub(crate) fn experiments(
    seeds: u64,
    quick: bool,
    python: &str,
    out: &Path,
) -> Result<Vec<ControlEntry>, String> {
    let seeds = if quick { 1 } else { seeds.min(3) };
    let binary = match crate::mujoco_setup::ensure(python)
        .and_then(|dir| crate::mujoco_setup::build_examples(&dir))
    {
        Ok(binary) => binary,
        Err(reason) => {
            eprintln!("[reproduce-paper] MuJoCo rows skipped: {reason}");
            return Ok(EXPERIMENTS
                .iter()
                .map(|e| {
                    entry(
                        e,
                        String::new(),
                        Vec::new(),
                        Some(format!("skipped: {reason}")),
                        quick,
                    )
                })
                .collect());
        }
    };
    let mut entries = Vec::new();
    for e in &EXPERIMENTS {
        eprintln!("[reproduce-paper] {}: {seeds} seeds", e.id);
        let json = out.join(format!("{}.json", e.id));
        let generations = e.generations(quick);
        let mut cmd = Command::new(binary.join("train"));
        cmd.args(["--task", e.task, "--policy", e.policy])
            .args(["--seeds", &seeds.to_string()])
            .args(["--population", &e.population.to_string()])
            .args(["--episodes", &e.episodes.to_string()])
            .args(["--generations", &generations.to_string()])
            .args(e.extra)
            .arg("--json")
            .arg(&json);
        if let Some(t) = e.threshold {
            cmd.args(["--target", &t.to_string()]);
        }
        if let (Some(limit), false) = (e.seconds, quick) {
            cmd.args(["--seconds", &limit.to_string()]);
        }
        let status = cmd
            .status()
            .map_err(|err| format!("{}: {err}", binary.display()))?;
        if !status.success() {
            return Err(format!("{}: the MuJoCo run failed ({status})", e.id));
        }
        let (env, runs, best_training) = read_train_output(&json)?;
        let _ = std::fs::remove_file(&json);
        let note = [
            e.note.map(str::to_owned),
            Some(format!(
                "best training episode of a generation (the paper's measure): {}",
                best_training
                    .iter()
                    .map(|b| format!("{b:.0}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            )),
        ]
        .into_iter()
        .flatten()
        .collect::<Vec<_>>()
        .join("; ");
        entries.push(entry(e, env, runs, Some(note), quick));
    }
    figures(&entries, out)?;
    Ok(entries)
}

/// The JSON that ene-mujoco's `train` example wrote to `path`: the
/// environment's name, the runs, and each run's best training episode.
pub(crate) fn read_train_output(
    path: &Path,
) -> Result<(String, Vec<ControlRun>, Vec<f64>), String> {
    let text = std::fs::read_to_string(path).map_err(|err| format!("{}: {err}", path.display()))?;
    let output: Output =
        serde_json::from_str(&text).map_err(|err| format!("{}: {err}", path.display()))?;
    let best_training = output
        .runs
        .iter()
        .map(|r| {
            r.curve
                .iter()
                .map(|g| g.best_training)
                .fold(f64::NEG_INFINITY, f64::max)
        })
        .collect();
    Ok((
        output.env,
        output.runs.iter().map(run).collect(),
        best_training,
    ))
}

fn run(r: &Run) -> ControlRun {
    ControlRun {
        seed: r.seed,
        generations: r.curve.len(),
        seconds: r.seconds,
        solved_generation: r.solved_generation,
        solved_seconds: r
            .solved_generation
            .and_then(|g| r.curve.get(g))
            .map(|g| g.seconds),
        best_held_out: r.best_held_out,
        env_steps: r.curve.last().map(|g| g.env_steps),
        curve: r
            .curve
            .iter()
            .map(|g| Point {
                seconds: g.seconds,
                env_steps: g.env_steps,
                held_out: g.held_out,
            })
            .collect(),
    }
}

fn entry(
    e: &Experiment,
    env: String,
    runs: Vec<ControlRun>,
    note: Option<String>,
    quick: bool,
) -> ControlEntry {
    let generations = e.generations(quick);
    ControlEntry {
        id: e.id.into(),
        environment: if env.is_empty() { e.task.into() } else { env },
        method: e.describe.into(),
        threshold: e.threshold,
        budget: format!(
            "pop {} × {} episode{}, ≤ {generations} generations{}",
            e.population,
            e.episodes,
            if e.episodes == 1 { "" } else { "s" },
            match (e.seconds, quick) {
                (Some(limit), false) => format!(" or {limit:.0} s"),
                _ => String::new(),
            }
        ),
        figures: if runs.is_empty() {
            Vec::new()
        } else {
            vec![e.figure.into()]
        },
        runs,
        note,
    }
}

/// One figure per task: held-out return of each generation's best against
/// environment steps and against seconds, a line per run.
fn figures(entries: &[ControlEntry], out: &Path) -> Result<(), String> {
    let mut names: Vec<&str> = EXPERIMENTS.iter().map(|e| e.figure).collect();
    names.dedup();
    for figure in names {
        let mine: Vec<&ControlEntry> = entries
            .iter()
            .filter(|e| e.figures.iter().any(|f| f == figure))
            .collect();
        let Some(first) = mine.first() else { continue };
        let panel = |x_label: &str, x: fn(&Point) -> f64| LinePanel {
            caption: format!("{}, against {x_label}", first.environment),
            x_label: x_label.into(),
            series: mine
                .iter()
                .enumerate()
                .flat_map(|(colour, e)| {
                    e.runs.iter().map(move |r| Series {
                        name: e.method.clone(),
                        points: r.curve.iter().map(|p| (x(p), p.held_out)).collect(),
                        colour,
                    })
                })
                .collect(),
            reference: first.threshold.map(|t| ("threshold".into(), t)),
        };
        eprintln!("[reproduce-paper] figure: {figure}");
        line_panels(
            &format!(
                "ENE on {}: held-out return (10 episodes) of each generation's best genome",
                first.environment
            ),
            &[
                panel("environment steps (millions)", |p| p.env_steps as f64 / 1e6),
                panel("seconds", |p| p.seconds),
            ],
            2,
            &out.join(figure),
        )
        .map_err(|e| e.to_string())?;
    }
    Ok(())
}
