//! ENE on sparse samples (TF-IDF features): the activation search. Each
//! genome's weights are the cumulative fit of its potentiation, made in
//! O(non-zeros) by plan-core's sparse PLAN, so nothing of size samples ×
//! features is built; the weights themselves are never evolved (there are
//! classes × vocabulary of them).

use ene_evolve::Genome;
use ene_fitness::GenerationRecord;
use plan_activations::Potentiation;
use plan_core::{Classes, Matrix, PlanModel, PlanParams, SparseMatrix, split_targets};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use crate::error::TrainError;
use crate::history::{Observer, StopReason, Trained};
use crate::params::{Mode, PlanOptions, TrainParams};
use crate::plan::fit_start_activations;
use crate::plan_genome::PlanGenome;
use crate::run::{self, PopulationScorer, Score};

/// Trains a PLAN model on sparse samples `x`, each sample's class index in
/// `targets` into `classes`: the cumulative fit (`Mode::Cumulative`), or
/// ENE's search of the activations (`Mode::Activations`), each genome
/// scored by its cumulative fit on the training samples (on all but the
/// validation fraction, when there is one) evaluated on the scoring
/// samples (that fraction, else the training samples). The weight modes
/// are refused: they would evolve classes × features weights.
///
/// A genome holding `sglu` (which mixes a sample's features, so sparse
/// PLAN refuses it) or whose fit overflows scores as the worst genome.
///
/// ```
/// use ene_train::{Mode, Silent, TrainParams, train_plan_sparse};
/// use plan_core::{Classes, Label, SparseMatrix};
///
/// // Word counts of six documents over "goal", "vote", "team", "law".
/// let x = SparseMatrix::from_csr(
///     6, 4, vec![0, 2, 3, 5, 7, 8, 10],
///     vec![0, 2, 0, 0, 2, 1, 3, 1, 1, 3], vec![1.0; 10],
/// )?;
/// let targets = [0, 0, 0, 1, 1, 1];
/// let classes = Classes::new(vec![Label::from("sport"), Label::from("politics")])?;
/// let params = TrainParams::plan().mode(Mode::Activations).generations(3).seed(1).build()?;
/// let trained = train_plan_sparse(&x, &targets, classes, &params, &mut Silent)?;
/// assert_eq!(trained.history.len(), 3);
/// assert_eq!(trained.model.predict_indices_sparse(&x)?, targets);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn train_plan_sparse(
    x: &SparseMatrix,
    targets: &[usize],
    classes: Classes,
    params: &TrainParams<PlanOptions>,
    observer: &mut dyn Observer,
) -> Result<Trained<PlanModel>, TrainError> {
    let mode = params.kind.mode;
    if !matches!(mode, Mode::Cumulative | Mode::Activations) {
        return Err(TrainError::InvalidParameter {
            name: "mode",
            reason: format!(
                "{} on sparse samples: ENE searches their activations only (modes cumulative \
                 and activations); the weight modes would evolve classes × features weights",
                mode.name()
            ),
        });
    }
    let start = std::time::Instant::now();
    let fit_with = |potentiation, x: &SparseMatrix, t: &[usize]| {
        PlanParams::builder()
            .potentiation(potentiation)
            .standardize(params.standardize)
            .fit_sparse(x, t, classes.clone())
    };
    if mode == Mode::Cumulative {
        let model = fit_with(params.kind.potentiation.clone(), x, targets)?;
        let scorer = SparseScorer::new((x, targets), (x, targets), &classes, params);
        let score = scorer.score_model(&model, None);
        let record = GenerationRecord {
            generation: 0,
            best_fitness: score.fitness,
            mean_fitness: score.fitness,
            accuracy: score.accuracy,
            loss: score.loss,
            potentiation_len: params.kind.potentiation.len(),
            elapsed_seconds: start.elapsed().as_secs_f64(),
        };
        observer.on_generation(&record);
        return Ok(Trained {
            model,
            history: vec![record],
            stop: StopReason::CumulativeFit,
        });
    }
    let (fit, score) = match params.validation_fraction {
        Some(v) => split_targets(targets, v, params.seed, true)?,
        None => ((0..x.rows()).collect(), (0..x.rows()).collect()),
    };
    let pick = |rows: &[usize]| rows.iter().map(|&i| targets[i]).collect::<Vec<_>>();
    let (fit_x, fit_t) = (x.select_rows(&fit)?, pick(&fit));
    let (score_x, score_t) = (x.select_rows(&score)?, pick(&score));
    let mut scorer = SparseScorer::new((&fit_x, &fit_t), (&score_x, &score_t), &classes, params);
    // Generation 0 as in the dense search: each pool activation once, then
    // random ones. Weights are refitted, never read: one column of zeros
    // stands in for them.
    let mut rng = ChaCha8Rng::seed_from_u64(params.seed);
    let population = fit_start_activations(params.population, &mut rng)
        .into_iter()
        .map(|a| {
            Ok(PlanGenome::new(
                Matrix::zeros(classes.len(), 1)?,
                &Potentiation::single(a),
            ))
        })
        .collect::<Result<Vec<_>, TrainError>>()?;
    let result = run::run(population, &score_t, params, &mut scorer, observer)?;
    let model = fit_with(result.best.potentiation(), &fit_x, &fit_t)?;
    Ok(Trained {
        model,
        history: result.history,
        stop: result.stop,
    })
}

/// Scores genomes by the cumulative fit of their potentiation on the
/// training samples, evaluated on the scoring samples.
struct SparseScorer<'a> {
    fit: (&'a SparseMatrix, &'a [usize]),
    score: (&'a SparseMatrix, &'a [usize]),
    classes: &'a Classes,
    standardize: bool,
    wals: ene_fitness::WalsWeights,
    length_penalty: f64,
}

impl<'a> SparseScorer<'a> {
    fn new(
        fit: (&'a SparseMatrix, &'a [usize]),
        score: (&'a SparseMatrix, &'a [usize]),
        classes: &'a Classes,
        params: &TrainParams<PlanOptions>,
    ) -> Self {
        Self {
            fit,
            score,
            classes,
            standardize: params.standardize,
            wals: params.wals,
            length_penalty: params.kind.length_penalty,
        }
    }

    /// The score of `model` on the scoring samples, or on `batch`.
    fn score_model(&self, model: &PlanModel, batch: Option<(&SparseMatrix, &[usize])>) -> Score {
        let (x, t) = batch.unwrap_or(self.score);
        let c = self.classes.len();
        let len = model.potentiation().len();
        let Ok(logits) = model.logits_sparse(x) else {
            return Score::from_totals(None, t.len(), self.wals, self.length_penalty, len);
        };
        // Class-major, as the loss reads them.
        let n = logits.rows();
        let mut class_major = vec![0.0f32; c * n];
        for (i, row) in logits.iter_rows().enumerate() {
            for (k, &v) in row.iter().enumerate() {
                class_major[k * n + i] = v;
            }
        }
        Score::from_logits(t, &class_major, c, self.wals, self.length_penalty, len)
    }
}

impl PopulationScorer<PlanGenome> for SparseScorer<'_> {
    fn score(
        &mut self,
        population: &[&PlanGenome],
        rows: Option<&[usize]>,
    ) -> Result<Vec<Score>, TrainError> {
        let batch = rows
            .map(|r| -> Result<_, TrainError> {
                let t: Vec<usize> = r.iter().map(|&i| self.score.1[i]).collect();
                Ok((self.score.0.select_rows(r)?, t))
            })
            .transpose()?;
        let this = &*self;
        Ok(population
            .par_iter()
            .map(|g| {
                let fitted = PlanParams::builder()
                    .potentiation(g.potentiation())
                    .standardize(this.standardize)
                    .fit_sparse(this.fit.0, this.fit.1, this.classes.clone());
                let batch = batch.as_ref().map(|(x, t)| (x, t.as_slice()));
                match fitted {
                    Ok(model) => this.score_model(&model, batch),
                    Err(_) => Score::from_totals(
                        None,
                        0,
                        this.wals,
                        this.length_penalty,
                        g.chromosomes().activations().len(),
                    ),
                }
            })
            .collect())
    }

    fn genome_len(&self, genome: &PlanGenome) -> usize {
        genome.chromosomes().activations().len()
    }
}
