//! ENE's evolver parameters from a Python dict (`evolver={...}` of the
//! estimator, the keyword arguments of `Evolver`), every key checked.

use ene_evolve::{
    BlockScale, Deviations, EvolverParams, FitnessShaping, ParentPolicy, Recombination, Strategy,
    WeightMutation,
};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::error::{PlanError, to_py};

/// The keys a dict of evolver parameters may hold.
pub(crate) const KEYS: [&str; 27] = [
    "policy",
    "strategy",
    "bad_selection_prob",
    "bad_mutation_prob",
    "fitness_bias",
    "weight_mutate_prob",
    "weight_mutate_threshold",
    "activation_mutate_prob",
    "activation_add_prob",
    "activation_delete_prob",
    "activation_change_prob",
    "activation_mutate_threshold",
    "activation_selection_add_prob",
    "activation_selection_change_prob",
    "activation_selection_threshold",
    "weight_evolve",
    "save_best_genome",
    "deviations",
    "block_scale",
    "weight_sigma",
    "weight_sigma_fixed",
    "fitness_shaping",
    "recombine_sigma",
    "mirrored_steps",
    "pairwise_selection",
    "min_step_scale",
    "max_activations",
];

/// Checked evolver parameters from `options` (`None`: the defaults).
pub(crate) fn evolver_params(options: Option<&Bound<'_, PyDict>>) -> PyResult<EvolverParams> {
    let mut b = EvolverParams::builder();
    let Some(options) = options else {
        return b.build().map_err(to_py);
    };
    let (mut sigma, mut fixed) = (None, false);
    for (key, value) in options.iter() {
        let key: String = key.extract()?;
        let f = || value.extract::<f64>();
        let on = || value.extract::<bool>();
        b = match key.as_str() {
            "policy" => b.policy(match value.extract::<String>()?.as_str() {
                "aggressive" => ParentPolicy::Aggressive,
                "explorer" => ParentPolicy::Explorer,
                other => return Err(bad(&key, other, "aggressive, explorer")),
            }),
            "strategy" => b.strategy(match value.extract::<String>()?.as_str() {
                "normal-selective" => Strategy::NormalSelective,
                "less-selective" => Strategy::LessSelective,
                "more-selective" => Strategy::MoreSelective,
                other => {
                    return Err(bad(
                        &key,
                        other,
                        "normal-selective, less-selective, more-selective",
                    ));
                }
            }),
            "deviations" => b.deviations(match value.extract::<String>()?.as_str() {
                "ours" => Deviations::OURS,
                "reference" => Deviations::REFERENCE,
                other => return Err(bad(&key, other, "ours, reference")),
            }),
            "block_scale" => b.block_scale(match value.extract::<String>()?.as_str() {
                "fitness" => BlockScale::Fitness,
                "relative-to-best" => BlockScale::RelativeToBest,
                other => return Err(bad(&key, other, "fitness, relative-to-best")),
            }),
            "fitness_shaping" => b.fitness_shaping(match value.extract::<String>()?.as_str() {
                "max-abs" => FitnessShaping::MaxAbs,
                "ranks" => FitnessShaping::Ranks,
                other => return Err(bad(&key, other, "max-abs, ranks")),
            }),
            // A step: Gaussian perturbation, adapted by the success rule
            // unless weight_sigma_fixed; None: the paper's redraws.
            "weight_sigma" => {
                sigma = Some(value.extract::<Option<f64>>()?);
                b
            }
            "weight_sigma_fixed" => {
                fixed = on()?;
                b
            }
            // Children of the good half's weighted mean, from this step;
            // None: the paper's crossover of two parents.
            "recombine_sigma" => b.recombination(match value.extract::<Option<f64>>()? {
                Some(sigma) => Recombination::Weighted { sigma },
                None => Recombination::Pairs,
            }),
            // The children of recombine_sigma in mirrored pairs.
            "mirrored_steps" => b.mirrored_steps(on()?),
            // Only the better child of a mirrored pair in the mean.
            "pairwise_selection" => b.pairwise_selection(on()?),
            // The least the adapted step may fall to, of its first size.
            "min_step_scale" => b.min_step_scale(f()?),
            // The longest a potentiation may grow; None: no bound.
            "max_activations" => b.max_activations(value.extract::<Option<usize>>()?),
            "bad_selection_prob" => b.bad_selection_prob(f()?),
            "bad_mutation_prob" => b.bad_mutation_prob(f()?),
            "fitness_bias" => b.fitness_bias(f()?),
            "weight_mutate_prob" => b.weight_mutate_prob(f()?),
            "weight_mutate_threshold" => b.weight_mutate_threshold(f()?),
            "activation_mutate_prob" => b.activation_mutate_prob(f()?),
            "activation_add_prob" => b.activation_add_prob(f()?),
            "activation_delete_prob" => b.activation_delete_prob(f()?),
            "activation_change_prob" => b.activation_change_prob(f()?),
            "activation_mutate_threshold" => b.activation_mutate_threshold(f()?),
            "activation_selection_add_prob" => b.activation_selection_add_prob(f()?),
            "activation_selection_change_prob" => b.activation_selection_change_prob(f()?),
            "activation_selection_threshold" => b.activation_selection_threshold(f()?),
            "weight_evolve" => b.weight_evolve(on()?),
            "save_best_genome" => b.save_best_genome(on()?),
            other => {
                return Err(PlanError::new_err(format!(
                    "unknown evolver parameter `{other}`; valid: {}",
                    KEYS.join(", ")
                )));
            }
        };
    }
    if let Some(sigma) = sigma {
        b = b.weight_mutation(match sigma {
            Some(sigma) => WeightMutation::Perturb {
                sigma,
                adaptive: !fixed,
            },
            None => WeightMutation::Redraw,
        });
    }
    b.build().map_err(to_py)
}

fn bad(key: &str, value: &str, valid: &str) -> PyErr {
    PlanError::new_err(format!(
        "invalid evolver parameter {key}: `{value}`; valid: {valid}"
    ))
}
