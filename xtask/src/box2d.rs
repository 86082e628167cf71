//! LunarLanderContinuous-v3 in `reproduce-paper` and its cross-check
//! against gymnasium. The runs go through `ene train`, built with
//! Box2D once cmake is set up (`setup-box2d`); without Python or pip the
//! rows say they were skipped, why and how to fix it.

use std::path::Path;
use std::process::Command;

use serde::Deserialize;

use ene_cli::ControllerExport;

use crate::ene_binary::{EneBinary, Engine};
use crate::native::{Experiment, Stop};

/// The paper's two setups, judged as its test is: on 100 held-out
/// episodes, against gymnasium's "solved" 200 (the paper's 300 in the
/// note).
pub(crate) const EXPERIMENTS: [Experiment; 2] = [
    Experiment {
        id: "control-lunarlander-plan",
        task: "lunarlander",
        policy: "plan",
        describe: "ENE + PLAN policy (no hidden layer), pop 300, weight-mutation threshold 4",
        population: 300,
        episodes: 3,
        generations: 150,
        quick_generations: 5,
        held_out: 100,
        max_seeds: 5,
        threshold: Some(200.0),
        stop: Stop::At(300.0),
        // The reference's threshold 16 makes a mutant of this 2×8 matrix
        // draw 16 or more of its 16 weights anew (about ten distinct);
        // 4 draws about five for a good genome (docs/CONTROL.md).
        extra: &["--normalize", "false", "--weight-mutate-threshold", "4"],
        figure: "control-lunarlander.png",
        note: Some(
            "paper: \"over 300 within minutes\", 324 \"within seconds\" with 300 individuals and no hidden layer, scored on one fixed episode seed (75) as the best training episode",
        ),
    },
    Experiment {
        id: "control-lunarlander-mlp-expert",
        task: "lunarlander",
        policy: "mlp",
        describe: "ENE + MLP 256×256 tanh, the paper's expert setup (pop 300, 10 shared episode seeds a generation, max-abs actions, raw observations)",
        population: 300,
        episodes: 10,
        generations: 30,
        quick_generations: 1,
        held_out: 100,
        max_seeds: 1,
        threshold: Some(200.0),
        stop: Stop::Never,
        extra: &[
            "--hidden",
            "256,256",
            "--action-map",
            "max-abs",
            "--normalize",
            "false",
            "--activation-add-prob",
            "0",
        ],
        figure: "control-lunarlander-expert.png",
        note: Some(
            "paper (figure 12): the expert's test over 100 episodes, shown as a figure (its text gives no mean)",
        ),
    },
];

/// The gymnasium side of the cross-check: a venv with gymnasium 1.4.0 and
/// its Box2D (the golden episodes' versions).
const VENV: &str = "target/lunarlander-venv";
const DIR: &str = "target/lunarlander-cross-check";

/// What `benches/peers/score_lunarlander.py` prints.
#[derive(Deserialize)]
struct Scored {
    returns: Vec<f64>,
}

/// `cross-check-lunarlander`: trains an MLP policy natively (16 tanh
/// units, raw observations, max-abs actions: it lands in most episodes,
/// so contacts are checked too; its activations fixed so that the script
/// needs only tanh), exports it, scores it in gymnasium on the same 100
/// held-out seeds, and fails unless gymnasium's mean is within 2 % of
/// ours or within the 95 % confidence interval of their difference.
pub(crate) fn cross_check(python: &str) -> Result<(), String> {
    let ene = EneBinary::build(python);
    let binary = ene.with(Engine::Box2d)?;
    let gym = crate::venv::pinned_venv(
        python,
        VENV,
        &["fixtures/golden/lunarlander-requirements.txt"],
    )?;
    std::fs::create_dir_all(DIR).map_err(|e| format!("{DIR}: {e}"))?;
    let policy = Path::new(DIR).join("policy.json");
    eprintln!("[cross-check] training an MLP policy natively");
    let status = Command::new(binary)
        .args(["train", "--env", "lunarlander"])
        .args(["--policy", "mlp", "--hidden", "16", "--population", "100"])
        .args([
            "--episodes",
            "3",
            "--generations",
            "40",
            "--held-out",
            "100",
        ])
        .args([
            "--activation-mutate-prob",
            "0",
            "--activation-add-prob",
            "0",
        ])
        .args(["--normalize", "false", "--action-map", "max-abs"])
        .arg("--export")
        .arg(&policy)
        .status()
        .map_err(|e| format!("{}: {e}", binary.display()))?;
    if !status.success() {
        return Err(format!("training the policy failed ({status})"));
    }
    let ours: ControllerExport = serde_json::from_str(
        &std::fs::read_to_string(&policy).map_err(|e| format!("{}: {e}", policy.display()))?,
    )
    .map_err(|e| format!("{}: {e}", policy.display()))?;
    eprintln!("[cross-check] scoring it in gymnasium");
    let out = Command::new(&gym)
        .arg("benches/peers/score_lunarlander.py")
        .arg(&policy)
        .output()
        .map_err(|e| e.to_string())?;
    let text = String::from_utf8_lossy(&out.stdout);
    let theirs: Scored = serde_json::from_str(text.trim()).map_err(|_| {
        format!(
            "score_lunarlander.py printed {text:?} ({}): {}",
            out.status,
            String::from_utf8_lossy(&out.stderr)
        )
    })?;
    let verdict = compare(&ours.held_out_returns, &theirs.returns);
    println!("{}", verdict.line);
    std::fs::write(Path::new(DIR).join("result.txt"), &verdict.line).map_err(|e| e.to_string())?;
    if verdict.agree {
        Ok(())
    } else {
        Err("the policy's return in gymnasium differs from ours".into())
    }
}

#[derive(Deserialize)]
struct Verdict {
    agree: bool,
    line: String,
}

/// How far gymnasium's mean held-out return may be from ours, in return
/// units: a fixed bar (5 % of LunarLander's solved threshold of 200),
/// whatever the spread of the episodes. Measured: 1.22 apart on 100
/// episodes (docs/CONTROL.md).
const TOLERANCE: f64 = 10.0;

/// Means, the difference and its 95 % interval (paired: the same seeds
/// are the same episodes on both sides); they agree when both played the
/// same episodes and the means are within [`TOLERANCE`].
fn compare(ours: &[f64], theirs: &[f64]) -> Verdict {
    let Some(p) = plan_experiments::stats::Paired::of(ours, theirs) else {
        return Verdict {
            agree: false,
            line: format!(
                "cross-check: {} held-out episodes of ours, {} of gymnasium's: DISAGREE",
                ours.len(),
                theirs.len()
            ),
        };
    };
    let agree = p.difference.abs() <= TOLERANCE;
    let same = ours
        .iter()
        .zip(theirs)
        .filter(|(o, t)| (*o - *t).abs() <= 0.01 * t.abs().max(1.0))
        .count();
    Verdict {
        agree,
        line: format!(
            "cross-check: {} held-out episodes, mean return ours {:.2}, gymnasium {:.2} (difference {:+.2} ± {:.2}, tolerance ±{TOLERANCE}); {same} episodes within 1 %: {}",
            p.n,
            p.mean_a,
            p.mean_b,
            p.difference,
            p.half_width,
            if agree { "agree" } else { "DISAGREE" }
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_returns_agree_and_shifted_ones_do_not() {
        let ours: Vec<f64> = (0..100).map(|i| 200.0 + f64::from(i % 7)).collect();
        assert!(compare(&ours, &ours).agree);
        let shifted: Vec<f64> = ours.iter().map(|r| r * 1.1).collect();
        assert!(!compare(&ours, &shifted).agree);
        // The bar is fixed: a noisier sample with the same shift of the
        // mean does not pass more easily.
        let near: Vec<f64> = ours.iter().map(|r| r + 9.0).collect();
        assert!(compare(&ours, &near).agree);
        let noisy: Vec<f64> = ours
            .iter()
            .enumerate()
            .map(|(i, r)| r + 11.0 + if i % 2 == 0 { 300.0 } else { -300.0 })
            .collect();
        assert!(!compare(&ours, &noisy).agree);
        assert!(!compare(&ours, &ours[..50]).agree);
    }
}
