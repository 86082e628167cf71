//! The MuJoCo rows of `reproduce-paper`: ENE on HalfCheetah-v5 (and the
//! paper's variant of it), Pusher-v5 and Humanoid-v5, natively. The setup
//! (`setup-mujoco`) runs first; the runs go through ene-mujoco's `train`
//! example, built here with MuJoCo linked (the xtask itself cannot link
//! it: it must build where the library is absent). Without Python or pip,
//! every row says it was skipped, why and how to fix it.

use std::path::Path;

use crate::control::ControlEntry;
use crate::native::{self, Experiment, Stop};

const EXPERIMENTS: [Experiment; 6] = [
    Experiment {
        id: "control-halfcheetah-plan",
        task: "halfcheetah",
        policy: "plan",
        describe: "ENE + PLAN policy (no hidden layer), max-abs actions",
        population: 50,
        episodes: 1,
        generations: 70,
        quick_generations: 5,
        held_out: 10,
        max_seeds: 3,
        stop: Stop::AtThreshold,
        threshold: Some(3000.0),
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
        generations: 35,
        quick_generations: 5,
        held_out: 10,
        max_seeds: 3,
        stop: Stop::AtThreshold,
        threshold: Some(3000.0),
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
        quick_generations: 5,
        held_out: 10,
        max_seeds: 3,
        stop: Stop::AtThreshold,
        threshold: Some(4000.0),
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
        quick_generations: 5,
        held_out: 10,
        max_seeds: 3,
        stop: Stop::AtThreshold,
        threshold: None,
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
        quick_generations: 5,
        held_out: 10,
        max_seeds: 3,
        stop: Stop::AtThreshold,
        threshold: None,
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
        generations: 50,
        quick_generations: 4,
        held_out: 10,
        max_seeds: 3,
        stop: Stop::AtThreshold,
        threshold: None,
        extra: &[],
        figure: "control-humanoid.png",
        note: None,
    },
];

/// The MuJoCo rows: `seeds` runs each, capped at 3 (these runs take
/// minutes), or one run on the quick budgets if `quick`.
pub(crate) fn experiments(
    seeds: u64,
    quick: bool,
    python: Option<&str>,
    out: &Path,
) -> Result<Vec<ControlEntry>, String> {
    let examples = native::setup(python, |python| {
        crate::mujoco_setup::ensure(python)
            .and_then(|dir| crate::mujoco_setup::build_examples(&dir))
    });
    native::run_or_skip(&EXPERIMENTS, examples, "train", (seeds, quick), out)
}
