//! ENE on sparse samples (TF-IDF features), in every mode: the plain fit,
//! the activation search (each genome's weights the cumulative fit of its
//! potentiation) and the weight modes (weights evolved, from random or
//! from each pool activation's fit). Fits and scores run in O(non-zeros)
//! through plan-core's sparse PLAN; nothing of size samples × features is
//! built (the genomes of the weight modes hold classes × features each).

use ene_evolve::Genome;
use plan_activations::Potentiation;
use plan_core::{
    Classes, InputTransform, Matrix, PlanModel, PlanParams, SparseMatrix, StandardScaler, gemm,
    split_targets,
};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use crate::error::TrainError;
use crate::history::{Observer, Trained};
use crate::params::{Mode, PlanOptions, TrainParams};
use crate::plan::{fit_start_activations, plain_fit_run};
use crate::plan_genome::PlanGenome;
use crate::run::{self, PopulationScorer, Score};

/// Trains a PLAN model on sparse samples `x`, each sample's class index in
/// `targets` into `classes`, in the mode of `params` as [`train_plan`]
/// does on dense data: fitted on all but the validation fraction (when
/// there is one) and scored on it (else on the training samples). The
/// scaler, when on, is fitted once on the training part and kept in the
/// model as a per-column background, never densified.
///
/// A genome holding `sglu` (which mixes a sample's features, so sparse
/// PLAN refuses it) or whose scores overflow scores as the worst genome.
///
/// [`train_plan`]: crate::train_plan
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
    let start = std::time::Instant::now();
    if mode == Mode::Cumulative {
        let model = PlanParams::builder()
            .potentiation(params.kind.potentiation.clone())
            .standardize(params.standardize)
            .fit_sparse(x, targets, classes.clone())?;
        let scorer = SparseScorer::new((x, targets), (x, targets), &classes, None, params);
        let score = scorer.score_model(&model, None);
        return Ok(plain_fit_run(
            model,
            score.accuracy,
            score.loss,
            params,
            start,
            observer,
        ));
    }
    let (fit, score) = match params.validation_fraction {
        Some(v) => split_targets(targets, v, params.seed, true)?,
        None => ((0..x.rows()).collect(), (0..x.rows()).collect()),
    };
    let pick = |rows: &[usize]| rows.iter().map(|&i| targets[i]).collect::<Vec<_>>();
    let (fit_x, fit_t) = (x.select_rows(&fit)?, pick(&fit));
    let (score_x, score_t) = (x.select_rows(&score)?, pick(&score));
    // The weight modes score each genome's own weights behind one scaler;
    // the activation search refits them, scaler and all, per genome.
    let scaler = (mode != Mode::Activations && params.standardize)
        .then(|| StandardScaler::fit_sparse(&fit_x))
        .transpose()?;
    let mut scorer = SparseScorer::new(
        (&fit_x, &fit_t),
        (&score_x, &score_t),
        &classes,
        scaler.as_ref(),
        params,
    );
    let population = first_generation(&scorer, params)?;
    let result = run::run(population, &score_t, params, &mut scorer, observer)?;
    let model = scorer.model(&result.best)?;
    Ok(Trained {
        model,
        history: result.history,
        stop: result.stop,
    })
}

/// Generation 0, as in the dense search: random genomes (`weights`), or
/// each pool activation once and then random ones, weighted by their
/// cumulative fit (`weights-fit-start`; zeros where the fit is refused)
/// or not at all (`activations`: the weights are refitted, never read, and
/// one column of zeros stands in for them).
fn first_generation(
    scorer: &SparseScorer<'_>,
    params: &TrainParams<PlanOptions>,
) -> Result<Vec<PlanGenome>, TrainError> {
    let mut rng = ChaCha8Rng::seed_from_u64(params.seed);
    let (c, f) = (scorer.classes.len(), scorer.fit.0.cols());
    let mode = params.kind.mode;
    if mode == Mode::Weights {
        return (0..params.population)
            .map(|_| PlanGenome::random(c, f, &mut rng))
            .collect();
    }
    fit_start_activations(params.population, &mut rng)
        .into_iter()
        .map(|a| {
            let potentiation = Potentiation::single(a);
            let weights = match mode {
                Mode::Activations => Matrix::zeros(c, 1)?,
                _ => match scorer.fit(&potentiation) {
                    Ok(model) => model.weights().clone(),
                    Err(_) => Matrix::zeros(c, f)?,
                },
            };
            Ok(PlanGenome::new(weights, &potentiation))
        })
        .collect()
}

/// Scores genomes on the scoring samples: by the cumulative fit of their
/// potentiation on the training samples (the activation search), or by
/// their own weights behind the shared scaler (the weight modes).
struct SparseScorer<'a> {
    fit: (&'a SparseMatrix, &'a [usize]),
    score: (&'a SparseMatrix, &'a [usize]),
    classes: &'a Classes,
    /// The weight modes' scaler (`None` for the activation search, whose
    /// fits carry their own, or with standardisation off).
    scaler: Option<&'a StandardScaler>,
    refit: bool,
    standardize: bool,
    wals: ene_fitness::WalsWeights,
    length_penalty: f64,
}

impl<'a> SparseScorer<'a> {
    fn new(
        fit: (&'a SparseMatrix, &'a [usize]),
        score: (&'a SparseMatrix, &'a [usize]),
        classes: &'a Classes,
        scaler: Option<&'a StandardScaler>,
        params: &TrainParams<PlanOptions>,
    ) -> Self {
        Self {
            fit,
            score,
            classes,
            scaler,
            refit: params.kind.mode == Mode::Activations,
            standardize: params.standardize,
            wals: params.wals,
            length_penalty: params.kind.length_penalty,
        }
    }

    /// The cumulative fit of `potentiation` on the training samples.
    fn fit(&self, potentiation: &Potentiation) -> Result<PlanModel, TrainError> {
        Ok(PlanParams::builder()
            .potentiation(potentiation.clone())
            .standardize(self.standardize)
            .fit_sparse(self.fit.0, self.fit.1, self.classes.clone())?)
    }

    /// The model a genome stands for.
    fn model(&self, genome: &PlanGenome) -> Result<PlanModel, TrainError> {
        if self.refit {
            return self.fit(&genome.potentiation());
        }
        let input = InputTransform::new(genome.potentiation(), self.scaler.cloned(), false);
        Ok(PlanModel::from_weights(
            genome.weights().clone(),
            input,
            self.classes.clone(),
        )?)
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
        let mut class_major = vec![0.0f32; logits.len()];
        if gemm::transpose(
            &mut class_major,
            logits.as_slice(),
            logits.rows(),
            logits.cols(),
        )
        .is_err()
        {
            return Score::from_totals(None, t.len(), self.wals, self.length_penalty, len);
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
                let batch = batch.as_ref().map(|(x, t)| (x, t.as_slice()));
                match this.model(g) {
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
