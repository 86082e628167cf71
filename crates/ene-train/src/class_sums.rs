//! Per-activation class sums of the fit data, from which any
//! potentiation's cumulative fit follows in O(k·C·F).

use plan_core::Dataset;
use rayon::prelude::*;

use crate::error::TrainError;
use crate::transforms::{POOL, Transforms};

/// Per-activation class sums `Sₖ = Yᵀ·actₖ(X)` of the fit data.
pub(crate) struct ClassSums {
    targets: Vec<usize>,
    n_classes: usize,
    n_features: usize,
    /// The fit data's own transforms, or `None` when the fit data is the
    /// scoring data (no validation split) and the scorer's are used.
    own: Option<Transforms>,
    sums: Vec<Option<Vec<f32>>>,
}

impl ClassSums {
    /// Class sums of `fit`; `separate` when `fit` is not the scoring data.
    pub(crate) fn new(fit: &Dataset, separate: bool) -> Self {
        Self {
            targets: fit.targets().to_vec(),
            n_classes: fit.n_classes(),
            n_features: fit.n_features(),
            own: separate.then(|| Transforms::new(fit)),
            sums: vec![None; POOL],
        }
    }

    /// Computes the sums of every activation of `needed` not yet known;
    /// `shared` are the scoring data's transforms.
    pub(crate) fn ensure(
        &mut self,
        needed: &[bool; POOL],
        shared: &mut Transforms,
    ) -> Result<(), TrainError> {
        let transforms = match &mut self.own {
            Some(own) => own,
            None => shared,
        };
        transforms.ensure(needed)?;
        let (c, f, targets) = (self.n_classes, self.n_features, &self.targets);
        // Each activation's sum on its own (in parallel: the fit start
        // needs all of the pool's at once).
        let table = transforms.table();
        self.sums
            .par_iter_mut()
            .zip(needed.par_iter().zip(table))
            .try_for_each(|(sum, (&need, a))| {
                if let (true, None, Some(a)) = (need, &sum, a) {
                    let mut s = vec![0.0f32; c * f];
                    crate::panels::onehot_tn_panels(&mut s, targets, a, f)?;
                    *sum = Some(s);
                }
                Ok::<(), plan_core::CoreError>(())
            })?;
        Ok(())
    }

    /// `normalise(Σₖ countₖ · Sₖ)` into `w` (classes × features).
    pub(crate) fn refit(&self, counts: &[f32; POOL], w: &mut Vec<f32>) {
        w.clear();
        w.resize(self.n_classes * self.n_features, 0.0);
        for (k, &c) in counts.iter().enumerate() {
            if let (true, Some(s)) = (c > 0.0, &self.sums[k]) {
                w.iter_mut().zip(s).for_each(|(w, s)| *w += c * s);
            }
        }
        let m = w.iter().fold(0.0f32, |m, v| m.max(v.abs()));
        if m > 0.0 {
            let inv = 1.0 / m;
            w.iter_mut().for_each(|v| *v *= inv);
        }
    }
}
