//! Training MLPs with ENE (random start, the same evolver).

use plan_activations::Activation;
use plan_core::{Classes, Dataset, Matrix, MlpModel};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use crate::error::EvolveError;
use crate::mlp_genome::MlpGenome;
use crate::train::history::{Observer, Trained};
use crate::train::params::TrainParams;
use crate::train::prepared::Prepared;
use crate::train::run::{self, PopulationScorer, Score};

/// The hidden layers of an MLP to train: units per layer and, optionally,
/// each layer's starting activation (random pool activations otherwise).
#[derive(Debug, Clone, Default)]
pub struct MlpShape {
    /// Units of each hidden layer, input side first.
    pub hidden: Vec<usize>,
    /// Starting activation of each hidden layer.
    pub activations: Option<Vec<Activation>>,
}

/// Trains an MLP of `shape` on `data` with ENE: random U(−1, 1) weights,
/// weights and activations evolved by the same evolver as PLAN. `params`'
/// mode, potentiation and start population do not apply (an MLP always
/// starts at random); everything else does.
pub fn train_mlp(
    data: &Dataset,
    shape: &MlpShape,
    params: &TrainParams,
    observer: &mut dyn Observer,
) -> Result<Trained<MlpModel>, EvolveError> {
    let prepared = Prepared::new(data, params)?;
    let mut sizes = vec![data.n_features()];
    sizes.extend(&shape.hidden);
    sizes.push(data.n_classes());
    let mut rng = ChaCha8Rng::seed_from_u64(params.seed);
    let population = (0..params.population)
        .map(|_| MlpGenome::random(&sizes, shape.activations.as_deref(), &mut rng))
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
    params: &'a TrainParams,
}

impl PopulationScorer<MlpGenome> for MlpScorer<'_> {
    fn score(
        &mut self,
        population: &[&MlpGenome],
        rows: Option<&[usize]>,
    ) -> Result<Vec<Score>, EvolveError> {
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
    params: &TrainParams,
) -> Result<Score, EvolveError> {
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
        params.length_penalty,
        g.activations().len(),
    ))
}
