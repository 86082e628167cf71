//! `bench-vector`: `plan_ene.make_vec` against gymnasium's vector envs
//! and EnvPool, and the ask/tell loop on HalfCheetah against the Rust
//! trainer (benches/peers/bench_vector.py, in the policy check's venv of
//! gymnasium with Box2D and MuJoCo, plus EnvPool).

use std::path::Path;
use std::process::Command;

use serde::Deserialize;

const VENV: &str = "target/bench-vector-venv";
const ENVPOOL: &str = "benches/peers/bench-vector-requirements.txt";
const DIR: &str = "target/bench-vector";

/// What bench_vector.py prints.
#[derive(Deserialize)]
struct Report {
    rounds: usize,
    vector: Vec<VectorRow>,
    ask_tell: AskTellRow,
}

/// Steps per second of each side on one task (medians of the rounds).
#[derive(Deserialize)]
struct VectorRow {
    env: String,
    num_envs: usize,
    make_vec: f64,
    #[serde(rename = "SyncVectorEnv")]
    sync: f64,
    #[serde(rename = "AsyncVectorEnv")]
    asynchronous: f64,
    #[serde(rename = "EnvPool")]
    envpool: f64,
}

/// The same generations from Python and through the Rust trainer.
#[derive(Deserialize)]
struct AskTellRow {
    population: usize,
    generations: usize,
    python_seconds: f64,
    rust_seconds: f64,
}

pub(crate) fn run(python: &str, rounds: usize) -> Result<(), String> {
    let (_, wheel) = crate::python::wheel_in_test_venv(python)?;
    let mut requirements = crate::policy_check::REQUIREMENTS.to_vec();
    requirements.push(ENVPOOL);
    let py = plan_setup::pinned_venv(python, VENV, &requirements)?;
    crate::python::install_wheel(&py, &wheel, VENV)?;
    eprintln!("[xtask] bench_vector.py, {rounds} rounds");
    let report: Report = plan_setup::json_output(
        Command::new(&py).args(["benches/peers/bench_vector.py", &rounds.to_string()]),
        "benches/peers/bench_vector.py",
    )?;
    let mut md = format!(
        "Steps per second, {} rounds (medians), every side in every round:\n\n| task | environments | make_vec | SyncVectorEnv | AsyncVectorEnv | EnvPool | make_vec ÷ Sync | ÷ Async | ÷ EnvPool |\n|---|---|---|---|---|---|---|---|---|\n",
        report.rounds
    );
    for r in &report.vector {
        md.push_str(&format!(
            "| {} | {} | {:.0} | {:.0} | {:.0} | {:.0} | {:.1}× | {:.1}× | {:.2}× |\n",
            r.env,
            r.num_envs,
            r.make_vec,
            r.sync,
            r.asynchronous,
            r.envpool,
            r.make_vec / r.sync,
            r.make_vec / r.asynchronous,
            r.make_vec / r.envpool
        ));
    }
    let a = &report.ask_tell;
    md.push_str(&format!(
        "\nHalfCheetah-v5, population {}, {} generations: the ask/tell loop from Python {:.2} s, the Rust trainer {:.2} s ({:.3}×).\n",
        a.population,
        a.generations,
        a.python_seconds,
        a.rust_seconds,
        a.python_seconds / a.rust_seconds
    ));
    println!("{md}");
    let dir = Path::new(DIR);
    std::fs::create_dir_all(dir).map_err(|e| format!("{DIR}: {e}"))?;
    plan_io::write_atomic(&dir.join("report.md"), md.as_bytes()).map_err(|e| e.to_string())?;
    eprintln!("[xtask] wrote {DIR}/report.md");
    Ok(())
}
