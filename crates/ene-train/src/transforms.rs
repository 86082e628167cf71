//! Every pool activation's transform of one data set, computed once per
//! run and shared by every genome, kept in the panel layout
//! (`panels.rs`) that the logits product reads without packing.

use plan_activations::Activation;
use plan_core::Dataset;
use rayon::prelude::*;

use crate::error::TrainError;
use crate::panels;

pub(crate) const POOL: usize = Activation::ALL.len();

/// The transforms of one data set, by pool index, computed on first use.
pub(crate) struct Transforms {
    /// The data, row-major, for `sglu` (which needs whole samples).
    x: Vec<f32>,
    /// The data, paneled, for the element-wise activations.
    x_panels: Vec<f32>,
    n_features: usize,
    /// Paneled transforms (samples × features).
    cache: Vec<Option<Vec<f32>>>,
}

impl Transforms {
    pub(crate) fn new(data: &Dataset) -> Self {
        let mut x_panels = Vec::new();
        panels::to_panels(data.x().as_slice(), data.n_features(), &mut x_panels);
        Self {
            x: data.x().as_slice().to_vec(),
            x_panels,
            n_features: data.n_features(),
            cache: vec![None; POOL],
        }
    }

    /// Computes (in parallel) the transforms of `needed` not yet known.
    pub(crate) fn ensure(&mut self, needed: &[bool; POOL]) -> Result<(), TrainError> {
        let missing: Vec<Activation> = Activation::ALL
            .into_iter()
            .filter(|a| needed[a.index()] && self.cache[a.index()].is_none())
            .collect();
        let (x, x_panels, f) = (&self.x, &self.x_panels, self.n_features);
        let computed: Vec<(Activation, Vec<f32>)> = missing
            .into_par_iter()
            .map(|a| {
                let mut out = vec![0.0f32; x_panels.len()];
                if a.is_elementwise() {
                    // Padding lanes get act(0): never read as a sample.
                    a.apply(x_panels, f, &mut out)
                } else {
                    let mut rows = vec![0.0f32; x.len()];
                    a.apply(x, f, &mut rows)
                        .map(|()| panels::to_panels(&rows, f, &mut out))
                }
                .map_err(plan_core::CoreError::from)?;
                Ok((a, out))
            })
            .collect::<Result<_, TrainError>>()?;
        for (a, t) in computed {
            self.cache[a.index()] = Some(t);
        }
        Ok(())
    }

    /// The paneled transforms by pool index (`None` where not ensured).
    pub(crate) fn table(&self) -> &[Option<Vec<f32>>] {
        &self.cache
    }

    /// The `needed` transforms (ensured) restricted to `rows`, paneled, by
    /// pool index.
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
                let mut out = vec![0.0f32; panels::len(rows.len(), f)];
                for (s, &i) in rows.iter().enumerate() {
                    for j in 0..f {
                        out[panels::index(s, j, f)] = t[panels::index(i, j, f)];
                    }
                }
                Some(out)
            })
            .collect()
    }
}
