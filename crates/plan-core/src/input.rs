//! What happens to raw samples before they meet the weights: scaling,
//! potentiation and optional per-sample normalisation, block by block.

use plan_activations::{Activation, Potentiation};

use crate::error::CoreError;
use crate::scaler::StandardScaler;

/// Values per block of samples: a block of input and its potentiation stay
/// in cache while the activations and the matrix product pass over them.
const BLOCK_VALUES: usize = 16 * 1024;

/// The input side of a PLAN model: `x ↦ A(scale(x))`, optionally divided by
/// its max-abs per sample.
#[derive(Debug, Clone, PartialEq)]
pub struct InputTransform {
    potentiation: Potentiation,
    scaler: Option<StandardScaler>,
    auto_normalize: bool,
}

impl InputTransform {
    /// A transform of the given parts.
    pub fn new(
        potentiation: Potentiation,
        scaler: Option<StandardScaler>,
        auto_normalize: bool,
    ) -> Self {
        Self {
            potentiation,
            scaler,
            auto_normalize,
        }
    }

    /// The potentiation.
    pub fn potentiation(&self) -> &Potentiation {
        &self.potentiation
    }

    /// The standard scaler, when the model scales its input.
    pub fn scaler(&self) -> Option<&StandardScaler> {
        self.scaler.as_ref()
    }

    /// Whether each sample's `A(x)` is divided by its max-abs.
    pub fn auto_normalize(&self) -> bool {
        self.auto_normalize
    }

    /// Checks that the scaler (if any) has `n_features` features.
    pub(crate) fn check_features(&self, n_features: usize) -> Result<(), CoreError> {
        match &self.scaler {
            Some(s) if s.n_features() != n_features => Err(CoreError::ShapeMismatch {
                what: "scaler features",
                expected: s.n_features(),
                found: n_features,
            }),
            _ => Ok(()),
        }
    }

    /// Samples per block of the fit's and the predictions' products for
    /// `n_features` features: a block of input and its potentiation stay in
    /// cache. Updating a model with chunks of whole blocks adds its sums in
    /// the order of one fit of all the rows (the same bits).
    pub fn block_rows(n_features: usize) -> usize {
        (BLOCK_VALUES / n_features.max(1)).max(16)
    }

    /// Whether the transform leaves samples unchanged (linear potentiation,
    /// no scaler, no normalisation), so blocks can be used as they are.
    pub(crate) fn is_identity(&self) -> bool {
        self.scaler.is_none()
            && !self.auto_normalize
            && self.potentiation.activations() == [Activation::Linear]
    }

    /// The transformed block: `raw` itself for the identity, else written
    /// into `out`, with `scratch` holding the scaled input when there is a
    /// scaler. Both buffers are reused across blocks without reallocating
    /// once they have grown to a block.
    pub(crate) fn apply_block<'a>(
        &self,
        raw: &'a [f32],
        n_features: usize,
        scratch: &mut Vec<f32>,
        out: &'a mut Vec<f32>,
    ) -> Result<&'a [f32], CoreError> {
        if self.is_identity() {
            return Ok(raw);
        }
        out.resize(raw.len(), 0.0);
        let input = match &self.scaler {
            Some(s) => {
                scratch.clear();
                scratch.extend_from_slice(raw);
                s.transform_batch(scratch);
                &scratch[..]
            }
            None => raw,
        };
        self.potentiation.transform(input, n_features, out)?;
        if self.auto_normalize {
            for row in out.chunks_exact_mut(n_features) {
                let m = row.iter().fold(0.0f32, |m, v| m.max(v.abs()));
                if m > 0.0 {
                    let inv = 1.0 / m;
                    row.iter_mut().for_each(|v| *v *= inv);
                }
            }
        }
        Ok(out)
    }
}
