//! `bench-peers`' flags, as plan-benches' options.

use std::path::PathBuf;

use plan_benches::peers::PeerOptions;

/// Options of `bench-peers`.
#[derive(clap::Args)]
pub(crate) struct PeerArgs {
    /// Rounds of A/B alternation per workload.
    #[arg(long, default_value_t = 3)]
    rounds: usize,
    /// Timed runs per side and round.
    #[arg(long, default_value_t = 5)]
    reps: usize,
    /// Skip the 10⁶-row workloads.
    #[arg(long)]
    quick: bool,
    /// Directory holding heart-splits/ (default: $PLAN_DATA_DIR, else the
    /// shipped fixtures/datasets/).
    #[arg(long)]
    data_dir: Option<PathBuf>,
    /// The Python 3 used to create the virtual environment.
    #[arg(long, default_value = "python3")]
    python: String,
    /// Seeds per control case (ENE on our environments against the
    /// reference's ENE on gymnasium; the quality comparison's rank test
    /// wants 10); 0 skips the control cases.
    #[arg(long, default_value_t = 10)]
    control_seeds: u64,
    /// Seconds after which a reference control run stops unsolved.
    #[arg(long, default_value_t = 300.0)]
    control_budget: f64,
    /// Run only the control cases.
    #[arg(long)]
    control_only: bool,
    /// Pusher runs per side in the MuJoCo cases (at 5 a side the rank test
    /// can reach p = 0.008; at 3, no less than 0.1); 0 skips them.
    #[arg(long, default_value_t = 5)]
    mujoco_seeds: u64,
    /// Run only the MuJoCo cases.
    #[arg(long)]
    mujoco_only: bool,
    /// Run only the LunarLander cases.
    #[arg(long)]
    lunarlander_only: bool,
    /// Run only the classification baselines against scikit-learn's
    /// (fails when our logistic regression is more than 0.01 off).
    #[arg(long)]
    baselines_only: bool,
    /// Run only the workloads whose name contains this text (e.g.
    /// `predict-linear`).
    #[arg(long)]
    only: Option<String>,
}

impl PeerArgs {
    /// The options these flags give.
    pub(crate) fn options(self) -> PeerOptions {
        PeerOptions {
            rounds: self.rounds,
            reps: self.reps,
            quick: self.quick,
            data_dir: plan_fixtures::data_dir(self.data_dir.as_deref()),
            python: self.python,
            control_seeds: self.control_seeds,
            control_budget: self.control_budget,
            control_only: self.control_only,
            mujoco_seeds: self.mujoco_seeds,
            mujoco_only: self.mujoco_only,
            lunarlander_only: self.lunarlander_only,
            baselines_only: self.baselines_only,
            only: self.only,
        }
    }
}
