//! Activation potentiation: the sum of several activations of one input.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::activation::Activation;
use crate::batch;
use crate::error::ActivationError;

/// Values per block when transforming a batch: small enough that a block of
/// input and output stays in L1/L2 while every activation passes over it.
const BLOCK_VALUES: usize = 4096;

/// A non-empty list of activations, repeats allowed, order irrelevant.
///
/// It transforms a sample element-wise into `A(x) = Σₖ actₖ(x)`, every
/// activation applied to the *original* `x` (not chained), so `A(x)` keeps
/// the sample's dimension and every PLAN weight still belongs to one input
/// feature.
///
/// ```
/// use plan_activations::{Activation, Potentiation};
///
/// let pot: Potentiation = "relu+linear".parse()?;
/// assert_eq!(pot.activations(), &[Activation::Relu, Activation::Linear]);
/// let x = [-1.0, 2.0];
/// let mut out = [0.0; 2];
/// pot.transform(&x, 2, &mut out)?;
/// assert_eq!(out, [-1.0, 4.0]);
/// # Ok::<(), plan_activations::ActivationError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(try_from = "Vec<Activation>", into = "Vec<Activation>")]
pub struct Potentiation {
    activations: Vec<Activation>,
}

impl Potentiation {
    /// A potentiation of the given activations; an error when there are none.
    pub fn new(activations: impl IntoIterator<Item = Activation>) -> Result<Self, ActivationError> {
        let activations: Vec<Activation> = activations.into_iter().collect();
        if activations.is_empty() {
            return Err(ActivationError::EmptyPotentiation);
        }
        Ok(Self { activations })
    }

    /// A potentiation of one activation.
    pub fn single(activation: Activation) -> Self {
        Self {
            activations: vec![activation],
        }
    }

    /// The identity potentiation, `["linear"]`: the plain PLAN model.
    pub fn linear() -> Self {
        Self::single(Activation::Linear)
    }

    /// The activations, in the order they were given.
    pub fn activations(&self) -> &[Activation] {
        &self.activations
    }

    /// Number of activations (repeats counted). Never 0.
    #[allow(clippy::len_without_is_empty)] // A potentiation is never empty.
    pub fn len(&self) -> usize {
        self.activations.len()
    }

    /// Appends an activation.
    pub fn push(&mut self, activation: Activation) {
        self.activations.push(activation);
    }

    /// Replaces the activation at `index`; `None` when out of range.
    pub fn replace(&mut self, index: usize, activation: Activation) -> Option<Activation> {
        let slot = self.activations.get_mut(index)?;
        Some(std::mem::replace(slot, activation))
    }

    /// Removes the activation at `index`, unless it is the last one left or
    /// `index` is out of range (then `None`): a potentiation is never empty.
    pub fn remove(&mut self, index: usize) -> Option<Activation> {
        if self.activations.len() <= 1 || index >= self.activations.len() {
            return None;
        }
        Some(self.activations.remove(index))
    }

    /// Writes `A(x)` for a row-major batch (`n_features` values per sample)
    /// into `out`, which must have the input's length.
    ///
    /// The batch is processed in cache-sized blocks of whole samples; no
    /// allocation happens here.
    pub fn transform(
        &self,
        input: &[f32],
        n_features: usize,
        out: &mut [f32],
    ) -> Result<(), ActivationError> {
        batch::check(input, n_features, out)?;
        let block = (BLOCK_VALUES / n_features).max(1) * n_features;
        for (x, o) in input.chunks(block).zip(out.chunks_mut(block)) {
            let (first, rest) = self
                .activations
                .split_first()
                .ok_or(ActivationError::EmptyPotentiation)?;
            batch::apply_unchecked::<false>(*first, x, n_features, o);
            for &act in rest {
                batch::apply_unchecked::<true>(act, x, n_features, o);
            }
        }
        Ok(())
    }
}

impl From<Activation> for Potentiation {
    fn from(activation: Activation) -> Self {
        Self::single(activation)
    }
}

impl TryFrom<Vec<Activation>> for Potentiation {
    type Error = ActivationError;

    fn try_from(activations: Vec<Activation>) -> Result<Self, Self::Error> {
        Self::new(activations)
    }
}

impl From<Potentiation> for Vec<Activation> {
    fn from(p: Potentiation) -> Self {
        p.activations
    }
}

impl Potentiation {
    /// The activations as runs of equal neighbours, in order: `(activation,
    /// count)`, so `sine, sine, tanh, sine` is `[(sine, 2), (tanh, 1),
    /// (sine, 1)]`.
    pub fn runs(&self) -> Vec<(Activation, usize)> {
        let mut runs: Vec<(Activation, usize)> = Vec::new();
        for &a in &self.activations {
            match runs.last_mut() {
                Some((last, n)) if *last == a => *n += 1,
                _ => runs.push((a, 1)),
            }
        }
        runs
    }
}

impl fmt::Display for Potentiation {
    /// Names joined by `+`, a run of one activation written once with its
    /// count, in order: `tanh+sigmoid+relu`, `sine×18`, `tanh×2+relu`.
    /// [`FromStr`] reads it back.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, (a, n)) in self.runs().into_iter().enumerate() {
            if i > 0 {
                f.write_str("+")?;
            }
            f.write_str(a.name())?;
            if n > 1 {
                write!(f, "×{n}")?;
            }
        }
        Ok(())
    }
}

impl FromStr for Potentiation {
    type Err = ActivationError;

    /// Parses names separated by `+` or `,` (`"tanh+relu"`, `"tanh, relu"`),
    /// each optionally repeated by `×N` or `*N` (`"sine×18"`, `"tanh*2+relu"`).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let mut activations = Vec::new();
        for part in s.split(['+', ',']).filter(|part| !part.trim().is_empty()) {
            let (name, count) = match part.split_once(['×', '*']) {
                Some((name, count)) => {
                    let n = count
                        .trim()
                        .parse::<usize>()
                        .ok()
                        .filter(|&n| n > 0)
                        .ok_or_else(|| ActivationError::BadRepeat {
                            part: part.trim().to_owned(),
                        })?;
                    (name, n)
                }
                None => (part, 1),
            };
            let a: Activation = name.parse()?;
            activations.extend(std::iter::repeat_n(a, count));
        }
        Self::new(activations)
    }
}
