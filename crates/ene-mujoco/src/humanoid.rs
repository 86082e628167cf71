//! Humanoid-v5: a 3-D humanoid paid 1.25 × its forward centre-of-mass
//! velocity plus 5 for each step it stays healthy (torso height in
//! (1, 2)), minus 0.1 × the squared controls and 5e−7 × the squared
//! contact forces (capped at 10); terminated when unhealthy, truncated at
//! 1000 steps.

use std::path::Path;

use rand::Rng;
use rand_chacha::ChaCha8Rng;

use crate::assets::{model_file, setup_dir};
use crate::error::MujocoError;
use crate::numpy::{sum, sum_squares};
use crate::sim::Sim;
use crate::task::{Core, Task, environment, noisy_pose};

const NOISE: f64 = 0.01;
const FORWARD_WEIGHT: f64 = 1.25;
const HEALTHY_REWARD: f64 = 5.0;
const CTRL_COST_WEIGHT: f64 = 0.1;
const CONTACT_COST_WEIGHT: f64 = 5e-7;
const CONTACT_COST_MAX: f64 = 10.0;
const HEALTHY_Z: (f64, f64) = (1.0, 2.0);

/// Humanoid: 348 observations (positions but x and y, velocities, then
/// per body but the world: inertia, velocity, external force; and the
/// actuator forces), 17 torques in [−0.4, 0.4].
#[derive(Debug, Clone)]
pub struct Humanoid {
    core: Core,
    /// `body_mass.sum()`, in numpy's order.
    total_mass: f64,
}

impl Humanoid {
    /// Humanoid-v5 from the setup directory ([`crate::setup_dir`]).
    pub fn new() -> Result<Self, MujocoError> {
        Self::load(&setup_dir())
    }

    /// Humanoid-v5 from the model files in `dir` (`assets/humanoid.xml`).
    pub fn load(dir: &Path) -> Result<Self, MujocoError> {
        let file = model_file(dir, "humanoid.xml")?;
        let sim = Sim::load(&file, 5, None, [24, 23, 17, 14])?;
        let model = sim.model();
        let (nq, nv, nbody) = (
            model.nq() as usize,
            model.nv() as usize,
            model.nbody() as usize,
        );
        let dim = (nq - 2) + nv + (nbody - 1) * (10 + 6 + 6) + (nv - 6);
        let total_mass = sum(model.body_mass());
        Ok(Self {
            core: Core::new(sim, dim),
            total_mass,
        })
    }

    fn healthy(&self) -> bool {
        let z = self.core.sim.data.qpos()[2];
        HEALTHY_Z.0 < z && z < HEALTHY_Z.1
    }

    /// The (x, y) of the centre of mass: gymnasium's `mass_center`, a
    /// multiply-then-add over bodies in order, over the total mass.
    fn mass_center(&self) -> [f64; 2] {
        let (mass, xipos) = (
            self.core.sim.model().body_mass(),
            self.core.sim.data.xipos(),
        );
        let mut num = [0.0f64; 2];
        for (m, x) in mass.iter().zip(xipos) {
            num[0] += m * x[0];
            num[1] += m * x[1];
        }
        [num[0] / self.total_mass, num[1] / self.total_mass]
    }
}

impl Task for Humanoid {
    const NAME: &'static str = "Humanoid-v5";
    const MAX_STEPS: usize = 1000;

    /// A side view that follows the torso, 3 m wide.
    fn scene(&self) -> ene_env::Scene {
        crate::drawing::side_view(&self.core.sim, 3.0, (-0.3, 2.2))
    }

    crate::task::core_field!();

    /// Positions and velocities uniform within ±0.01 of the default pose
    /// and of rest.
    fn draw_start(&self, rng: &mut ChaCha8Rng) -> (Vec<f64>, Vec<f64>) {
        let qpos = noisy_pose(&self.core.sim, NOISE, rng);
        let qvel = (0..self.core.sim.nv())
            .map(|_| rng.random_range(-NOISE..NOISE))
            .collect();
        (qpos, qvel)
    }

    fn observe(&mut self) {
        let data = &self.core.sim.data;
        let mut at = 0;
        let obs = &mut self.core.obs;
        let mut put = |values: &[f64]| {
            obs[at..at + values.len()].copy_from_slice(values);
            at += values.len();
        };
        put(&data.qpos()[2..]);
        put(data.qvel());
        data.cinert()[1..].iter().for_each(|b| put(b));
        data.cvel()[1..].iter().for_each(|b| put(b));
        put(&data.qfrc_actuator()[6..]);
        data.cfrc_ext()[1..].iter().for_each(|b| put(b));
    }

    fn advance(&mut self, action: &[f32]) -> (f64, bool) {
        let before = self.mass_center();
        self.core.sim.step(action);
        let after = self.mass_center();
        let velocity = (after[0] - before[0]) / self.core.sim.dt();
        let healthy = self.healthy();
        let rewards = FORWARD_WEIGHT * velocity + if healthy { HEALTHY_REWARD } else { 0.0 };
        let data = &self.core.sim.data;
        let ctrl_cost = CTRL_COST_WEIGHT * sum_squares(data.ctrl());
        // `np.sum` of the (nbody, 6) array runs over it as one contiguous
        // array.
        let contact_cost = (CONTACT_COST_WEIGHT * sum_squares(data.cfrc_ext().as_flattened()))
            .min(CONTACT_COST_MAX);
        (rewards - (ctrl_cost + contact_cost), !healthy)
    }
}

environment!(Humanoid);
