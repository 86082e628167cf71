//! HalfCheetah-v5: a planar cheetah paid for running forward (its forward
//! velocity, minus 0.1 × the squared action), never terminated, truncated
//! at 1000 steps. Also the paper's variant, with a 0.003 s timestep.

use std::path::Path;

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

use crate::assets::{model_file, setup_dir};
use crate::error::MujocoError;
use crate::numpy::sum_squares;
use crate::sim::Sim;
use crate::task::{Core, Task, environment, noisy_pose};

/// Which HalfCheetah.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CheetahVariant {
    /// gymnasium 1.4.0's HalfCheetah-v5 (timestep 0.01 s, frame skip 5).
    V5,
    /// The paper's setup (its script `half_cheetah(ene).py` on
    /// HalfCheetah-v4, whose dynamics and rewards v5 keeps): the timestep
    /// set to 0.003 s, so an action lasts 0.015 s and 1000 steps are 15 s
    /// of running instead of 50. Pair it with `ActionMap::MaxAbs`, the
    /// reference's action normalisation.
    Paper,
}

const NOISE: f64 = 0.1;
const CTRL_COST_WEIGHT: f32 = 0.1;

/// HalfCheetah: 17 observations (positions but the forward one, then
/// velocities), 6 torques in [−1, 1].
#[derive(Debug, Clone)]
pub struct HalfCheetah {
    core: Core,
    variant: CheetahVariant,
}

impl HalfCheetah {
    /// HalfCheetah-v5 from the setup directory
    /// ([`crate::setup_dir`]).
    pub fn new() -> Result<Self, MujocoError> {
        Self::load(&setup_dir(), CheetahVariant::V5)
    }

    /// The paper's variant from the setup directory.
    pub fn paper() -> Result<Self, MujocoError> {
        Self::load(&setup_dir(), CheetahVariant::Paper)
    }

    /// `variant` from the model files in `dir` (`assets/half_cheetah.xml`).
    pub fn load(dir: &Path, variant: CheetahVariant) -> Result<Self, MujocoError> {
        let file = model_file(dir, "half_cheetah.xml")?;
        let timestep = (variant == CheetahVariant::Paper).then_some(0.003);
        let sim = Sim::load(&file, 5, timestep, [9, 9, 6, 8])?;
        let dim = sim.qpos0().len() - 1 + sim.nv();
        Ok(Self {
            core: Core::new(sim, dim),
            variant,
        })
    }

    /// The variant.
    pub fn variant(&self) -> CheetahVariant {
        self.variant
    }
}

impl Task for HalfCheetah {
    const NAME: &'static str = "HalfCheetah-v5";
    const MAX_STEPS: usize = 1000;

    fn name(&self) -> &'static str {
        match self.variant {
            CheetahVariant::V5 => Self::NAME,
            CheetahVariant::Paper => "HalfCheetah-paper",
        }
    }

    /// A side view that follows the torso, 5 m wide.
    fn scene(&self) -> ene_env::Scene {
        crate::drawing::side_view(&self.core.sim, 5.0, (-0.4, 1.6))
    }

    crate::task::core_field!();

    /// Positions uniform within ±0.1 of the default pose, velocities
    /// normal with standard deviation 0.1.
    fn draw_start(&self, rng: &mut ChaCha8Rng) -> (Vec<f64>, Vec<f64>) {
        let qpos = noisy_pose(&self.core.sim, NOISE, rng);
        let qvel = (0..self.core.sim.nv())
            .map(|_| NOISE * rng.sample::<f64, _>(StandardNormal))
            .collect();
        (qpos, qvel)
    }

    fn observe(&mut self) {
        let data = &self.core.sim.data;
        let (qpos, qvel) = (data.qpos(), data.qvel());
        let obs = &mut self.core.obs;
        obs[..qpos.len() - 1].copy_from_slice(&qpos[1..]);
        obs[qpos.len() - 1..].copy_from_slice(qvel);
    }

    fn advance(&mut self, action: &[f32]) -> (f64, bool) {
        let sim = &mut self.core.sim;
        let before = sim.data.qpos()[0];
        sim.step(action);
        let velocity = (sim.data.qpos()[0] - before) / sim.dt();
        // gymnasium's control cost is float32 arithmetic on the float32
        // action (numpy 2 keeps the weight a float32 scalar).
        let ctrl_cost = CTRL_COST_WEIGHT * sum_squares(action);
        (velocity - f64::from(ctrl_cost), false)
    }
}

environment!(HalfCheetah);
