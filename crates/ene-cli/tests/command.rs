//! The `ene` binary, run as a user runs it: a run directory, its policy
//! replayed, the same run on any thread count, and one error line for
//! bad input.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::{ene, temp};

use std::path::Path;

use ene_classic::CartPole;
use ene_cli::{HELD_OUT_START, LogLine};
use ene_control::{PolicyFile, TrainLog};

/// Trains CartPole into `dir` on `threads` threads.
fn train(dir: &Path, threads: &str) {
    let out = ene(&[
        "--threads",
        threads,
        "train",
        "--env",
        "CartPole-v1",
        "--population",
        "16",
        "--generations",
        "6",
        "--held-out",
        "4",
        "--seeds",
        "2",
        "--out",
        dir.to_str().unwrap(),
        "--quiet",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn a_run_directory_keeps_a_policy_that_replays_to_its_logged_return() {
    let dir = temp("run");
    train(&dir, "2");
    let log: TrainLog =
        serde_json::from_slice(&std::fs::read(dir.join("train.json")).unwrap()).unwrap();
    assert_eq!(log.runs.len(), 2);
    let lines: Vec<LogLine> = std::fs::read_to_string(dir.join("log.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    let generations: usize = log.runs.iter().map(|r| r.curve.len()).sum();
    assert_eq!(lines.len(), generations);
    assert!(dir.join("curve.png").is_file());
    // The kept policy is the best run's best controller: on the held-out
    // episodes it scores what the log says it scored.
    let best = log
        .runs
        .iter()
        .map(|r| r.best_held_out)
        .fold(f64::NEG_INFINITY, f64::max);
    let file = PolicyFile::load(&dir.join("policy.enepolicy")).unwrap();
    let seeds: Vec<u64> = (HELD_OUT_START..HELD_OUT_START + 4).collect();
    assert_eq!(file.evaluate(&CartPole::new(), &seeds).unwrap(), best);
    assert_eq!(file.training.held_out_return, Some(best));
    // `ene evaluate` plays the same episodes when told their seeds.
    let policy = dir.join("policy.enepolicy");
    let out = ene(&[
        "evaluate",
        policy.to_str().unwrap(),
        "--episodes",
        "4",
        "--seed",
        &HELD_OUT_START.to_string(),
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let e: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(e["returns"]["mean"].as_f64(), Some(best));
    assert_eq!(e["episodes"].as_u64(), Some(4));
    let out = ene(&["inspect", policy.to_str().unwrap(), "--json"]);
    let i: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(i["env"], "CartPole-v1");
    assert_eq!(i["training"]["strategy"], "ene");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_same_run_on_one_thread_and_two_keeps_the_same_policy_and_curves() {
    let (one, two) = (temp("one"), temp("two"));
    train(&one, "1");
    train(&two, "2");
    let policy = |d: &Path| std::fs::read(d.join("policy.enepolicy")).unwrap();
    assert_eq!(policy(&one), policy(&two));
    // Every logged number but the seconds.
    let curves = |d: &Path| {
        let lines = std::fs::read_to_string(d.join("log.jsonl")).unwrap();
        lines
            .lines()
            .map(|l| {
                let l: LogLine = serde_json::from_str(l).unwrap();
                (
                    l.seed,
                    l.generation,
                    l.env_steps,
                    l.best_training,
                    l.held_out,
                )
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(curves(&one), curves(&two));
    std::fs::remove_dir_all(&one).unwrap();
    std::fs::remove_dir_all(&two).unwrap();
}

#[test]
fn bad_input_is_one_error_line() {
    let dir = temp("bad");
    std::fs::create_dir_all(&dir).unwrap();
    let not_a_policy = dir.join("policy.enepolicy");
    std::fs::write(&not_a_policy, b"ENEPOLCY but not a policy").unwrap();
    let missing = dir.join("missing.ene");
    for (args, says) in [
        (
            vec!["evaluate", not_a_policy.to_str().unwrap()],
            "policy.enepolicy",
        ),
        (vec!["inspect", missing.to_str().unwrap()], "missing.ene"),
        (
            vec![
                "train",
                "--env",
                "cartpole",
                "--held-out",
                "0",
                "--out",
                "x",
            ],
            "--held-out",
        ),
    ] {
        let out = ene(&args);
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.starts_with("ene: ") && err.contains(says), "{err}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Only in a build without MuJoCo, where the error is (CI also tests the
/// build with both engines, where `ene envs` has every task).
#[cfg(not(feature = "mujoco"))]
#[test]
fn a_task_whose_engine_is_not_built_in_says_how_to_get_it() {
    let out = ene(&["train", "--env", "HalfCheetah-v5", "--generations", "1"]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("MuJoCo") && err.contains("cargo xtask install-ene"),
        "{err}"
    );
    let out = ene(&["envs", "--json"]);
    let envs: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let cheetah = &envs.as_array().unwrap()[4];
    assert_eq!(cheetah["id"], "HalfCheetah-v5");
    assert_eq!(cheetah["built_in"], false);
    assert_eq!(envs[0]["observation_dim"], 4);
}

#[cfg(all(feature = "mujoco", feature = "box2d"))]
#[test]
fn with_both_engines_every_task_is_here() {
    let out = ene(&["envs", "--json"]);
    let envs: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for e in envs.as_array().unwrap() {
        assert_eq!(e["built_in"], true, "{e}");
        assert!(e["observation_dim"].as_u64().is_some(), "{e}");
    }
}

/// Loading gymnasium's MuJoCo models prints nothing: MuJoCo's deprecation
/// of their `settotalmass` is not a user's concern, and no log file is
/// left in the working folder.
#[cfg(feature = "mujoco")]
#[test]
fn the_mujoco_tasks_load_without_a_warning() {
    let dir = temp("quiet");
    std::fs::create_dir_all(&dir).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_ene"))
        .arg("envs")
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(out.status.success());
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("HalfCheetah-v5") && stdout.contains("Humanoid-v5"));
    assert_eq!(String::from_utf8_lossy(&out.stderr), "");
    assert!(!dir.join("MUJOCO_LOG.TXT").exists());
}
