//! Acrobot-v1: swing the tip of a two-link pendulum above a line
//! (gymnasium's "book" dynamics, RK4 over dt = 0.2, reward −1 per step,
//! 500 steps).

use std::f64::consts::PI;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use ene_env::{Action, ActionSpace, EnvError, Environment, Step, check_observation, check_state};

use crate::uniform;

const DT: f64 = 0.2;
const L1: f64 = 1.0;
const M1: f64 = 1.0;
const M2: f64 = 1.0;
const LC1: f64 = 0.5;
const LC2: f64 = 0.5;
const MOI: f64 = 1.0;
const MAX_VEL_1: f64 = 4.0 * PI;
const MAX_VEL_2: f64 = 9.0 * PI;
const TORQUES: [f64; 3] = [-1.0, 0.0, 1.0];

/// Acrobot-v1 (three discrete torques: −1, 0, +1).
#[derive(Debug, Clone, Default)]
pub struct Acrobot {
    state: [f64; 4],
    steps: usize,
}

impl Acrobot {
    /// A new environment (call [`Environment::reset`] first).
    pub fn new() -> Self {
        Self::default()
    }

    fn observe(&self, obs: &mut [f32]) {
        let [t1, t2, d1, d2] = self.state;
        let values = [t1.cos(), t1.sin(), t2.cos(), t2.sin(), d1, d2];
        for (o, v) in obs.iter_mut().zip(values) {
            *o = v as f32;
        }
    }
}

/// The time derivative of (θ1, θ2, θ̇1, θ̇2) under torque `a`.
fn dsdt(s: [f64; 4], a: f64) -> [f64; 4] {
    let [theta1, theta2, dtheta1, dtheta2] = s;
    let g = 9.8;
    let d1 =
        M1 * LC1 * LC1 + M2 * (L1 * L1 + LC2 * LC2 + 2.0 * L1 * LC2 * theta2.cos()) + MOI + MOI;
    let d2 = M2 * (LC2 * LC2 + L1 * LC2 * theta2.cos()) + MOI;
    let phi2 = M2 * LC2 * g * (theta1 + theta2 - PI / 2.0).cos();
    let phi1 = -M2 * L1 * LC2 * dtheta2 * dtheta2 * theta2.sin()
        - 2.0 * M2 * L1 * LC2 * dtheta2 * dtheta1 * theta2.sin()
        + (M1 * LC1 + M2 * L1) * g * (theta1 - PI / 2.0).cos()
        + phi2;
    let ddtheta2 = (a + d2 / d1 * phi1 - M2 * L1 * LC2 * dtheta1 * dtheta1 * theta2.sin() - phi2)
        / (M2 * LC2 * LC2 + MOI - d2 * d2 / d1);
    let ddtheta1 = -(d2 * ddtheta2 + phi1) / d1;
    [dtheta1, dtheta2, ddtheta1, ddtheta2]
}

/// One classical Runge-Kutta step of length `dt`.
fn rk4(y: [f64; 4], a: f64, dt: f64) -> [f64; 4] {
    let add = |y: [f64; 4], k: [f64; 4], h: f64| std::array::from_fn(|i| y[i] + h * k[i]);
    let k1 = dsdt(y, a);
    let k2 = dsdt(add(y, k1, dt / 2.0), a);
    let k3 = dsdt(add(y, k2, dt / 2.0), a);
    let k4 = dsdt(add(y, k3, dt), a);
    std::array::from_fn(|i| y[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
}

/// `x` wrapped into [m, M] by whole periods (gymnasium's `wrap`).
fn wrap(mut x: f64, m: f64, big_m: f64) -> f64 {
    let diff = big_m - m;
    while x > big_m {
        x -= diff;
    }
    while x < m {
        x += diff;
    }
    x
}

impl Environment for Acrobot {
    fn name(&self) -> &'static str {
        "Acrobot-v1"
    }
    fn observation_dim(&self) -> usize {
        6
    }
    fn action_space(&self) -> ActionSpace {
        ActionSpace::Discrete(3)
    }
    fn max_steps(&self) -> usize {
        500
    }
    fn reset(&mut self, seed: u64, obs: &mut [f32]) -> Result<(), EnvError> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        // gymnasium draws in float64 and stores float32.
        let state: [f64; 4] =
            std::array::from_fn(|_| f64::from(uniform(&mut rng, -0.1, 0.1) as f32));
        self.reset_to(&state, obs)
    }
    fn reset_to(&mut self, state: &[f64], obs: &mut [f32]) -> Result<(), EnvError> {
        check_state(self.name(), state, 4)?;
        check_observation(self.name(), obs, 6)?;
        self.state.copy_from_slice(state);
        self.steps = 0;
        self.observe(obs);
        Ok(())
    }
    fn scene(&self) -> Option<ene_env::Scene> {
        Some(crate::scenes::acrobot(&self.state))
    }
    fn state(&self) -> Vec<f64> {
        self.state.to_vec()
    }
    fn step(&mut self, action: Action<'_>, obs: &mut [f32]) -> Result<Step, EnvError> {
        check_observation(self.name(), obs, 6)?;
        let torque = TORQUES[action.discrete(self.name(), TORQUES.len())?];
        let ns = rk4(self.state, torque, DT);
        self.state = [
            wrap(ns[0], -PI, PI),
            wrap(ns[1], -PI, PI),
            ns[2].clamp(-MAX_VEL_1, MAX_VEL_1),
            ns[3].clamp(-MAX_VEL_2, MAX_VEL_2),
        ];
        self.steps += 1;
        let [t1, t2, _, _] = self.state;
        let terminated = -t1.cos() - (t2 + t1).cos() > 1.0;
        self.observe(obs);
        Ok(Step {
            reward: if terminated { 0.0 } else { -1.0 },
            terminated,
            truncated: !terminated && self.steps >= self.max_steps(),
        })
    }
}
