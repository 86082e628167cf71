//! The MuJoCo rows of `reproduce-paper`: ENE on HalfCheetah-v5 (and the
//! paper's variant of it), Pusher-v5 and Humanoid-v5, natively. The setup
//! (`setup-mujoco`) runs first; the runs go through `ene train`, built
//! here with MuJoCo linked (the xtask itself cannot link it: it must build
//! where the library is absent). Without Python or pip, every row says it
//! was skipped, why and how to fix it.

use crate::native::{Experiment, OURS, PAPER, Stop};

/// HalfCheetah-v5 with a PLAN policy, the paper's ENE.
const HALFCHEETAH_PLAN: Experiment = Experiment {
    id: "control-halfcheetah-plan",
    task: "halfcheetah",
    policy: "plan",
    strategy: PAPER,
    describe: "ENE + PLAN policy (no hidden layer), max-abs actions",
    population: 50,
    episodes: 1,
    generations: 70,
    quick_generations: 5,
    steps: None,
    held_out: 10,
    max_seeds: 3,
    stop: Stop::AtThreshold,
    threshold: Some(3000.0),
    extra: &["--action-map", "max-abs", "--normalize", "false"],
    figure: "control-halfcheetah.png",
    note: None,
};

/// Pusher-v5 with a PLAN policy, the paper's ENE.
const PUSHER_PLAN: Experiment = Experiment {
    id: "control-pusher-plan",
    task: "pusher",
    policy: "plan",
    strategy: PAPER,
    describe: "ENE + PLAN policy (no hidden layer)",
    population: 50,
    episodes: 3,
    generations: 50,
    quick_generations: 5,
    steps: None,
    held_out: 10,
    max_seeds: 3,
    stop: Stop::AtThreshold,
    threshold: None,
    extra: &[],
    figure: "control-pusher.png",
    note: None,
};

/// The MuJoCo rows.
pub const EXPERIMENTS: [Experiment; 7] = [
    HALFCHEETAH_PLAN,
    // The row above with ENE as we ship it: the same setup and budget.
    Experiment {
        id: "control-halfcheetah-plan-ours",
        strategy: OURS,
        describe: "our default ENE (ranks, weighted recombination, adapted Gaussian steps in mirrored pairs) + PLAN policy, max-abs actions",
        note: Some("not the paper's ENE: the row above, run with `ene train`'s default strategy"),
        ..HALFCHEETAH_PLAN
    },
    Experiment {
        id: "control-halfcheetah-mlp",
        policy: "mlp",
        describe: "ENE + MLP policy (16 tanh hidden), max-abs actions",
        generations: 35,
        extra: &[
            "--action-map",
            "max-abs",
            "--normalize",
            "false",
            "--hidden",
            "16",
        ],
        ..HALFCHEETAH_PLAN
    },
    Experiment {
        id: "control-halfcheetah-paper-plan",
        task: "halfcheetah-paper",
        policy: "plan",
        strategy: PAPER,
        describe: "ENE + PLAN policy, the paper's setup (timestep 0.003 s, max-abs actions, no activation additions)",
        population: 50,
        episodes: 1,
        generations: 100,
        quick_generations: 5,
        steps: None,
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
    PUSHER_PLAN,
    Experiment {
        id: "control-pusher-mlp",
        policy: "mlp",
        describe: "ENE + MLP policy (16 tanh hidden)",
        extra: &["--hidden", "16"],
        ..PUSHER_PLAN
    },
    Experiment {
        id: "control-humanoid-plan",
        task: "humanoid",
        policy: "plan",
        strategy: PAPER,
        describe: "ENE + PLAN policy (no hidden layer)",
        population: 50,
        episodes: 1,
        generations: 50,
        quick_generations: 4,
        steps: None,
        held_out: 10,
        max_seeds: 3,
        stop: Stop::AtThreshold,
        threshold: None,
        extra: &[],
        figure: "control-humanoid.png",
        note: None,
    },
];
