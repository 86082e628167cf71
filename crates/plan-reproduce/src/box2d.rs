//! LunarLanderContinuous-v3 in `reproduce-paper` (its cross-check against
//! gymnasium is `policy_check.rs`). The runs go through `ene train`, built with
//! Box2D once cmake is set up (`setup-box2d`); without Python or pip the
//! rows say they were skipped, why and how to fix it.

use crate::native::{Experiment, OURS, PAPER, Stop};

/// The paper's two setups, judged as its test is: on 100 held-out
/// episodes, against gymnasium's "solved" 200 (the paper's 300 in the
/// note).
/// LunarLander with a PLAN policy, the paper's ENE.
const LUNARLANDER_PLAN: Experiment = Experiment {
    id: "control-lunarlander-plan",
    task: "lunarlander",
    policy: "plan",
    strategy: PAPER,
    describe: "ENE + PLAN policy (no hidden layer), pop 300, weight-mutation threshold 4",
    population: 300,
    episodes: 3,
    generations: 150,
    quick_generations: 5,
    // About what the paper's ENE spent in its 150 generations (21–33 M
    // steps, solved at generations 30–66), and an equal budget for the
    // row of our default beside it, whose landers hover longer: 57–61 M
    // steps in 150 generations, solved by generation 17.
    steps: Some(20_000_000),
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
};

/// The LunarLander rows.
pub const EXPERIMENTS: [Experiment; 3] = [
    LUNARLANDER_PLAN,
    // The row above with ENE as we ship it: the same setup and budget,
    // without the per-task mutation threshold.
    Experiment {
        id: "control-lunarlander-plan-ours",
        strategy: OURS,
        describe: "our default ENE (ranks, weighted recombination, adapted Gaussian steps in mirrored pairs) + PLAN policy, pop 300, raw observations",
        extra: &["--normalize", "false"],
        note: Some(
            "not the paper's ENE: the row above, run with `ene train`'s default strategy and no per-task threshold",
        ),
        ..LUNARLANDER_PLAN
    },
    Experiment {
        id: "control-lunarlander-mlp-expert",
        task: "lunarlander",
        policy: "mlp",
        strategy: PAPER,
        describe: "ENE + MLP 256×256 tanh, the paper's expert setup (pop 300, 10 shared episode seeds a generation, max-abs actions, raw observations)",
        population: 300,
        episodes: 10,
        generations: 30,
        quick_generations: 1,
        steps: None,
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
