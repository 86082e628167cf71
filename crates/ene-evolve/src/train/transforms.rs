//! Every pool activation's transform of one data set, computed once per
//! run and shared by every genome.

use plan_activations::Activation;
use plan_core::Dataset;
use rayon::prelude::*;

use crate::error::EvolveError;

pub(crate) const POOL: usize = Activation::ALL.len();

/// The transforms of one data set, by pool index, computed on first use.
pub(crate) struct Transforms {
    /// The data, row-major, as the activations take it.
    x: Vec<f32>,
    n_features: usize,
    /// Row-major transforms (samples × features).
    cache: Vec<Option<Vec<f32>>>,
}

impl Transforms {
    pub(crate) fn new(data: &Dataset) -> Self {
        Self {
            x: data.x().as_slice().to_vec(),
            n_features: data.n_features(),
            cache: vec![None; POOL],
        }
    }

    /// Computes (in parallel) the transforms of `needed` not yet known.
    pub(crate) fn ensure(&mut self, needed: &[bool; POOL]) -> Result<(), EvolveError> {
        let missing: Vec<Activation> = Activation::ALL
            .into_iter()
            .filter(|a| needed[a.index()] && self.cache[a.index()].is_none())
            .collect();
        let (x, f) = (&self.x, self.n_features);
        let computed: Vec<(Activation, Vec<f32>)> = missing
            .into_par_iter()
            .map(|a| {
                let mut out = vec![0.0f32; x.len()];
                a.apply(x, f, &mut out)
                    .map_err(plan_core::CoreError::from)?;
                Ok((a, out))
            })
            .collect::<Result<_, EvolveError>>()?;
        for (a, t) in computed {
            self.cache[a.index()] = Some(t);
        }
        Ok(())
    }

    /// The transforms by pool index (`None` where not ensured).
    pub(crate) fn table(&self) -> &[Option<Vec<f32>>] {
        &self.cache
    }

    /// The `needed` transforms (ensured) restricted to `rows`, by pool index.
    pub(crate) fn select_rows(
        &self,
        rows: &[usize],
        needed: &[bool; POOL],
    ) -> Vec<Option<Vec<f32>>> {
        let f = self.n_features;
        self.cache
            .iter()
            .zip(needed)
            .map(|(t, &need)| {
                let t = t.as_deref().filter(|_| need)?;
                Some(
                    rows.iter()
                        .flat_map(|&i| &t[i * f..(i + 1) * f])
                        .copied()
                        .collect(),
                )
            })
            .collect()
    }
}
