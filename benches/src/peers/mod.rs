//! `cargo xtask bench-peers`: the same workloads through the reference
//! implementation (in a virtual environment this task creates) and through
//! ours, alternating A/B, with the machine's limit for each workload.

pub mod baselines;
pub mod control;
pub mod lunarlander;
pub mod mujoco;
mod steps;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use crate::{Workload, measure_machine, workloads};
use serde::Serialize;

use plan_experiments::seconds;

use plan_experiments::stats::median;

/// What `bench-peers` runs, and how often.
#[derive(Debug, Clone)]
pub struct PeerOptions {
    /// Rounds of A/B alternation per workload.
    pub rounds: usize,
    /// Timed runs per side and round.
    pub reps: usize,
    /// Skip the 10⁶-row workloads.
    pub quick: bool,
    /// Directory holding heart-splits/.
    pub data_dir: PathBuf,
    /// The Python 3 used to create the virtual environment.
    pub python: String,
    /// Seeds per control case (ENE on our environments against the
    /// reference's ENE on gymnasium; the quality comparison's rank test
    /// wants 10); 0 skips the control cases.
    pub control_seeds: u64,
    /// Seconds after which a reference control run stops unsolved.
    pub control_budget: f64,
    /// Run only the control cases.
    pub control_only: bool,
    /// Pusher runs per side in the MuJoCo cases (at 5 a side the rank test
    /// can reach p = 0.008; at 3, no less than 0.1); 0 skips them.
    pub mujoco_seeds: u64,
    /// Run only the MuJoCo cases.
    pub mujoco_only: bool,
    /// Run only the LunarLander cases.
    pub lunarlander_only: bool,
    /// Run only the classification baselines against scikit-learn's
    /// (fails when our logistic regression is more than 0.01 off).
    pub baselines_only: bool,
    /// Run only the workloads whose name contains this text (e.g.
    /// `predict-linear`).
    pub only: Option<String>,
}

const VENV: &str = "target/peer-venv";
const SPLITS: &str = "target/splits.json";

#[derive(Serialize)]
struct Row {
    workload: String,
    ours_median_s: f64,
    reference_median_s: f64,
    ratio: f64,
    /// The stream rates the floor uses, for this workload's working set.
    read_gb_per_s: f64,
    write_gb_per_s: Option<f64>,
    floor_s: f64,
    ours_over_floor: f64,
}

/// Runs what `options` asks for and writes its reports under `target/`.
pub fn bench_peers(args: &PeerOptions) -> Result<(), String> {
    if args.lunarlander_only {
        let rows = lunarlander::compare(&args.python, args.rounds)?;
        lunarlander::print(&rows);
        return write_json(
            &serde_json::json!({ "lunarlander": rows }),
            "target/bench-peers-lunarlander.json",
        );
    }
    if args.baselines_only {
        let rows = baselines::compare(&args.python, &args.data_dir.clone())?;
        write_json(
            &serde_json::json!({ "baselines": rows }),
            "target/bench-peers-baselines.json",
        )?;
        return baselines::print(&rows);
    }
    if args.mujoco_only {
        let rows = mujoco::compare(&args.python, args.mujoco_seeds, args.rounds)?;
        mujoco::print(&rows);
        return write_json(
            &serde_json::json!({ "mujoco": rows }),
            "target/bench-peers-mujoco.json",
        );
    }
    let data_dir = args.data_dir.clone();
    let list = if args.control_only {
        Vec::new()
    } else {
        workloads(args.quick, &data_dir)?
    };
    let list: Vec<Workload> = list
        .into_iter()
        .filter(|w| {
            args.only
                .as_ref()
                .is_none_or(|o| w.name.contains(o.as_str()))
        })
        .collect();
    if list.is_empty() && !args.control_only {
        return Err(format!(
            "no workload's name contains {:?}",
            args.only.as_deref().unwrap_or_default()
        ));
    }
    let python = reference_venv(&args.python)?;
    plan_reproduce::classification::export_splits(0, Path::new(SPLITS))?;
    let machine = measure_machine();
    eprintln!(
        "[bench-peers] machine: {} threads, faer GEMM {:.1} GFLOP/s",
        machine.threads, machine.gemm_gflop_per_s
    );
    let mut rows = Vec::new();
    for mut w in list {
        eprintln!("[bench-peers] {}", w.name);
        let (mut ours, mut theirs) = (Vec::new(), Vec::new());
        for _ in 0..args.rounds {
            warm_up(&mut w.run)?;
            for _ in 0..args.reps {
                let t = Instant::now();
                (w.run)()?;
                ours.push(t.elapsed().as_secs_f64());
            }
            theirs.extend(reference(&python, &w.name, args.reps, &data_dir)?);
        }
        let (o, r) = (
            median(ours).unwrap_or(f64::NAN),
            median(theirs).unwrap_or(f64::NAN),
        );
        let (floor, read, write) = w.floor(&machine);
        rows.push(Row {
            workload: w.name,
            ours_median_s: o,
            reference_median_s: r,
            ratio: r / o,
            read_gb_per_s: read / 1e9,
            write_gb_per_s: write.map(|r| r / 1e9),
            floor_s: floor,
            ours_over_floor: o / floor,
        });
    }
    println!(
        "| workload | reference | ours | ratio | read rate | floor | ours / floor |\n|---|---|---|---|---|---|---|"
    );
    for r in &rows {
        println!(
            "| {} | {} | {} | {:.1}× | {:.0} GB/s | {} | {:.1}× |",
            r.workload,
            seconds(r.reference_median_s),
            seconds(r.ours_median_s),
            r.ratio,
            r.read_gb_per_s,
            seconds(r.floor_s),
            r.ours_over_floor
        );
    }
    let baselines = if args.control_only {
        None
    } else {
        let rows = baselines::compare(&args.python, &data_dir)?;
        if let Err(e) = baselines::print(&rows) {
            eprintln!("[bench-peers] {e}");
        }
        Some(rows)
    };
    let control = if args.control_seeds > 0 {
        control::compare(&python, args.control_seeds, args.control_budget)?
    } else {
        Vec::new()
    };
    control::print(&control);
    let mujoco = if args.mujoco_seeds > 0 && !args.control_only {
        let rows = mujoco::compare(&args.python, args.mujoco_seeds, args.rounds)?;
        mujoco::print(&rows);
        Some(rows)
    } else {
        None
    };
    let lunarlander = if args.control_only {
        None
    } else {
        let rows = lunarlander::compare(&args.python, args.rounds)?;
        lunarlander::print(&rows);
        Some(rows)
    };
    write_json(
        &serde_json::json!({ "machine": machine, "workloads": rows, "baselines": baselines, "control": control, "mujoco": mujoco, "lunarlander": lunarlander }),
        "target/bench-peers.json",
    )?;
    draw(&rows, Path::new("target/bench-peers.png"))?;
    eprintln!("[bench-peers] drew target/bench-peers.png");
    Ok(())
}

/// Writes `value` as pretty JSON to `path`.
fn write_json(value: &serde_json::Value, path: &str) -> Result<(), String> {
    let json = serde_json::to_string_pretty(value).map_err(|e| e.to_string())?;
    std::fs::write(path, json).map_err(|e| format!("cannot write {path}: {e}"))?;
    eprintln!("[bench-peers] wrote {path}");
    Ok(())
}

/// The goals of the benchmark issue, as ratios against the reference.
fn goal(workload: &str) -> Option<f64> {
    match workload {
        "fit-linear-100000" | "predict-linear-100000" => Some(10.0),
        "fit-tsr-100000" | "predict-tsr-100000" => Some(5.0),
        "learn-heart" => Some(100.0),
        "learn-digits" => Some(30.0),
        _ => None,
    }
}

/// The ratios as bars, each against its goal.
fn draw(rows: &[Row], path: &Path) -> Result<(), String> {
    let bars: Vec<plan_plot::Bar> = rows
        .iter()
        .map(|r| plan_plot::Bar {
            label: r.workload.clone(),
            value: r.ratio,
            goal: goal(&r.workload),
        })
        .collect();
    plan_plot::ratio_bars(
        "ours against pyerualjetwork 6.0.8, side by side (black: the goal)",
        "times faster than the reference (median against median)",
        &bars,
        path,
    )
    .map_err(|e| e.to_string())
}

/// How long each side runs a workload, untimed, before its timed runs.
///
/// While the reference runs, our threads wait idle; a single warm-up run
/// after that measured predict at 10⁵ rows 1.5–2× slower than it is warm,
/// for several runs, as after any 0.3 s of sleep (the CPU's clock and the
/// host's scheduling recover slowly). The reference's timed runs follow a
/// second of busy imports. So both sides warm up by time, not by count:
/// `workloads.py` uses the same figure.
const WARM_UP_S: f64 = 0.2;

/// Runs `run` until [`WARM_UP_S`] has passed (at least once).
fn warm_up(run: &mut dyn FnMut() -> Result<(), String>) -> Result<(), String> {
    let start = Instant::now();
    loop {
        run()?;
        if start.elapsed().as_secs_f64() >= WARM_UP_S {
            return Ok(());
        }
    }
}

/// The virtual environment with the reference, created on first use.
pub fn reference_venv(python: &str) -> Result<PathBuf, String> {
    plan_setup::pinned_venv(
        python,
        VENV,
        &[
            "benches/peers/requirements.txt",
            "benches/peers/pyerualjetwork-requirements.txt",
        ],
    )
}

/// The reference's timings of `name`, `reps` runs.
fn reference(python: &Path, name: &str, reps: usize, data_dir: &Path) -> Result<Vec<f64>, String> {
    let dir = data_dir.display().to_string();
    let out = Command::new(python)
        .args([
            "benches/peers/workloads.py",
            name,
            &reps.to_string(),
            &dir,
            SPLITS,
        ])
        .output()
        .map_err(|e| format!("running the reference: {e}"))?;
    let text = String::from_utf8_lossy(&out.stdout);
    serde_json::from_str(text.trim()).map_err(|_| {
        format!(
            "the reference's {name} printed {text:?} (exit {})",
            out.status
        )
    })
}
