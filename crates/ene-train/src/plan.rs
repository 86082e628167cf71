//! Training PLAN models with ENE, in every mode of the paper.

use ene_evolve::Genome;
use ene_fitness::GenerationRecord;
use plan_activations::{Activation, Potentiation};
use plan_core::{Classifier, Dataset, Matrix, PlanModel};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::class_sums::ClassSums;
use crate::error::TrainError;
use crate::history::{Observer, StopReason, Trained};
use crate::params::{Mode, PlanOptions, TrainParams};
use crate::plan_genome::PlanGenome;
use crate::plan_scoring::PlanScorer;
use crate::prepared::Prepared;
use crate::run;

/// Trains a PLAN model on `data` as `params` say, telling `observer` about
/// every generation.
///
/// The scaler (when on) is fitted on `data` and stored in the model; with a
/// validation fraction, fitness is scored on a held-out stratified part and
/// `activations`-mode weights are fitted on the rest.
///
/// ```
/// use ene_train::{train_plan, Mode, Silent, TrainParams};
/// use plan_core::Classifier;
///
/// let data = plan_fixtures::Fixture::Iris.load()?;
/// let params = TrainParams::plan().mode(Mode::Activations).generations(5).seed(1).build()?;
/// let trained = train_plan(&data, &params, &mut Silent)?;
/// assert_eq!(trained.history.len(), 5);
/// let predicted = trained.model.predict(data.x())?;
/// assert_eq!(predicted.len(), 150);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn train_plan(
    data: &Dataset,
    params: &TrainParams<PlanOptions>,
    observer: &mut dyn Observer,
) -> Result<Trained<PlanModel>, TrainError> {
    if params.kind.mode == Mode::Cumulative {
        return cumulative(data, params, observer);
    }
    let prepared = Prepared::new(data, params)?;
    let (c, f) = (data.n_classes(), data.n_features());
    let sums = ClassSums::new(&prepared.fit, params.validation_fraction.is_some());
    let refit = params.kind.mode == Mode::Activations;
    let mut scorer = PlanScorer::new(
        &prepared.score,
        sums,
        refit,
        params.wals,
        params.kind.length_penalty,
    );
    let population = match &params.kind.start {
        Some(start) => check_start(start, c, f)?,
        None => initial_population(params, &mut scorer, c, f)?,
    };
    let result = run::run(
        population,
        prepared.score.targets(),
        params,
        &mut scorer,
        observer,
    )?;
    let weights = if refit {
        let mut w = Vec::new();
        scorer.fit_weights(result.best.chromosomes().activations().as_slice(), &mut w);
        Matrix::new(c, f, w)?
    } else {
        result.best.weights().clone()
    };
    let model = prepared.plan_model(weights, result.best.potentiation())?;
    Ok(Trained {
        model,
        history: result.history,
        stop: result.stop,
    })
}

/// Generation 0 of a mode: one cumulative fit per pool activation (then
/// random pool activations up to the population size) for a fit start,
/// random genomes otherwise.
fn initial_population(
    params: &TrainParams<PlanOptions>,
    scorer: &mut PlanScorer,
    c: usize,
    f: usize,
) -> Result<Vec<PlanGenome>, TrainError> {
    let mut rng = ChaCha8Rng::seed_from_u64(params.seed);
    if !params.kind.mode.fit_start() {
        return (0..params.population)
            .map(|_| PlanGenome::random(c, f, &mut rng))
            .collect();
    }
    let activations = fit_start_activations(params.population, &mut rng);
    scorer.ensure_sums(&[true; Activation::ALL.len()])?;
    activations
        .into_iter()
        .map(|a| {
            let mut w = Vec::new();
            scorer.fit_weights(&[a], &mut w);
            Ok(PlanGenome::new(
                Matrix::new(c, f, w)?,
                &Potentiation::single(a),
            ))
        })
        .collect()
}

/// The single activations of a fit start's `population` genomes: every
/// pool activation once, in pool order, then random ones.
pub(crate) fn fit_start_activations(population: usize, rng: &mut ChaCha8Rng) -> Vec<Activation> {
    let pool = Activation::ALL.len();
    (0..population)
        .map(|i| {
            if i < pool {
                Activation::ALL[i]
            } else {
                ene_evolve::random_activation(rng)
            }
        })
        .collect()
}

fn check_start(start: &[PlanGenome], c: usize, f: usize) -> Result<Vec<PlanGenome>, TrainError> {
    for (index, g) in start.iter().enumerate() {
        let w = g.weights();
        if (w.rows(), w.cols()) != (c, f) {
            return Err(TrainError::ShapeMismatch {
                index,
                what: format!(
                    "weights are {}×{}, the data needs {c}×{f}",
                    w.rows(),
                    w.cols()
                ),
            });
        }
    }
    Ok(start.to_vec())
}

/// The plain fit, reported as one generation.
fn cumulative(
    data: &Dataset,
    params: &TrainParams<PlanOptions>,
    observer: &mut dyn Observer,
) -> Result<Trained<PlanModel>, TrainError> {
    let start = std::time::Instant::now();
    let model = PlanModel::params()
        .potentiation(params.kind.potentiation.clone())
        .standardize(params.standardize)
        .fit(data)?;
    let proba = model.predict_proba(data.x())?;
    let scored = ene_fitness::Scored::new(data.targets(), proba.as_slice(), data.n_classes())
        .map_err(|e| TrainError::InvalidParameter {
            name: "data",
            reason: e.to_string(),
        })?;
    let (accuracy, loss) = (
        ene_fitness::accuracy(&scored),
        ene_fitness::categorical_crossentropy(&scored),
    );
    Ok(plain_fit_run(
        model, accuracy, loss, params, start, observer,
    ))
}

/// The plain fit `model`, started at `start`, as a run of one generation
/// whose record (told to `observer`) has the model's `accuracy` and
/// `loss` on the training data and their WALS as its fitness.
pub(crate) fn plain_fit_run(
    model: PlanModel,
    accuracy: f64,
    loss: f64,
    params: &TrainParams<PlanOptions>,
    start: std::time::Instant,
    observer: &mut dyn Observer,
) -> Trained<PlanModel> {
    let fitness = ene_fitness::wals(accuracy, loss, params.wals);
    let record = GenerationRecord {
        generation: 0,
        best_fitness: fitness,
        mean_fitness: fitness,
        accuracy,
        loss,
        potentiation_len: params.kind.potentiation.len(),
        elapsed_seconds: start.elapsed().as_secs_f64(),
    };
    observer.on_generation(&record);
    Trained {
        model,
        history: vec![record],
        stop: StopReason::CumulativeFit,
    }
}
