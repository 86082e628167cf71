//! `ene resume` after SIGKILL: a run killed at twenty moments, resumed
//! each time, ends with the same policy file and the same log, byte for
//! byte, as the run that was never interrupted; and what a run directory
//! refuses.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::{ene, temp};

use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use rand::{Rng, SeedableRng};

/// CartPole, three seeds of 30 generations, a checkpoint every
/// generation: 90 generations, so twenty kills fit with room to spare
/// even when a kill lands generations after the last checkpoint.
const CARTPOLE: [&str; 14] = [
    "--env",
    "CartPole-v1",
    "--population",
    "16",
    "--generations",
    "30",
    "--held-out",
    "2",
    "--seeds",
    "3",
    "--checkpoint-every",
    "1",
    "--episodes",
    "1",
];

/// `ene [--threads T] ARGS…`, quiet.
fn spawn(threads: &str, args: &[&str]) -> Child {
    Command::new(env!("CARGO_BIN_EXE_ene"))
        .args(["--threads", threads])
        .args(args)
        .arg("--quiet")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("ene starts")
}

fn train_args<'a>(flags: &[&'a str], dir: &'a Path) -> Vec<&'a str> {
    let mut args = vec!["train"];
    args.extend(flags);
    args.extend(["--out", dir.to_str().unwrap()]);
    args
}

/// The generations `flags` run in all (`--generations` × `--seeds`).
fn generations(flags: &[&str]) -> usize {
    let value = |name: &str| -> usize {
        let i = flags.iter().position(|f| *f == name).unwrap();
        flags[i + 1].parse().unwrap()
    };
    value("--generations") * value("--seeds")
}

fn read(dir: &Path, file: &str) -> Vec<u8> {
    std::fs::read(dir.join(file)).unwrap_or_else(|e| panic!("{}: {e}", dir.join(file).display()))
}

#[test]
fn a_run_killed_at_twenty_moments_and_resumed_is_the_run_never_killed() {
    killed_and_resumed("cartpole", &CARTPOLE, 20);
}

#[cfg(feature = "mujoco")]
#[test]
fn a_halfcheetah_run_killed_and_resumed_is_the_run_never_killed() {
    let flags = [
        "--env",
        "HalfCheetah-v5",
        "--population",
        "8",
        "--generations",
        "20",
        "--held-out",
        "1",
        "--seeds",
        "1",
        "--checkpoint-every",
        "1",
        "--episodes",
        "1",
    ];
    killed_and_resumed("halfcheetah", &flags, 8);
}

/// Runs `flags` once whole, and once killed at `times` random moments
/// and resumed each time; the two must end the same.
fn killed_and_resumed(name: &str, flags: &[&str], times: usize) {
    let logged = |dir: &Path| {
        std::fs::read_to_string(dir.join("log.jsonl")).map_or(0, |l| l.lines().count())
    };
    // The whole run, timing its generations from the first logged to the
    // last (start-up excluded), so a kill's delay is a share of a
    // generation however the cores are shared.
    let whole = temp(&format!("{name}-whole"));
    let total = generations(flags);
    let mut child = spawn("2", &train_args(flags, &whole));
    let (mut first, mut seen) = (None, 0);
    let mut last = Instant::now();
    while child.try_wait().unwrap().is_none() {
        let now = logged(&whole);
        if now > seen {
            seen = now;
            last = Instant::now();
            first.get_or_insert((seen, last));
        }
        std::thread::sleep(Duration::from_millis(1));
    }
    assert!(child.wait().unwrap().success());
    let (first_seen, first_at) = first.expect("the whole run logs");
    let generation = (last - first_at).div_f64((seen - first_seen).max(1) as f64);

    let killed = temp(&format!("{name}-killed"));
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(20);
    let (mut kills, mut finished) = (0, false);
    while !finished {
        // The first start trains; every later one resumes, on one thread
        // or two in turn.
        let threads = if kills % 2 == 0 { "2" } else { "1" };
        let dir = killed.to_str().unwrap();
        let mut child = if killed.join("command.json").exists() {
            spawn(threads, &["resume", dir])
        } else {
            spawn(threads, &train_args(flags, &killed))
        };
        if kills < times {
            // Once the run has logged a generation more than it had (each
            // checkpoint rewrites the log), a random moment within a
            // generation later: in the middle of a generation, or of a
            // checkpoint's writes.
            let before = logged(&killed);
            while logged(&killed) <= before && before < total && child.try_wait().unwrap().is_none()
            {
                std::thread::sleep(Duration::from_millis(1));
            }
            std::thread::sleep(generation.mul_f64(rng.random_range(0.0..1.0)));
            if child.try_wait().unwrap().is_none() {
                child.kill().unwrap(); // SIGKILL
                child.wait().unwrap();
                kills += 1;
                continue;
            }
        }
        let status = child.wait().unwrap();
        assert!(status.success(), "after {kills} kills: {status}");
        finished = true;
    }
    assert_eq!(
        kills, times,
        "the run ({generation:?} a generation) ended first"
    );
    for file in ["policy.enepolicy", "log.jsonl"] {
        assert_eq!(
            read(&killed, file),
            read(&whole, file),
            "{file} after {kills} kills"
        );
    }
    std::fs::remove_dir_all(&whole).unwrap();
    std::fs::remove_dir_all(&killed).unwrap();
}

#[test]
fn a_run_directory_refuses_what_is_not_its_own() {
    let dir = temp("refuses");
    assert!(
        spawn("2", &train_args(&CARTPOLE, &dir))
            .wait()
            .unwrap()
            .success()
    );
    let policy = read(&dir, "policy.enepolicy");
    // Training into it again is refused, and nothing changes.
    let o = ene(&train_args(&CARTPOLE, &dir));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        err.contains("holds a run already") && err.contains("ene resume"),
        "{err}"
    );
    assert_eq!(read(&dir, "policy.enepolicy"), policy);
    // A folder that is not a run directory.
    let empty = temp("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let o = ene(&["resume", empty.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1));
    assert!(err.contains("is not one"), "{err}");
    assert_eq!(std::fs::read_dir(&empty).unwrap().count(), 0);
    // A damaged checkpoint is an error, not a fresh start.
    let mut bytes = read(&dir, "checkpoint.ene");
    let mid = bytes.len() / 2;
    bytes[mid] ^= 1;
    std::fs::write(dir.join("checkpoint.ene"), &bytes).unwrap();
    let o = ene(&["resume", dir.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1));
    assert!(err.contains("checkpoint"), "{err}");
    assert_eq!(read(&dir, "policy.enepolicy"), policy);
    std::fs::remove_dir_all(&dir).unwrap();
    std::fs::remove_dir_all(&empty).unwrap();
}
