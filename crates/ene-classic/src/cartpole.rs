//! CartPole-v1: keep a pole upright on a cart (gymnasium's dynamics, Euler
//! integration, reward 1 per step, 500 steps).

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use ene_env::{Action, ActionSpace, EnvError, Environment, Step, check_observation, check_state};

use crate::uniform;

const GRAVITY: f64 = 9.8;
const MASS_CART: f64 = 1.0;
const MASS_POLE: f64 = 0.1;
const TOTAL_MASS: f64 = MASS_CART + MASS_POLE;
const LENGTH: f64 = 0.5;
const POLE_MASS_LENGTH: f64 = MASS_POLE * LENGTH;
const FORCE: f64 = 10.0;
const TAU: f64 = 0.02;
const THETA_LIMIT: f64 = 12.0 * 2.0 * std::f64::consts::PI / 360.0;
const X_LIMIT: f64 = 2.4;

/// CartPole-v1.
#[derive(Debug, Clone, Default)]
pub struct CartPole {
    state: [f64; 4],
    steps: usize,
    done: bool,
}

impl CartPole {
    /// A new environment (call [`Environment::reset`] first).
    pub fn new() -> Self {
        Self::default()
    }

    fn observe(&self, obs: &mut [f32]) {
        for (o, s) in obs.iter_mut().zip(self.state) {
            *o = s as f32;
        }
    }
}

impl Environment for CartPole {
    fn name(&self) -> &'static str {
        "CartPole-v1"
    }
    fn observation_dim(&self) -> usize {
        4
    }
    fn action_space(&self) -> ActionSpace {
        ActionSpace::Discrete(2)
    }
    fn max_steps(&self) -> usize {
        500
    }
    fn reset(&mut self, seed: u64, obs: &mut [f32]) -> Result<(), EnvError> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let state: [f64; 4] = std::array::from_fn(|_| uniform(&mut rng, -0.05, 0.05));
        self.reset_to(&state, obs)
    }
    fn reset_to(&mut self, state: &[f64], obs: &mut [f32]) -> Result<(), EnvError> {
        check_state(self.name(), state, 4)?;
        check_observation(self.name(), obs, 4)?;
        self.state.copy_from_slice(state);
        self.steps = 0;
        self.done = false;
        self.observe(obs);
        Ok(())
    }
    fn scene(&self) -> Option<ene_env::Scene> {
        Some(crate::scenes::cartpole(&self.state))
    }
    fn state(&self) -> Vec<f64> {
        self.state.to_vec()
    }
    fn step(&mut self, action: Action<'_>, obs: &mut [f32]) -> Result<Step, EnvError> {
        check_observation(self.name(), obs, 4)?;
        let [x, x_dot, theta, theta_dot] = self.state;
        let force = if action.discrete(self.name(), 2)? == 1 {
            FORCE
        } else {
            -FORCE
        };
        let (sin, cos) = theta.sin_cos();
        let temp = (force + POLE_MASS_LENGTH * theta_dot * theta_dot * sin) / TOTAL_MASS;
        let theta_acc = (GRAVITY * sin - cos * temp)
            / (LENGTH * (4.0 / 3.0 - MASS_POLE * cos * cos / TOTAL_MASS));
        let x_acc = temp - POLE_MASS_LENGTH * theta_acc * cos / TOTAL_MASS;
        self.state = [
            x + TAU * x_dot,
            x_dot + TAU * x_acc,
            theta + TAU * theta_dot,
            theta_dot + TAU * theta_acc,
        ];
        self.steps += 1;
        let [x, _, theta, _] = self.state;
        let terminated =
            !(-X_LIMIT..=X_LIMIT).contains(&x) || !(-THETA_LIMIT..=THETA_LIMIT).contains(&theta);
        // Reward 1 up to and including the step that ends the episode.
        let reward = if self.done { 0.0 } else { 1.0 };
        self.done |= terminated;
        self.observe(obs);
        Ok(Step {
            reward,
            terminated,
            truncated: !terminated && self.steps >= self.max_steps(),
        })
    }
}
