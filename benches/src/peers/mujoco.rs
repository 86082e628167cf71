//! The MuJoCo part of `bench-peers`: native steps per second (one thread
//! and two) against gymnasium's `env.step`, one ENE generation on
//! HalfCheetah-v5 against the reference's `ene.evolver` driving gymnasium,
//! and Pusher-v5's held-out return against the reference's ENE at the
//! same budget. Our side runs ene-mujoco's examples (MuJoCo cannot be
//! linked into the xtask); the reference's side runs in a virtual
//! environment of its own (benches/peers/mujoco-requirements.txt).

use std::path::{Path, PathBuf};
use std::process::Command;

use serde::Serialize;

use super::steps::{StepsRow, number, print_steps, steps_row};
use plan_experiments::stats::median;
use plan_reproduce::control::{ControlRun, RunSummary};
use plan_setup::{EneBinary, Engine};

const VENV: &str = "target/peer-venv-mujoco";
const TASKS: [&str; 3] = ["HalfCheetah-v5", "Pusher-v5", "Humanoid-v5"];
/// Seconds each steps-per-second measurement runs.
const STEP_SECONDS: f64 = 3.0;
/// Pusher's budget on both sides.
const PUSHER: (usize, usize, usize) = (50, 3, 100);

/// The MuJoCo tasks against the reference: steps per second, a HalfCheetah
/// generation's cost, and Pusher's quality at the bench budget.
#[derive(Debug, Serialize)]
pub struct MujocoRows {
    steps: Vec<StepsRow>,
    /// Seconds of one HalfCheetah generation (PLAN, pop 50, one episode
    /// each): medians of alternating runs.
    generation_reference_s: f64,
    generation_ours_s: f64,
    generation_ratio: f64,
    pusher_ours: RunSummary,
    /// Ours with the paper's ENE (`--strategy ene-paper`).
    pusher_paper: RunSummary,
    pusher_reference: RunSummary,
    pusher_ours_held_out: Vec<f64>,
    pusher_paper_held_out: Vec<f64>,
    pusher_reference_held_out: Vec<f64>,
    /// Two-sided Mann–Whitney p-values of ours (at the defaults, and the
    /// paper's ENE) against the reference's best held-out returns.
    pusher_p_value: Option<f64>,
    pusher_paper_p_value: Option<f64>,
}

/// Runs the MuJoCo cases, alternating the two sides, `seeds` Pusher runs
/// each.
pub fn compare(python: &str, seeds: u64, rounds: usize) -> Result<MujocoRows, String> {
    let ene = EneBinary::build(python);
    let ours = ene.with(Engine::Mujoco)?;
    let reference = venv(python)?;
    let seconds = STEP_SECONDS.to_string();
    let mut steps = Vec::new();
    for env in TASKS {
        eprintln!("[bench-peers] mujoco: steps per second, {env}");
        steps.push(steps_row(
            env,
            rounds,
            || {
                let mut cmd = Command::new(&reference);
                cmd.args(["benches/peers/reference_mujoco.py", "steps", env, &seconds]);
                cmd
            },
            |threads| {
                let mut cmd = Command::new(ours);
                cmd.args(["--threads", &threads.to_string(), "bench", "steps"])
                    .args(["--env", env, "--seconds", &seconds]);
                cmd
            },
        )?);
    }
    eprintln!("[bench-peers] mujoco: one ENE generation on HalfCheetah-v5");
    let (mut theirs, mut mine) = (Vec::new(), Vec::new());
    for _ in 0..rounds {
        theirs.push(number(Command::new(&reference).args([
            "benches/peers/reference_mujoco.py",
            "generation",
            "3",
        ]))?);
        mine.push(number(Command::new(ours).args([
            "bench",
            "generation",
            "--env",
            "HalfCheetah-v5",
            "--generations",
            "3",
        ]))?);
    }
    let (generation_reference_s, generation_ours_s) = (
        median(theirs).unwrap_or(f64::NAN),
        median(mine).unwrap_or(f64::NAN),
    );
    eprintln!("[bench-peers] mujoco: Pusher-v5, {seeds} seeds a side");
    let states_file = Path::new("target/pusher-held-out-states.json");
    let status = Command::new(ours)
        .args(["start-states", "--env", "pusher", "--out"])
        .arg(states_file)
        .status()
        .map_err(|e| e.to_string())?;
    if !status.success() {
        return Err(format!(
            "writing Pusher's held-out states failed ({status})"
        ));
    }
    let states = std::fs::read_to_string(states_file).map_err(|e| e.to_string())?;
    let (pop, episodes, generations) = PUSHER;
    // Our side at its defaults, and with the paper's ENE, the reference's
    // algorithm (docs/ENE.md).
    let ours_run = |seed: u64, extra: &[&str]| -> Result<ControlRun, String> {
        let json = Path::new("target/pusher-ours.json");
        let status = Command::new(ours)
            .args(["train", "--env", "pusher", "--seeds", "1", "--seed"])
            .arg(seed.to_string())
            .args([
                "--population",
                &pop.to_string(),
                "--episodes",
                &episodes.to_string(),
            ])
            .args(["--generations", &generations.to_string(), "--json"])
            .arg(json)
            .args(extra)
            .stderr(std::process::Stdio::null())
            .status()
            .map_err(|e| e.to_string())?;
        if !status.success() {
            return Err(format!("our Pusher run failed ({status})"));
        }
        let log = plan_reproduce::native::read_train_log(json)?;
        let run = log.runs.first().ok_or("our Pusher run logged no run")?;
        Ok(plan_reproduce::native::control_run(run, None))
    };
    let (mut ours_runs, mut paper_runs, mut reference_runs) = (Vec::new(), Vec::new(), Vec::new());
    for seed in 0..seeds {
        ours_runs.push(ours_run(seed, &[])?);
        paper_runs.push(ours_run(seed, &["--strategy", "ene-paper"])?);
        let out = Command::new(&reference)
            .args(["benches/peers/reference_mujoco.py", "train", "Pusher-v5"])
            .args([pop, episodes, generations].map(|v| v.to_string()))
            .arg(seed.to_string())
            .arg(&states)
            .output()
            .map_err(|e| e.to_string())?;
        let text = String::from_utf8_lossy(&out.stdout);
        reference_runs.push(
            serde_json::from_str::<ControlRun>(text.trim()).map_err(|_| {
                format!(
                    "the reference's Pusher run printed {text:?} ({})",
                    out.status
                )
            })?,
        );
    }
    let held_out = |runs: &[ControlRun]| runs.iter().map(|r| r.best_held_out).collect::<Vec<_>>();
    let (ours_held_out, paper_held_out, reference_held_out) = (
        held_out(&ours_runs),
        held_out(&paper_runs),
        held_out(&reference_runs),
    );
    Ok(MujocoRows {
        steps,
        pusher_p_value: plan_experiments::stats::mann_whitney_p(
            &ours_held_out,
            &reference_held_out,
        ),
        pusher_paper_p_value: plan_experiments::stats::mann_whitney_p(
            &paper_held_out,
            &reference_held_out,
        ),
        generation_ratio: generation_reference_s / generation_ours_s,
        generation_reference_s,
        generation_ours_s,
        pusher_ours_held_out: ours_held_out,
        pusher_paper_held_out: paper_held_out,
        pusher_reference_held_out: reference_held_out,
        pusher_ours: RunSummary::of(&ours_runs),
        pusher_paper: RunSummary::of(&paper_runs),
        pusher_reference: RunSummary::of(&reference_runs),
    })
}

/// Prints the tables.
pub fn print(rows: &MujocoRows) {
    print_steps(&rows.steps);
    println!(
        "\nOne ENE generation on HalfCheetah-v5 (PLAN, pop 50, one episode each): reference {:.2} s, ours {:.3} s, {:.1}×",
        rows.generation_reference_s, rows.generation_ours_s, rows.generation_ratio
    );
    println!(
        "Pusher-v5, pop {} × {} episodes, {} generations, best held-out return (median [seeds], rank test against the reference):",
        PUSHER.0, PUSHER.1, PUSHER.2
    );
    let side = |name: &str, values: &[f64], p: Option<f64>| {
        println!(
            "  {name:<28} {:>7.2} {values:.1?}{}",
            median(values).unwrap_or(f64::NAN),
            p.map_or(String::new(), |p| format!(", p = {p:.3}"))
        );
    };
    side("ours", &rows.pusher_ours_held_out, rows.pusher_p_value);
    side(
        "ours, the paper's ENE",
        &rows.pusher_paper_held_out,
        rows.pusher_paper_p_value,
    );
    side("reference", &rows.pusher_reference_held_out, None);
}

/// The reference's virtual environment with gymnasium's MuJoCo tasks.
fn venv(python: &str) -> Result<PathBuf, String> {
    plan_setup::pinned_venv(
        python,
        VENV,
        &[
            "benches/peers/mujoco-requirements.txt",
            "benches/peers/pyerualjetwork-requirements.txt",
        ],
    )
}
