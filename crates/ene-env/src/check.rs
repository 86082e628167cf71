//! The buffer and state checks every implementation makes before it
//! touches its physics.

use crate::error::EnvError;

/// `Ok` when the observation buffer `obs` holds exactly `dim` values.
///
/// ```
/// assert!(ene_env::check_observation("CartPole-v1", &[0.0; 4], 4).is_ok());
/// assert!(ene_env::check_observation("CartPole-v1", &[0.0; 3], 4).is_err());
/// ```
pub fn check_observation(env: &'static str, obs: &[f32], dim: usize) -> Result<(), EnvError> {
    if obs.len() == dim {
        Ok(())
    } else {
        Err(EnvError::ObservationLength {
            env,
            expected: dim,
            found: obs.len(),
        })
    }
}

/// `Ok` when a start state holds exactly `len` values.
///
/// ```
/// assert!(ene_env::check_state("Pendulum-v1", &[0.1, 0.0], 2).is_ok());
/// assert!(ene_env::check_state("Pendulum-v1", &[0.1], 2).is_err());
/// ```
pub fn check_state(env: &'static str, state: &[f64], len: usize) -> Result<(), EnvError> {
    if state.len() == len {
        Ok(())
    } else {
        Err(EnvError::StateLength {
            env,
            expected: len,
            found: state.len(),
        })
    }
}
