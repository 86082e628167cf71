//! The Python package (crates/plan-py): its wheel built by maturin, its
//! pytest suite in a hash-pinned venv, a fresh venv that installs the wheel
//! as a user would, and the binding's overhead against the Rust API and the
//! reference.

use std::path::{Path, PathBuf};
use std::process::Command;

use plan_setup::pinned_venv;
use plan_setup::succeed;

/// The test venv: maturin, pytest and what the tests compare against.
const TEST_VENV: &str = "target/py-venv";
const TEST_REQUIREMENTS: &str = "crates/plan-py/requirements-test.txt";
/// The wheel's `mujoco` extra, hash-pinned (the test venv has it).
pub(crate) const MUJOCO_REQUIREMENTS: &str = "crates/plan-py/requirements-mujoco.txt";
/// The fresh venv: the wheel's run-time requirements, then the wheel.
const FRESH_VENV: &str = "target/py-fresh";
const RUNTIME_REQUIREMENTS: &str = "crates/plan-py/requirements-runtime.txt";
const WHEELS: &str = "target/wheels";
/// A fresh venv with the `mujoco` extra: the run-time requirements, MuJoCo's
/// wheel and gymnasium (with its Box2D, the golden episodes' set).
const FRESH_MUJOCO_VENV: &str = "target/py-fresh-mujoco";
const GYMNASIUM_REQUIREMENTS: &str = "fixtures/golden/lunarlander-requirements.txt";
/// What a venv without the `mujoco` extra must say about a MuJoCo task.
const NO_MUJOCO_CHECK: &str = r#"
import plan_ene
from plan_ene import Evolver, rollout
try:
    rollout(Evolver.plan(outputs=6, inputs=17, population=2).ask(), "HalfCheetah-v5")
except ImportError as e:
    assert "pip install 'plan-ene[mujoco]'" in str(e), e
    print("without the mujoco extra:", e)
else:
    raise SystemExit("a MuJoCo task ran without the mujoco extra")
"#;

/// Where the wheel keeps the module's MuJoCo build (pyproject.toml's
/// `include`; python/plan_ene/_native.py loads it).
const MUJOCO_BUILD: &str = "crates/plan-py/python/plan_ene/_with_mujoco/_plan_ene.abi3.so";

/// Builds the wheel with the test venv's maturin and installs it there;
/// returns the venv's Python and the wheel.
pub(crate) fn wheel_in_test_venv(python: &str) -> Result<(PathBuf, PathBuf), String> {
    let py = test_venv(python)?;
    let wheel = build_wheel(python, &py)?;
    install_wheel(&py, &wheel, "the test venv")?;
    Ok((py, wheel))
}

/// `cargo xtask wheel`: the wheel, into target/wheels/, built with the
/// test venv's maturin; returns it.
pub(crate) fn wheel(python: &str) -> Result<PathBuf, String> {
    let wheel = build_wheel(python, &test_venv(python)?)?;
    println!("{}", wheel.display());
    Ok(wheel)
}

/// The test venv (it has maturin, and the `mujoco` extra); its Python.
fn test_venv(python: &str) -> Result<PathBuf, String> {
    pinned_venv(python, TEST_VENV, &[TEST_REQUIREMENTS, MUJOCO_REQUIREMENTS])
}

/// The wheel, with `py` for maturin: the module built with MuJoCo and
/// Box2D (MuJoCo's library and cmake from their setups), kept where
/// pyproject.toml includes it from, then maturin's build with Box2D.
fn build_wheel(python: &str, py: &Path) -> Result<PathBuf, String> {
    let cmake = plan_setup::box2d::ensure(python)?;
    let mujoco = plan_setup::mujoco::ensure(python)?;
    eprintln!("[xtask] building the native module with MuJoCo and Box2D");
    succeed(
        plan_setup::mujoco::native(&mujoco)
            .cargo_command()
            .env("CMAKE", &cmake)
            .args([
                "rustc",
                "--release",
                "--locked",
                "-q",
                "-p",
                "plan-py",
                "--lib",
            ])
            .args(["--features", "mujoco,box2d", "--", "-C", "strip=symbols"]),
        "cargo rustc -p plan-py --features mujoco,box2d (the module's MuJoCo build, stripped as maturin strips the other; Box2D's build needs a C++ compiler and make)",
    )?;
    let built = Path::new("target/release/lib_plan_ene.so");
    let kept = Path::new(MUJOCO_BUILD);
    std::fs::create_dir_all(kept.parent().unwrap_or(Path::new(".")))
        .and_then(|()| std::fs::copy(built, kept))
        .map_err(|e| format!("copying {} to {}: {e}", built.display(), kept.display()))?;
    let _ = std::fs::remove_dir_all(WHEELS);
    eprintln!("[xtask] maturin build --release (the plan_ene wheel)");
    succeed(
        Command::new(Path::new(TEST_VENV).join("bin/maturin"))
            .args(["build", "--release", "--locked", "--quiet"])
            .args(["-m", "crates/plan-py/Cargo.toml", "--out", WHEELS, "-i"])
            .arg(py)
            .env("CMAKE", &cmake),
        "maturin build --release (the plan_ene wheel; Box2D's build needs a C++ compiler and make: apt-get install g++ make)",
    )?;
    std::fs::read_dir(WHEELS)
        .map_err(|e| format!("{WHEELS}: {e}"))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .find(|p| p.extension().is_some_and(|x| x == "whl"))
        .ok_or_else(|| format!("maturin left no wheel in {WHEELS}"))
}

/// Installs the wheel (alone: its requirements are the venv's) into the
/// venv of `py`, replacing any earlier build.
pub(crate) fn install_wheel(py: &Path, wheel: &Path, venv: &str) -> Result<(), String> {
    succeed(
        Command::new(py)
            .args([
                "-m",
                "pip",
                "install",
                "-q",
                "--no-deps",
                "--force-reinstall",
            ])
            .arg(wheel),
        &format!("pip install the wheel into {venv}"),
    )
}

/// `cargo xtask test-python`: the wheel, pytest (nothing may skip: the CLI
/// it compares with is built here), then the wheel in a fresh venv running
/// `import plan_ene` and the README's one-minute example.
pub(crate) fn test(python: &str) -> Result<(), String> {
    let (py, wheel) = wheel_in_test_venv(python)?;
    succeed(
        Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into())).args([
            "build",
            "--release",
            "--locked",
            "-q",
            "-p",
            "plan-cli",
        ]),
        "cargo build -p plan-cli (the CLI the tests read model files with)",
    )?;
    let cli = std::fs::canonicalize("target/release/plan").map_err(|e| e.to_string())?;
    let junit = Path::new("target/pytest-plan-py.xml");
    succeed(
        Command::new(&py)
            .args([
                "-m",
                "pytest",
                "-q",
                "-rs",
                "crates/plan-py/tests",
                "--junitxml",
            ])
            .arg(junit)
            .env("PLAN_CLI", &cli)
            .env(plan_setup::NO_SKIP, "1"),
        "pytest crates/plan-py/tests",
    )?;
    // Nothing may skip here: this venv has Ray, Dask and gymnasium, and
    // the CLI is built.
    let report = std::fs::read_to_string(junit).map_err(|e| format!("{}: {e}", junit.display()))?;
    if !report.contains(r#"skipped="0""#) {
        return Err(format!(
            "pytest skipped tests ({}); every test must run here",
            junit.display()
        ));
    }
    let _ = std::fs::remove_dir_all(FRESH_VENV);
    // Absolute (the example runs in its own folder), not canonical: the
    // venv's python is a link that must stay the venv's.
    let fresh = std::env::current_dir()
        .map_err(|e| e.to_string())?
        .join(pinned_venv(python, FRESH_VENV, &[RUNTIME_REQUIREMENTS])?);
    install_wheel(&fresh, &wheel, "a fresh venv")?;
    succeed(
        Command::new(&fresh).args(["-c", "import plan_ene; print('plan_ene', plan_ene.__all__)"]),
        "import plan_ene in the fresh venv",
    )?;
    succeed(
        Command::new(&fresh)
            .arg("one_minute.py")
            .current_dir("crates/plan-py/examples"),
        "the one-minute example in the fresh venv",
    )?;
    // Without the `mujoco` extra the MuJoCo tasks say what to install.
    succeed(
        Command::new(&fresh).args(["-c", NO_MUJOCO_CHECK]),
        "the MuJoCo tasks' error without the extra, in the fresh venv",
    )?;
    // With it (and gymnasium, whose model files the tasks load), a
    // second fresh venv runs HalfCheetah.
    let _ = std::fs::remove_dir_all(FRESH_MUJOCO_VENV);
    let with_mujoco = std::env::current_dir()
        .map_err(|e| e.to_string())?
        .join(pinned_venv(
            python,
            FRESH_MUJOCO_VENV,
            &[
                RUNTIME_REQUIREMENTS,
                MUJOCO_REQUIREMENTS,
                GYMNASIUM_REQUIREMENTS,
            ],
        )?);
    install_wheel(&with_mujoco, &wheel, "a fresh venv with the mujoco extra")?;
    succeed(
        Command::new(&with_mujoco)
            .arg("halfcheetah.py")
            .current_dir("crates/plan-py/examples"),
        "the HalfCheetah example in the fresh venv with the mujoco extra",
    )?;
    eprintln!(
        "[xtask] the Python package's tests passed, and its wheel works in fresh venvs with and without MuJoCo"
    );
    Ok(())
}

/// `cargo xtask bench-python`: PLANClassifier.fit/predict at 10⁵ × 64
/// against the Rust API (same process, call by call) and the reference
/// (its own venv), `rounds` times alternately, medians of every call.
pub(crate) fn bench(python: &str, rounds: usize, reps: usize) -> Result<(), String> {
    let (ours_py, _) = wheel_in_test_venv(python)?;
    let reference_py = plan_benches::peers::reference_venv(python)?;
    let mut calls: std::collections::BTreeMap<(String, String), Vec<f64>> = Default::default();
    for round in 0..rounds {
        eprintln!("[xtask] round {}/{rounds}", round + 1);
        for py in [&ours_py, &reference_py] {
            let which = if py == &ours_py { "ours" } else { "reference" };
            let out = Command::new(py)
                .args(["benches/peers/python_overhead.py", which, &reps.to_string()])
                .output()
                .map_err(|e| format!("running python_overhead.py {which}: {e}"))?;
            let text = String::from_utf8_lossy(&out.stdout);
            let json: serde_json::Value = serde_json::from_str(text.trim()).map_err(|_| {
                format!(
                    "python_overhead.py {which} printed {text:?} ({}): {}",
                    out.status,
                    String::from_utf8_lossy(&out.stderr)
                )
            })?;
            for (workload, series) in json.as_object().into_iter().flatten() {
                for (what, values) in series.as_object().into_iter().flatten() {
                    let v = values
                        .as_array()
                        .into_iter()
                        .flatten()
                        .filter_map(|v| v.as_f64());
                    calls
                        .entry((workload.clone(), what.clone()))
                        .or_default()
                        .extend(v);
                }
            }
        }
    }
    let median = |w: &str, what: &str| {
        calls
            .get(&(w.to_owned(), what.to_owned()))
            .and_then(plan_experiments::stats::median)
            .unwrap_or(f64::NAN)
    };
    let mut md = String::from(
        "| workload | Rust API | PLANClassifier | binding overhead | reference | faster than the reference |\n|---|---|---|---|---|---|\n",
    );
    let mut rows = Vec::new();
    for workload in ["linear", "tanh+sigmoid+relu"] {
        for op in ["fit", "predict"] {
            let (rust, binding, reference) = (
                median(workload, &format!("rust_{op}")),
                median(workload, &format!("binding_{op}")),
                median(workload, &format!("reference_{op}")),
            );
            let overhead = binding / rust - 1.0;
            md.push_str(&format!(
                "| {op}, {workload} | {} | {} | {:+.1} % | {} | {:.1}× |\n",
                plan_experiments::seconds(rust),
                plan_experiments::seconds(binding),
                overhead * 100.0,
                plan_experiments::seconds(reference),
                reference / binding
            ));
            rows.push(serde_json::json!({
                "workload": format!("{op}-{workload}"), "rust_seconds": rust,
                "binding_seconds": binding, "reference_seconds": reference,
                "overhead": overhead, "speedup_vs_reference": reference / binding,
            }));
        }
    }
    println!("{md}");
    let dir = Path::new("target/bench-python");
    std::fs::create_dir_all(dir).map_err(|e| e.to_string())?;
    plan_io::write_atomic(&dir.join("report.md"), md.as_bytes()).map_err(|e| e.to_string())?;
    let json = serde_json::json!({ "rounds": rounds, "reps": reps, "rows": rows });
    plan_io::write_atomic(&dir.join("report.json"), json.to_string().as_bytes())
        .map_err(|e| e.to_string())?;
    eprintln!("[xtask] wrote {}/report.md and report.json", dir.display());
    Ok(())
}

/// `cargo xtask bench-distributed`: ENE's generations per second on
/// CartPole and Pendulum in-process and on a loopback Ray cluster with 1
/// and 2 actors, and Ray's cost per generation.
pub(crate) fn bench_distributed(python: &str) -> Result<(), String> {
    let (py, _) = wheel_in_test_venv(python)?;
    let dir = Path::new("target/bench-distributed");
    let ray_dir = std::env::temp_dir().join(format!("plan-ray-{}", std::process::id()));
    let out = Command::new(&py)
        .args(["benches/peers/distributed_scaling.py"])
        .arg(&ray_dir)
        .output()
        .map_err(|e| format!("running distributed_scaling.py: {e}"))?;
    let _ = std::fs::remove_dir_all(&ray_dir);
    let text = String::from_utf8_lossy(&out.stdout);
    let last = text.lines().last().unwrap_or("").trim();
    let report: Scaling = serde_json::from_str(last).map_err(|e| {
        format!(
            "distributed_scaling.py printed {text:?} ({e}; {}): {}",
            out.status,
            String::from_utf8_lossy(&out.stderr)
        )
    })?;
    let mut md = String::from(
        "| task | in-process (2 threads) | Ray, 1 actor | Ray, 2 actors |\n|---|---|---|---|\n",
    );
    for (env, r) in [
        ("CartPole-v1", &report.cartpole),
        ("Pendulum-v1", &report.pendulum),
    ] {
        md.push_str(&format!(
            "| {env} | {:.1} gen/s | {:.1} gen/s | {:.1} gen/s |\n",
            r.in_process, r.ray_1, r.ray_2
        ));
    }
    md.push_str(&format!(
        "\nRay's cost per generation (an evaluation that costs nothing, population 50): {:.1} ms with 1 actor, {:.1} ms with 2.\n",
        report.overhead_1 * 1e3,
        report.overhead_2 * 1e3
    ));
    println!("{md}");
    std::fs::create_dir_all(dir).map_err(|e| e.to_string())?;
    plan_io::write_atomic(&dir.join("report.md"), md.as_bytes()).map_err(|e| e.to_string())?;
    plan_io::write_atomic(&dir.join("report.json"), last.as_bytes()).map_err(|e| e.to_string())?;
    eprintln!("[xtask] wrote {}/report.md and report.json", dir.display());
    Ok(())
}

/// What `benches/peers/distributed_scaling.py` prints.
#[derive(serde::Deserialize)]
struct Scaling {
    #[serde(rename = "CartPole-v1")]
    cartpole: Rates,
    #[serde(rename = "Pendulum-v1")]
    pendulum: Rates,
    /// Ray's seconds per generation over in-process, 1 and 2 actors.
    overhead_1: f64,
    overhead_2: f64,
}

/// Generations per second of one task.
#[derive(serde::Deserialize)]
struct Rates {
    in_process: f64,
    ray_1: f64,
    ray_2: f64,
}
