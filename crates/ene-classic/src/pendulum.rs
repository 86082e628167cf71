//! Pendulum-v1: swing a pendulum up and keep it upright with a bounded
//! torque (gymnasium's dynamics, reward −(θ² + 0.1·θ̇² + 0.001·u²), 200
//! steps).

use std::f64::consts::PI;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use ene_env::{Action, ActionSpace, EnvError, Environment, Step, check_observation, check_state};

use crate::uniform;

const MAX_SPEED: f64 = 8.0;
const MAX_TORQUE: f64 = 2.0;
const DT: f64 = 0.05;
const G: f64 = 10.0;
const M: f64 = 1.0;
const L: f64 = 1.0;

/// Pendulum-v1 (one continuous action: the torque).
#[derive(Debug, Clone, Default)]
pub struct Pendulum {
    th: f64,
    thdot: f64,
    steps: usize,
}

impl Pendulum {
    /// A new environment (call [`Environment::reset`] first).
    pub fn new() -> Self {
        Self::default()
    }

    fn observe(&self, obs: &mut [f32]) {
        obs[0] = self.th.cos() as f32;
        obs[1] = self.th.sin() as f32;
        obs[2] = self.thdot as f32;
    }
}

/// The angle in [−π, π) (floored modulo, as Python's `%`).
fn angle_normalize(x: f64) -> f64 {
    (x + PI).rem_euclid(2.0 * PI) - PI
}

impl Environment for Pendulum {
    fn name(&self) -> &'static str {
        "Pendulum-v1"
    }
    fn observation_dim(&self) -> usize {
        3
    }
    fn action_space(&self) -> ActionSpace {
        ActionSpace::Continuous {
            low: vec![-MAX_TORQUE as f32],
            high: vec![MAX_TORQUE as f32],
        }
    }
    fn max_steps(&self) -> usize {
        200
    }
    fn reset(&mut self, seed: u64, obs: &mut [f32]) -> Result<(), EnvError> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let state = [uniform(&mut rng, -PI, PI), uniform(&mut rng, -1.0, 1.0)];
        self.reset_to(&state, obs)
    }
    fn reset_to(&mut self, state: &[f64], obs: &mut [f32]) -> Result<(), EnvError> {
        check_state(self.name(), state, 2)?;
        check_observation(self.name(), obs, 3)?;
        self.th = state[0];
        self.thdot = state[1];
        self.steps = 0;
        self.observe(obs);
        Ok(())
    }
    fn scene(&self) -> Option<ene_env::Scene> {
        Some(crate::scenes::pendulum(self.th))
    }
    fn state(&self) -> Vec<f64> {
        vec![self.th, self.thdot]
    }
    fn step(&mut self, action: Action<'_>, obs: &mut [f32]) -> Result<Step, EnvError> {
        check_observation(self.name(), obs, 3)?;
        let u = f64::from(action.continuous(self.name(), 1)?[0]).clamp(-MAX_TORQUE, MAX_TORQUE);
        // gymnasium clips in float32: round u as it does.
        let u = f64::from(u as f32);
        let costs =
            angle_normalize(self.th).powi(2) + 0.1 * self.thdot * self.thdot + 0.001 * u * u;
        let thdot = (self.thdot
            + (3.0 * G / (2.0 * L) * self.th.sin() + 3.0 / (M * L * L) * u) * DT)
            .clamp(-MAX_SPEED, MAX_SPEED);
        self.th += thdot * DT;
        self.thdot = thdot;
        self.steps += 1;
        self.observe(obs);
        Ok(Step {
            reward: -costs,
            terminated: false,
            truncated: self.steps >= self.max_steps(),
        })
    }
}
