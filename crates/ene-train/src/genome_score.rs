//! How a PLAN genome does on a data set, outside a trainer: the one way
//! the comparisons (xtask's compare-strategies) and the Python package
//! (`plan_fitness`) score a genome. The trainers score whole populations
//! with their own kernel for speed (`plan_scoring.rs`, `panels`); the tests
//! check that both give the same fitness.

use ene_fitness::{WalsWeights, crossentropy_from_logits};
use plan_core::{Classes, MatrixRef, gemm};

use crate::error::TrainError;
use crate::plan_genome::PlanGenome;
use crate::run::Score;

/// A genome's accuracy and mean cross-entropy on a data set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GenomeScore {
    /// Correct predictions over samples (0 when the logits overflowed).
    pub accuracy: f64,
    /// Mean cross-entropy, from the logits (`f64::MAX` when they
    /// overflowed).
    pub loss: f64,
}

impl GenomeScore {
    /// ENE's fitness: WALS of the accuracy and the loss (0 when the
    /// logits overflowed: the worst possible genome, as the trainers
    /// score it).
    pub fn fitness(&self, weights: WalsWeights) -> f64 {
        if self.loss == f64::MAX {
            return 0.0;
        }
        ene_fitness::wals(self.accuracy, self.loss, weights)
    }
}

/// The score of `genome` on samples `x` (as the genome sees them: scaled
/// already, if its training scaled) with class indices `targets` of
/// `classes`: an error when the shapes do not fit (features, sample count,
/// a target outside the classes); a genome whose logits overflow scores
/// as the worst possible, not as an error.
///
/// ```
/// use ene_fitness::WalsWeights;
/// use ene_train::{score_plan_genome, PlanGenome};
/// use plan_core::Matrix;
///
/// // Breast cancer, its 30 features standard-scaled, and the plain fit on it.
/// let raw = plan_fixtures::Fixture::BreastCancer.load()?;
/// let x = plan_core::StandardScaler::fit(raw.x())?.transform(raw.x())?;
/// let data = plan_core::Dataset::from_indices(x, raw.targets().to_vec(), raw.classes().clone())?;
/// let fit = PlanGenome::fit_start(&data, &"linear".parse()?)?;
/// let score = score_plan_genome(&fit, data.x().view(), data.targets(), data.classes())?;
/// assert!(score.accuracy > 0.9 && score.fitness(WalsWeights::default()) > 0.5);
/// // Zero weights: every class scores alike.
/// let zero = PlanGenome::new(Matrix::zeros(2, 30)?, &"linear".parse()?);
/// let score = score_plan_genome(&zero, data.x().view(), data.targets(), data.classes())?;
/// assert!((score.loss - 2f64.ln()).abs() < 1e-6);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn score_plan_genome(
    genome: &PlanGenome,
    x: MatrixRef<'_>,
    targets: &[usize],
    classes: &Classes,
) -> Result<GenomeScore, TrainError> {
    if targets.len() != x.rows() {
        return Err(TrainError::InvalidParameter {
            name: "targets",
            reason: format!("{} targets for {} samples", targets.len(), x.rows()),
        });
    }
    let model = genome.to_model(None, classes.clone())?;
    let logits = model.logits_view(x)?;
    let mut class_major = vec![0.0f32; logits.len()];
    gemm::transpose(
        &mut class_major,
        logits.as_slice(),
        logits.rows(),
        logits.cols(),
    )?;
    let totals = crossentropy_from_logits(&class_major, classes.len(), targets).ok();
    let s = Score::from_totals(totals, targets.len(), WalsWeights::default(), 0.0, 0);
    Ok(GenomeScore {
        accuracy: s.accuracy,
        loss: s.loss,
    })
}
