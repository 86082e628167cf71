//! Training MLPs with ENE (random start, the same evolver).

use plan_core::{Classes, Dataset, Matrix, MlpModel};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use crate::error::TrainError;
use crate::history::{Observer, Trained};
use crate::mlp_genome::MlpGenome;
use crate::params::{MlpOptions, TrainParams};
use crate::prepared::Prepared;
use crate::run::{self, PopulationScorer, Score};

/// Trains an MLP of `params`' hidden layers on `data` with ENE: random
/// U(−1, 1) weights, weights and activations evolved by the same evolver
/// as PLAN, scored by the same fitness.
///
/// ```
/// use ene_train::{train_mlp, Silent, TrainParams};
/// use plan_activations::Activation;
/// use plan_core::Classifier;
///
/// let data = plan_fixtures::Fixture::Iris.load()?;
/// let params = TrainParams::mlp()
///     .hidden(vec![8])
///     .hidden_activations(vec![Activation::Tanh])
///     .generations(20)
///     .build()?;
/// let trained = train_mlp(&data, &params, &mut Silent)?;
/// assert_eq!(trained.model.layers().len(), 2);
/// assert_eq!(trained.model.predict(data.x())?.len(), 150);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn train_mlp(
    data: &Dataset,
    params: &TrainParams<MlpOptions>,
    observer: &mut dyn Observer,
) -> Result<Trained<MlpModel>, TrainError> {
    let prepared = Prepared::new(data, params)?;
    let mut sizes = vec![data.n_features()];
    sizes.extend(&params.kind.hidden);
    sizes.push(data.n_classes());
    let mut rng = ChaCha8Rng::seed_from_u64(params.seed);
    let population = (0..params.population)
        .map(|_| MlpGenome::random(&sizes, params.kind.activations.as_deref(), &mut rng))
        .collect::<Result<Vec<_>, _>>()?;
    let mut scorer = MlpScorer {
        data: &prepared.score,
        params,
    };
    let result = run::run(
        population,
        prepared.score.targets(),
        params,
        &mut scorer,
        observer,
    )?;
    let model = result
        .best
        .to_model(prepared.scaler, data.classes().clone())?;
    Ok(Trained {
        model,
        history: result.history,
        stop: result.stop,
    })
}

struct MlpScorer<'a> {
    data: &'a Dataset,
    params: &'a TrainParams<MlpOptions>,
}

impl PopulationScorer<MlpGenome> for MlpScorer<'_> {
    fn score(
        &mut self,
        population: &[&MlpGenome],
        rows: Option<&[usize]>,
    ) -> Result<Vec<Score>, TrainError> {
        let (x, targets) = match rows {
            Some(r) => {
                let batch = self.data.subset(r)?;
                (batch.x().clone(), batch.targets().to_vec())
            }
            None => (self.data.x().clone(), self.data.targets().to_vec()),
        };
        let classes = self.data.classes();
        population
            .par_iter()
            .map(|g| score_mlp(g, &x, &targets, classes, self.params))
            .collect()
    }

    fn genome_len(&self, genome: &MlpGenome) -> usize {
        genome.activations().len()
    }
}

fn score_mlp(
    g: &MlpGenome,
    x: &Matrix,
    targets: &[usize],
    classes: &Classes,
    params: &TrainParams<MlpOptions>,
) -> Result<Score, TrainError> {
    let logits = g.to_model(None, classes.clone())?.logits(x)?;
    // The loss takes class-major logits.
    let by_class: Vec<f32> = (0..classes.len())
        .flat_map(|c| logits.iter_rows().map(move |row| row[c]))
        .collect();
    Ok(Score::from_logits(
        targets,
        &by_class,
        classes.len(),
        params.wals,
        0.0,
        g.activations().len(),
    ))
}
