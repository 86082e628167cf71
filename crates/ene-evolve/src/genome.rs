//! The `Genome` trait: what the eugenic operators see of a genome.

use plan_activations::{Activation, Potentiation};
use plan_core::Matrix;
use serde::Serialize;

use crate::error::EvolveError;

/// The activation genes of a genome, and what mutation may do to them.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub enum ActivationGenes {
    /// A PLAN potentiation: genes may be added, deleted (never the last) and
    /// changed.
    Potentiation(Vec<Activation>),
    /// One activation per MLP hidden layer: genes are only changed, so the
    /// count never changes (it may be 0, for an MLP without hidden layer).
    PerLayer(Vec<Activation>),
}

impl ActivationGenes {
    /// The genes.
    pub fn as_slice(&self) -> &[Activation] {
        match self {
            ActivationGenes::Potentiation(a) | ActivationGenes::PerLayer(a) => a,
        }
    }

    /// The genes, to change in place (their count stays the same).
    pub fn as_mut_slice(&mut self) -> &mut [Activation] {
        match self {
            ActivationGenes::Potentiation(a) | ActivationGenes::PerLayer(a) => a,
        }
    }

    /// Whether genes may be added and deleted.
    pub fn can_grow(&self) -> bool {
        matches!(self, ActivationGenes::Potentiation(_))
    }

    /// Whether one more gene fits under `cap` (`None`: no bound).
    pub fn has_room(&self, cap: Option<usize>) -> bool {
        cap.is_none_or(|cap| self.len() < cap)
    }

    /// Number of genes.
    pub fn len(&self) -> usize {
        self.as_slice().len()
    }

    /// Whether there are no genes.
    pub fn is_empty(&self) -> bool {
        self.as_slice().is_empty()
    }

    /// Appends a gene, when genes may be added (else nothing happens).
    pub(crate) fn push(&mut self, a: Activation) {
        if let ActivationGenes::Potentiation(v) = self {
            v.push(a);
        }
    }

    /// Removes gene `i`, when genes may be deleted and it is not the last.
    pub(crate) fn remove(&mut self, i: usize) {
        if let ActivationGenes::Potentiation(v) = self
            && v.len() > 1
            && i < v.len()
        {
            v.remove(i);
        }
    }
}

/// The chromosomes of a genome: its weight matrices and its activation
/// genes. The operators of this crate read and write only these, so one
/// crossover and one mutation serve every kind of genome.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Chromosomes {
    matrices: Vec<Matrix>,
    activations: ActivationGenes,
}

impl Chromosomes {
    /// Chromosomes of at least one matrix, with a non-empty potentiation
    /// when the genes are one.
    pub fn new(matrices: Vec<Matrix>, activations: ActivationGenes) -> Result<Self, EvolveError> {
        if matrices.is_empty() {
            return Err(EvolveError::InvalidParameter {
                name: "matrices",
                reason: "a genome needs at least one weight matrix".into(),
            });
        }
        if activations.can_grow() && activations.is_empty() {
            return Err(EvolveError::InvalidParameter {
                name: "activations",
                reason: "a potentiation needs at least one activation".into(),
            });
        }
        Ok(Self {
            matrices,
            activations,
        })
    }

    /// One weight matrix with a growable potentiation (a PLAN genome's
    /// shape). It cannot fail: a [`Potentiation`] is never empty.
    pub fn potentiated(matrix: Matrix, potentiation: &Potentiation) -> Self {
        Self {
            matrices: vec![matrix],
            activations: ActivationGenes::Potentiation(potentiation.activations().to_vec()),
        }
    }

    /// The weight matrices (PLAN: one, classes × features; MLP: one per
    /// layer).
    pub fn matrices(&self) -> &[Matrix] {
        &self.matrices
    }

    /// The activation genes.
    pub fn activations(&self) -> &ActivationGenes {
        &self.activations
    }

    /// Number of weights, over every matrix.
    pub fn n_weights(&self) -> usize {
        self.matrices.iter().map(|m| m.as_slice().len()).sum()
    }

    /// Every weight, matrix after matrix (each row-major): the vector that
    /// strategies over weight vectors (CMA-ES, ARS) search.
    pub fn flat_weights(&self) -> Vec<f32> {
        let mut out = Vec::with_capacity(self.n_weights());
        out.extend(self.iter_weights());
        out
    }

    /// Every weight in [`Chromosomes::flat_weights`]' order, without a copy.
    pub fn iter_weights(&self) -> impl Iterator<Item = f32> + '_ {
        self.matrices
            .iter()
            .flat_map(|m| m.as_slice().iter().copied())
    }

    /// Every weight in [`Chromosomes::flat_weights`]' order, to change in
    /// place.
    pub(crate) fn iter_weights_mut(&mut self) -> impl Iterator<Item = &mut f32> + '_ {
        self.matrices
            .iter_mut()
            .flat_map(|m| m.as_mut_slice().iter_mut())
    }

    /// Writes `flat` (in [`Chromosomes::flat_weights`]' order) into the
    /// matrices; an error unless it has [`Chromosomes::n_weights`] values.
    ///
    /// ```
    /// use ene_evolve::{ActivationGenes, Chromosomes};
    /// use plan_core::Matrix;
    /// let mut c = Chromosomes::new(
    ///     vec![Matrix::zeros(2, 2)?, Matrix::zeros(1, 2)?],
    ///     ActivationGenes::PerLayer(vec![]),
    /// )?;
    /// c.set_flat_weights(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0])?;
    /// assert_eq!(c.matrices()[1].as_slice(), &[5.0, 6.0]);
    /// assert!(c.set_flat_weights(&[1.0]).is_err());
    /// c.zero_weights();
    /// assert_eq!(c.flat_weights(), vec![0.0; 6]);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn set_flat_weights(&mut self, flat: &[f32]) -> Result<(), EvolveError> {
        if flat.len() != self.n_weights() {
            return Err(EvolveError::InvalidParameter {
                name: "weights",
                reason: format!(
                    "{} values for a genome of {} weights",
                    flat.len(),
                    self.n_weights()
                ),
            });
        }
        let mut at = 0;
        for m in &mut self.matrices {
            let dst = m.as_mut_slice();
            dst.copy_from_slice(&flat[at..at + dst.len()]);
            at += dst.len();
        }
        Ok(())
    }

    /// Sets every weight to 0: the start of the weight-vector strategies
    /// (CMA-ES, ARS), whose activations stay as they are.
    pub fn zero_weights(&mut self) {
        for m in &mut self.matrices {
            m.as_mut_slice().fill(0.0);
        }
    }

    /// The weight matrices, to change in place (shapes must stay).
    pub(crate) fn matrices_mut(&mut self) -> &mut [Matrix] {
        &mut self.matrices
    }

    /// The activation genes, to change in place.
    pub(crate) fn activations_mut(&mut self) -> &mut ActivationGenes {
        &mut self.activations
    }

    /// Why `other` cannot be crossed with `self`, if it cannot: a different
    /// number or shape of matrices, or a different kind of genes (or, for
    /// per-layer genes, a different count).
    pub fn shape_difference(&self, other: &Chromosomes) -> Option<String> {
        if self.matrices.len() != other.matrices.len() {
            return Some(format!(
                "{} vs {} matrices",
                other.matrices.len(),
                self.matrices.len()
            ));
        }
        for (i, (a, b)) in self.matrices.iter().zip(&other.matrices).enumerate() {
            if (a.rows(), a.cols()) != (b.rows(), b.cols()) {
                return Some(format!(
                    "matrix {i} is {}×{}, expected {}×{}",
                    b.rows(),
                    b.cols(),
                    a.rows(),
                    a.cols()
                ));
            }
        }
        match (&self.activations, &other.activations) {
            (ActivationGenes::Potentiation(_), ActivationGenes::Potentiation(_)) => None,
            (ActivationGenes::PerLayer(a), ActivationGenes::PerLayer(b)) if a.len() == b.len() => {
                None
            }
            _ => Some("activation genes of another kind or count".into()),
        }
    }
}

/// A genome ENE can evolve: anything that exposes [`Chromosomes`].
///
/// The operators change chromosomes only through this crate's own methods,
/// which keep their invariants (shapes, a non-empty potentiation, a fixed
/// per-layer count), so any type holding a [`Chromosomes`] can be evolved.
/// `Chromosomes` is itself a genome, for searches that need nothing more;
/// `ene-train`'s `PlanGenome` and `MlpGenome` wrap them with the model
/// they stand for.
pub trait Genome: Clone + Send + Sync {
    /// The chromosomes.
    fn chromosomes(&self) -> &Chromosomes;
    /// The chromosomes, for the operators to change.
    fn chromosomes_mut(&mut self) -> &mut Chromosomes;
}

impl Genome for Chromosomes {
    fn chromosomes(&self) -> &Chromosomes {
        self
    }

    fn chromosomes_mut(&mut self) -> &mut Chromosomes {
        self
    }
}
