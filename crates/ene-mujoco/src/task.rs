//! What the three tasks share: the simulation, the step count and the
//! observation, and the `Environment` implementation over them.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::sim::Sim;

/// The state every task carries.
#[derive(Debug, Clone)]
pub(crate) struct Core {
    pub(crate) sim: Sim,
    pub(crate) steps: usize,
    /// The last observation, in float64 as gymnasium returns it.
    pub(crate) obs: Vec<f64>,
}

impl Core {
    pub(crate) fn new(sim: Sim, dim: usize) -> Self {
        Self {
            sim,
            steps: 0,
            obs: vec![0.0; dim],
        }
    }
}

/// [`Task::core`] and [`Task::core_mut`] of a task that keeps its [`Core`]
/// in its field `core`.
macro_rules! core_field {
    () => {
        fn core(&self) -> &crate::task::Core {
            &self.core
        }

        fn core_mut(&mut self) -> &mut crate::task::Core {
            &mut self.core
        }
    };
}
pub(crate) use core_field;

/// One task's rules: its start distribution, observation and reward.
pub(crate) trait Task {
    const NAME: &'static str;
    const MAX_STEPS: usize;
    fn core(&self) -> &Core;
    fn core_mut(&mut self) -> &mut Core;
    /// Draws a start state (positions, velocities) from `rng`.
    fn draw_start(&self, rng: &mut ChaCha8Rng) -> (Vec<f64>, Vec<f64>);
    /// Writes the observation of the current state into the core.
    fn observe(&mut self);
    /// Applies `action` (steps the simulation) and returns the reward and
    /// whether the episode terminated.
    fn advance(&mut self, action: &[f32]) -> (f64, bool);
    /// What the task looks like now.
    fn scene(&self) -> ene_env::Scene;

    /// The name, with the variant for tasks that have one.
    fn name(&self) -> &'static str {
        Self::NAME
    }

    fn reset_seeded(&mut self, seed: u64) {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let (qpos, qvel) = self.draw_start(&mut rng);
        self.start_from(&qpos, &qvel);
    }

    fn start_from(&mut self, qpos: &[f64], qvel: &[f64]) {
        let core = self.core_mut();
        core.sim.reset(qpos, qvel);
        core.steps = 0;
        self.observe();
    }
}

/// Implements `ene_env::Environment` for a [`Task`], and the float64
/// observation accessor: every buffer, state and action is checked
/// against the model's sizes before MuJoCo sees it.
macro_rules! environment {
    ($ty:ty) => {
        impl $ty {
            /// The last observation in float64, exactly as gymnasium
            /// returns it (the `Environment` observation is its float32
            /// rounding).
            pub fn observation(&self) -> &[f64] {
                &crate::task::Task::core(self).obs
            }
        }

        impl ene_env::Environment for $ty {
            fn name(&self) -> &'static str {
                crate::task::Task::name(self)
            }
            fn observation_dim(&self) -> usize {
                crate::task::Task::core(self).obs.len()
            }
            fn action_space(&self) -> ene_env::ActionSpace {
                let (low, high) = crate::task::Task::core(self).sim.bounds().clone();
                ene_env::ActionSpace::Continuous { low, high }
            }
            fn max_steps(&self) -> usize {
                <$ty as crate::task::Task>::MAX_STEPS
            }
            fn reset(&mut self, seed: u64, obs: &mut [f32]) -> Result<(), ene_env::EnvError> {
                ene_env::check_observation(
                    <Self as ene_env::Environment>::name(self),
                    obs,
                    self.observation_dim(),
                )?;
                crate::task::Task::reset_seeded(self, seed);
                crate::task::write_f32(self.observation(), obs);
                Ok(())
            }
            fn reset_to(
                &mut self,
                state: &[f64],
                obs: &mut [f32],
            ) -> Result<(), ene_env::EnvError> {
                let sim = &crate::task::Task::core(self).sim;
                ene_env::check_state(
                    <Self as ene_env::Environment>::name(self),
                    state,
                    sim.state_len(),
                )?;
                ene_env::check_observation(
                    <Self as ene_env::Environment>::name(self),
                    obs,
                    self.observation_dim(),
                )?;
                let (qpos, qvel) = crate::task::Task::core(self).sim.split_state(state);
                crate::task::Task::start_from(self, qpos, qvel);
                crate::task::write_f32(self.observation(), obs);
                Ok(())
            }
            fn state(&self) -> Vec<f64> {
                crate::task::Task::core(self).sim.state()
            }
            fn scene(&self) -> Option<ene_env::Scene> {
                Some(crate::task::Task::scene(self))
            }
            fn step(
                &mut self,
                action: ene_env::Action<'_>,
                obs: &mut [f32],
            ) -> Result<ene_env::Step, ene_env::EnvError> {
                ene_env::check_observation(
                    <Self as ene_env::Environment>::name(self),
                    obs,
                    self.observation_dim(),
                )?;
                let dim = crate::task::Task::core(self).sim.bounds().0.len();
                let action = action.continuous(<Self as ene_env::Environment>::name(self), dim)?;
                let (reward, terminated) = crate::task::Task::advance(self, action);
                crate::task::Task::observe(self);
                let core = crate::task::Task::core_mut(self);
                core.steps += 1;
                let truncated = core.steps >= <$ty as crate::task::Task>::MAX_STEPS;
                crate::task::write_f32(self.observation(), obs);
                Ok(ene_env::Step {
                    reward,
                    terminated,
                    truncated,
                })
            }
        }
    };
}
pub(crate) use environment;

/// The default pose with each coordinate moved uniformly within ±`scale`
/// (gymnasium's `init_qpos + uniform(-scale, scale)`).
pub(crate) fn noisy_pose(sim: &Sim, scale: f64, rng: &mut ChaCha8Rng) -> Vec<f64> {
    let mut qpos = sim.qpos0();
    for q in &mut qpos {
        *q += rng.random_range(-scale..scale);
    }
    qpos
}

/// Rounds the float64 observation into the caller's float32 buffer.
pub(crate) fn write_f32(obs: &[f64], out: &mut [f32]) {
    for (o, v) in out.iter_mut().zip(obs) {
        *o = *v as f32;
    }
}
