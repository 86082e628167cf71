//! `cross-check-policy`: policy files trained natively by `ene train`,
//! scored by `ene evaluate` and, through the plan_ene wheel's `Policy`, in
//! gymnasium 1.4.0's own tasks on the same episode seeds: LunarLander
//! (Box2D) and HalfCheetah (MuJoCo). It fails unless each pair of means
//! agrees (see [`Check`]).

use std::path::{Path, PathBuf};
use std::process::Command;

use serde::Deserialize;

use plan_experiments::stats::{MeanCi, Paired};

use plan_setup::{EneBinary, Engine};
use plan_setup::{json_output, succeed};

/// gymnasium's tasks (Box2D and MuJoCo, the golden episodes' versions) and
/// the wheel's run-time requirements; the wheel goes in after.
const VENV: &str = "target/policy-check-venv";
pub(crate) const REQUIREMENTS: [&str; 4] = [
    "fixtures/golden/lunarlander-requirements.txt",
    "benches/peers/policy-check-requirements.txt",
    crate::python::MUJOCO_REQUIREMENTS,
    "crates/plan-py/requirements-runtime.txt",
];
const DIR: &str = "target/policy-check";
/// Episodes scored on each side, from `ene evaluate`'s default seed on.
const EPISODES: u64 = 100;
const FIRST_SEED: u64 = ene_cli::TEST_START;

/// One task's check.
struct Check {
    name: &'static str,
    engine: Engine,
    /// `ene train`'s flags after `--out`.
    train: &'static [&'static str],
    /// How far gymnasium's mean may be from ours: `None` for "within our
    /// mean's 95 % interval".
    tolerance: Option<f64>,
}

/// LunarLander: an MLP policy (16 tanh units, raw observations, max-abs
/// actions) that lands in most episodes, so contacts are checked too. Its
/// episodes are chaotic, so two builds of Box2D part ways within some of
/// them: the means must agree within a fixed 10 (5 % of the solved
/// threshold; measured 1.22 apart in docs/CONTROL.md). HalfCheetah: a
/// short PLAN run; gymnasium's mean must lie within our mean's 95 %
/// interval.
const CHECKS: [Check; 2] = [
    Check {
        name: "lunarlander",
        engine: Engine::Box2d,
        train: &[
            "--env",
            "LunarLanderContinuous-v3",
            "--policy",
            "mlp",
            "--hidden",
            "16",
            "--population",
            "100",
            "--episodes",
            "3",
            "--generations",
            "40",
            "--activation-mutate-prob",
            "0",
            "--activation-add-prob",
            "0",
            "--normalize",
            "false",
            "--action-map",
            "max-abs",
        ],
        tolerance: Some(10.0),
    },
    Check {
        name: "halfcheetah",
        engine: Engine::Mujoco,
        train: &[
            "--env",
            "HalfCheetah-v5",
            "--episodes",
            "1",
            "--generations",
            "20",
        ],
        tolerance: None,
    },
];

/// What `ene evaluate --json` prints (the parts read here).
#[derive(Deserialize)]
struct Evaluation {
    each: Vec<f64>,
}

/// What `benches/peers/score_policy.py` prints.
#[derive(Deserialize)]
struct Scored {
    env: String,
    returns: Vec<f64>,
}

pub(crate) fn run(python: &str) -> Result<(), String> {
    let ene = EneBinary::build(python);
    let (_, wheel) = crate::python::wheel_in_test_venv(python)?;
    let gym = plan_setup::pinned_venv(python, VENV, &REQUIREMENTS)?;
    crate::python::install_wheel(&gym, &wheel, VENV)?;
    let mut lines = Vec::new();
    let mut ok = true;
    for check in &CHECKS {
        let binary = ene.with(check.engine)?;
        let (line, agree) = check.run(binary, &gym)?;
        println!("{line}");
        lines.push(line);
        ok &= agree;
    }
    std::fs::write(Path::new(DIR).join("result.txt"), lines.join("\n") + "\n")
        .map_err(|e| format!("{DIR}/result.txt: {e}"))?;
    if ok {
        Ok(())
    } else {
        Err("a policy's return in gymnasium differs from ours".into())
    }
}

impl Check {
    /// Trains, scores both ways, compares: the report line and whether
    /// the sides agree.
    fn run(&self, ene: &Path, gym: &Path) -> Result<(String, bool), String> {
        let dir = PathBuf::from(DIR).join(self.name);
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(DIR).map_err(|e| format!("{DIR}: {e}"))?;
        eprintln!("[cross-check] {}: training a policy natively", self.name);
        succeed(
            Command::new(ene)
                .args(["train", "--quiet", "--out"])
                .arg(&dir)
                .args(self.train),
            &format!("ene train ({})", self.name),
        )?;
        let policy = dir.join("policy.enepolicy");
        let (seed, episodes) = (FIRST_SEED.to_string(), EPISODES.to_string());
        let ours: Evaluation = json_output(
            Command::new(ene).arg("evaluate").arg(&policy).args([
                "--json",
                "--seed",
                &seed,
                "--episodes",
                &episodes,
            ]),
            "ene evaluate",
        )?;
        eprintln!("[cross-check] {}: scoring it in gymnasium", self.name);
        let theirs: Scored = json_output(
            Command::new(gym)
                .arg("benches/peers/score_policy.py")
                .arg(&policy)
                .args([&seed, &episodes]),
            "score_policy.py",
        )?;
        Ok(self.compare(&theirs.env, &ours.each, &theirs.returns))
    }

    /// The report line and whether the sides agree: paired on the same
    /// seeds, with the count of episodes whose returns are the same to
    /// 1e-6 (relative).
    fn compare(&self, env: &str, ours: &[f64], theirs: &[f64]) -> (String, bool) {
        let (Some(p), Some(ci)) = (Paired::of(ours, theirs), MeanCi::of(ours)) else {
            let line = format!(
                "cross-check {env}: {} episodes of ours, {} of gymnasium's: DISAGREE",
                ours.len(),
                theirs.len()
            );
            return (line, false);
        };
        let (bar, agree) = match self.tolerance {
            Some(t) => (format!("tolerance ±{t}"), p.difference.abs() <= t),
            None => (
                format!("our mean's 95 % interval ±{:.2}", ci.half_width),
                p.difference.abs() <= ci.half_width,
            ),
        };
        let same = ours
            .iter()
            .zip(theirs)
            .filter(|(o, t)| (*o - *t).abs() <= 1e-6 * t.abs().max(1.0))
            .count();
        let line = format!(
            "cross-check {env}: {} episodes (seeds {FIRST_SEED}…), mean return ours {:.2}, gymnasium {:.2} (difference {:+.2}, {bar}); {same} of {} the same return: {}",
            p.n,
            p.mean_a,
            p.mean_b,
            p.difference,
            p.n,
            if agree { "agree" } else { "DISAGREE" }
        );
        (line, agree)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_returns_agree_and_shifted_ones_do_not() {
        let [lander, cheetah] = &CHECKS;
        let ours: Vec<f64> = (0..100).map(|i| 200.0 + f64::from(i % 7)).collect();
        assert!(lander.compare("e", &ours, &ours).1);
        assert!(cheetah.compare("e", &ours, &ours).1);
        assert!(
            lander
                .compare("e", &ours, &ours)
                .0
                .contains("100 of 100 the same")
        );
        let shifted: Vec<f64> = ours.iter().map(|r| r * 1.1).collect();
        assert!(!lander.compare("e", &ours, &shifted).1);
        assert!(!cheetah.compare("e", &ours, &shifted).1);
        // A fixed bar: a noisier sample with the same shift of the mean
        // does not pass more easily.
        let near: Vec<f64> = ours.iter().map(|r| r + 9.0).collect();
        assert!(lander.compare("e", &ours, &near).1);
        let noisy: Vec<f64> = ours
            .iter()
            .enumerate()
            .map(|(i, r)| r + 11.0 + if i % 2 == 0 { 300.0 } else { -300.0 })
            .collect();
        assert!(!lander.compare("e", &ours, &noisy).1);
        // Our interval: ±1.96 × 2 / √100 ≈ ±0.4 around 203.
        let off: Vec<f64> = ours.iter().map(|r| r + 1.0).collect();
        assert!(!cheetah.compare("e", &ours, &off).1);
        assert!(!lander.compare("e", &ours, &ours[..50]).1);
    }
}
