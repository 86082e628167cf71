//! The LunarLander part of `bench-peers`: native steps per second (one
//! thread and two; the lander in flight, and landing under a fixed
//! controller) against gymnasium's `env.step`, and one ENE generation
//! against the reference's `ene.evolver` driving gymnasium. Our side runs
//! `ene bench`, built with Box2D (which is not linked into the xtask);
//! the reference's side runs in a virtual environment of its own
//! (benches/peers/lunarlander-requirements.txt).

use std::path::PathBuf;
use std::process::Command;

use serde::Serialize;

use super::steps::{StepsRow, number, print_steps, steps_row};
use plan_experiments::stats::median;
use plan_setup::{EneBinary, Engine};

const VENV: &str = "target/peer-venv-lunarlander";
const SCRIPT: &str = "benches/peers/reference_lunarlander.py";
/// Seconds each steps-per-second measurement runs.
const STEP_SECONDS: f64 = 3.0;
/// Generations timed per measurement (their median is taken).
const GENERATIONS: &str = "3";

/// LunarLander against the reference: steps per second and a generation's cost.
#[derive(Debug, Serialize)]
pub struct LunarLanderRows {
    steps: Vec<StepsRow>,
    /// Seconds of one generation (PLAN, pop 300, one episode each, raw
    /// observations, max-abs actions): medians of alternating runs.
    generation_reference_s: f64,
    generation_ours_s: f64,
    generation_ratio: f64,
}

/// Runs the cases, alternating the two sides `rounds` times.
pub fn compare(python: &str, rounds: usize) -> Result<LunarLanderRows, String> {
    let ene = EneBinary::build(python);
    let ours = ene.with(Engine::Box2d)?;
    let reference = venv(python)?;
    let seconds = STEP_SECONDS.to_string();
    let mut steps = Vec::new();
    for (workload, command, policy) in [
        ("in flight, action (0.3, 0.3)", "steps", "fixed"),
        ("landing, linear controller", "landing", "landing"),
    ] {
        eprintln!("[bench-peers] lunarlander: steps per second, {workload}");
        steps.push(steps_row(
            &format!("LunarLanderContinuous-v3, {workload}"),
            rounds,
            || {
                let mut cmd = Command::new(&reference);
                cmd.args([SCRIPT, command, &seconds]);
                cmd
            },
            |threads| {
                let mut cmd = Command::new(ours);
                cmd.args(["--threads", &threads.to_string(), "bench", "steps"])
                    .args(["--env", "lunarlander", "--seconds", &seconds])
                    .args(["--policy", policy]);
                cmd
            },
        )?);
    }
    eprintln!("[bench-peers] lunarlander: one ENE generation");
    let (mut theirs, mut mine) = (Vec::new(), Vec::new());
    for _ in 0..rounds {
        theirs.push(number(Command::new(&reference).args([
            SCRIPT,
            "generation",
            GENERATIONS,
        ]))?);
        mine.push(number(Command::new(ours).args([
            "bench",
            "generation",
            "--env",
            "lunarlander",
            "--generations",
            GENERATIONS,
            "--population",
            "300",
            "--normalize",
            "false",
            "--action-map",
            "max-abs",
        ]))?);
    }
    let (generation_reference_s, generation_ours_s) = (
        median(theirs).unwrap_or(f64::NAN),
        median(mine).unwrap_or(f64::NAN),
    );
    Ok(LunarLanderRows {
        steps,
        generation_ratio: generation_reference_s / generation_ours_s,
        generation_reference_s,
        generation_ours_s,
    })
}

/// Prints the tables.
pub fn print(rows: &LunarLanderRows) {
    print_steps(&rows.steps);
    println!(
        "\nOne ENE generation on LunarLanderContinuous-v3 (PLAN, pop 300, one episode each): reference {:.2} s, ours {:.3} s, {:.1}×",
        rows.generation_reference_s, rows.generation_ours_s, rows.generation_ratio
    );
}

/// The reference's virtual environment with gymnasium's Box2D tasks.
fn venv(python: &str) -> Result<PathBuf, String> {
    plan_setup::pinned_venv(
        python,
        VENV,
        &[
            "benches/peers/lunarlander-requirements.txt",
            "benches/peers/pyerualjetwork-requirements.txt",
        ],
    )
}
