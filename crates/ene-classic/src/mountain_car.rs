//! MountainCarContinuous-v0: drive an under-powered car up a hill
//! (gymnasium's dynamics, state stored in float32 as gymnasium does,
//! reward 100 at the goal less 0.1·a², 999 steps).

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use ene_env::{Action, ActionSpace, EnvError, Environment, Step, check_observation, check_state};

use crate::uniform;

const MIN_POSITION: f64 = -1.2;
const MAX_POSITION: f64 = 0.6;
const MAX_SPEED: f64 = 0.07;
const GOAL_POSITION: f64 = 0.45;
const POWER: f64 = 0.0015;

/// MountainCarContinuous-v0 (one continuous action in [−1, 1]).
#[derive(Debug, Clone, Default)]
pub struct MountainCarContinuous {
    // float32, as gymnasium stores it between steps.
    position: f32,
    velocity: f32,
    steps: usize,
}

impl MountainCarContinuous {
    /// A new environment (call [`Environment::reset`] first).
    pub fn new() -> Self {
        Self::default()
    }

    fn observe(&self, obs: &mut [f32]) {
        obs[0] = self.position;
        obs[1] = self.velocity;
    }
}

impl Environment for MountainCarContinuous {
    fn name(&self) -> &'static str {
        "MountainCarContinuous-v0"
    }
    fn observation_dim(&self) -> usize {
        2
    }
    fn action_space(&self) -> ActionSpace {
        ActionSpace::Continuous {
            low: vec![-1.0],
            high: vec![1.0],
        }
    }
    fn max_steps(&self) -> usize {
        999
    }
    fn reset(&mut self, seed: u64, obs: &mut [f32]) -> Result<(), EnvError> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let state = [uniform(&mut rng, -0.6, -0.4), 0.0];
        self.reset_to(&state, obs)
    }
    fn reset_to(&mut self, state: &[f64], obs: &mut [f32]) -> Result<(), EnvError> {
        check_state(self.name(), state, 2)?;
        check_observation(self.name(), obs, 2)?;
        self.position = state[0] as f32;
        self.velocity = state[1] as f32;
        self.steps = 0;
        self.observe(obs);
        Ok(())
    }
    fn scene(&self) -> Option<ene_env::Scene> {
        Some(crate::scenes::mountain_car(f64::from(self.position)))
    }
    fn state(&self) -> Vec<f64> {
        vec![f64::from(self.position), f64::from(self.velocity)]
    }
    fn step(&mut self, action: Action<'_>, obs: &mut [f32]) -> Result<Step, EnvError> {
        check_observation(self.name(), obs, 2)?;
        let a = action.continuous(self.name(), 1)?[0];
        let force = f64::from(a.clamp(-1.0, 1.0));
        let (mut position, mut velocity) = (f64::from(self.position), f64::from(self.velocity));
        velocity += force * POWER - 0.0025 * (3.0 * position).cos();
        velocity = velocity.clamp(-MAX_SPEED, MAX_SPEED);
        position = (position + velocity).clamp(MIN_POSITION, MAX_POSITION);
        if position == MIN_POSITION && velocity < 0.0 {
            velocity = 0.0;
        }
        let terminated = position >= GOAL_POSITION && velocity >= 0.0;
        let reward = if terminated { 100.0 } else { 0.0 } - f64::from(a) * f64::from(a) * 0.1;
        self.position = position as f32;
        self.velocity = velocity as f32;
        self.steps += 1;
        self.observe(obs);
        Ok(Step {
            reward,
            terminated,
            truncated: !terminated && self.steps >= self.max_steps(),
        })
    }
}
