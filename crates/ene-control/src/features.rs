//! What a policy reads: the observation itself, or the observation with
//! its pairwise products appended.
//!
//! A PLAN policy is a sum of one function per input value, so its torque
//! cannot depend on a product of two observations. Some tasks need exactly
//! that: Pendulum-v1 must push along the motion at the bottom and against
//! it at the top, a sign set by `θ̇·cos θ`. Appending the products (as
//! polynomial features do for logistic regression) gives PLAN those inputs
//! while keeping one readable weight per output and input.

use serde::{Deserialize, Serialize};

/// The inputs a policy sees, computed from the (normalised) observation.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum ObsFeatures {
    /// The observation's values.
    #[default]
    Raw,
    /// The values, then every product `xᵢ·xⱼ` with `i ≤ j`, in row order.
    Quadratic,
}

impl ObsFeatures {
    /// Inputs for an observation of `dim` values.
    pub fn dim(self, dim: usize) -> usize {
        match self {
            ObsFeatures::Raw => dim,
            ObsFeatures::Quadratic => dim + dim * (dim + 1) / 2,
        }
    }

    /// The observation length whose inputs number `inputs`, if any.
    pub fn observation_dim(self, inputs: usize) -> Option<usize> {
        (0..=inputs).find(|&d| self.dim(d) == inputs)
    }

    /// Writes the inputs for `obs` into `out` (resized to
    /// [`ObsFeatures::dim`]).
    pub fn expand(self, obs: &[f32], out: &mut Vec<f32>) {
        out.clear();
        out.extend_from_slice(obs);
        if self == ObsFeatures::Quadratic {
            for (i, &a) in obs.iter().enumerate() {
                out.extend(obs[i..].iter().map(|&b| a * b));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quadratic_features_append_every_product_once() {
        let mut out = Vec::new();
        ObsFeatures::Quadratic.expand(&[2.0, 3.0, -1.0], &mut out);
        assert_eq!(out, [2.0, 3.0, -1.0, 4.0, 6.0, -2.0, 9.0, -3.0, 1.0]);
        assert_eq!(ObsFeatures::Quadratic.dim(3), out.len());
        ObsFeatures::Raw.expand(&[2.0, 3.0], &mut out);
        assert_eq!(out, [2.0, 3.0]);
        assert_eq!(ObsFeatures::Raw.dim(2), 2);
        assert_eq!(ObsFeatures::Quadratic.observation_dim(9), Some(3));
        assert_eq!(ObsFeatures::Quadratic.observation_dim(8), None);
        assert_eq!(ObsFeatures::Raw.observation_dim(8), Some(8));
    }
}
