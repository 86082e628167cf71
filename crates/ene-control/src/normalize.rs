//! Running observation normalisation (optional, ALGORITHM.md §6).
//!
//! Observations of control tasks come in very different units (CartPole's
//! angle in radians beside its velocity; MountainCar's position beside a
//! speed a hundred times smaller). Normalising them to zero mean and unit
//! variance lets one weight range suit every input.
//!
//! The statistics are frozen during a generation, so every genome of the
//! generation sees the same normaliser; each rollout counts what it saw
//! into its own [`ObsStats`], and the trainer merges those in genome order
//! after the generation, which keeps a run the same on any thread count.

use serde::{Deserialize, Serialize};

use crate::error::ControlError;

/// Normalised values are clipped to `±CLIP` so that one odd observation
/// cannot saturate a policy.
const CLIP: f32 = 5.0;

/// Running mean and variance of observations (Chan et al.'s parallel
/// update, in f64).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ObsStats {
    count: f64,
    mean: Vec<f64>,
    m2: Vec<f64>,
}

impl ObsStats {
    /// No observations yet, for `dim` values per observation.
    pub fn new(dim: usize) -> Self {
        Self {
            count: 0.0,
            mean: vec![0.0; dim],
            m2: vec![0.0; dim],
        }
    }

    /// Observations counted.
    pub fn count(&self) -> f64 {
        self.count
    }

    /// Values per observation (`None` for statistics whose parts disagree,
    /// as a damaged checkpoint could hold).
    pub fn dim(&self) -> Option<usize> {
        (self.mean.len() == self.m2.len()).then_some(self.mean.len())
    }

    /// Counts one observation (Welford's update).
    pub fn push(&mut self, obs: &[f32]) {
        self.count += 1.0;
        for ((m, s), &x) in self.mean.iter_mut().zip(&mut self.m2).zip(obs) {
            let x = f64::from(x);
            let d = x - *m;
            *m += d / self.count;
            *s += d * (x - *m);
        }
    }

    /// Adds the observations counted in `other`.
    pub fn merge(&mut self, other: &ObsStats) {
        if other.count == 0.0 {
            return;
        }
        let total = self.count + other.count;
        for i in 0..self.mean.len().min(other.mean.len()) {
            let d = other.mean[i] - self.mean[i];
            self.mean[i] += d * other.count / total;
            self.m2[i] += other.m2[i] + d * d * self.count * other.count / total;
        }
        self.count = total;
    }

    /// The normaliser these statistics define.
    pub fn normalizer(&self) -> ObsNormalizer {
        let std = self
            .m2
            .iter()
            .map(|&m2| {
                let var = if self.count > 1.0 {
                    m2 / self.count
                } else {
                    1.0
                };
                // A constant input keeps its scale rather than exploding.
                if var > 1e-8 { var.sqrt() as f32 } else { 1.0 }
            })
            .collect();
        ObsNormalizer {
            mean: self.mean.iter().map(|&m| m as f32).collect(),
            std,
        }
    }
}

/// `(obs − mean) / std`, clipped to ±5: the frozen normaliser a policy is
/// scored and deployed with.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ObsNormalizer {
    mean: Vec<f32>,
    std: Vec<f32>,
}

impl ObsNormalizer {
    /// The bound normalised values are clipped to.
    pub const CLIP: f32 = CLIP;

    /// A normaliser of saved statistics: an error unless `mean` and `std`
    /// are of one length, finite, and every `std` positive.
    pub fn new(mean: Vec<f32>, std: Vec<f32>) -> Result<Self, ControlError> {
        let reason = if mean.len() != std.len() {
            Some(format!("{} means but {} deviations", mean.len(), std.len()))
        } else if !mean.iter().all(|m| m.is_finite()) {
            Some("a mean is not finite".into())
        } else if !std.iter().all(|s| s.is_finite() && *s > 0.0) {
            Some("a deviation is not finite and positive".into())
        } else {
            None
        };
        match reason {
            Some(reason) => Err(ControlError::InvalidParameter {
                name: "normalizer",
                reason,
            }),
            None => Ok(Self { mean, std }),
        }
    }

    /// Per-value means.
    pub fn mean(&self) -> &[f32] {
        &self.mean
    }

    /// Per-value standard deviations.
    pub fn std(&self) -> &[f32] {
        &self.std
    }

    /// Writes the normalised `obs` into `out` (same length).
    pub fn apply(&self, obs: &[f32], out: &mut [f32]) {
        for (((o, &x), &m), &s) in out.iter_mut().zip(obs).zip(&self.mean).zip(&self.std) {
            *o = ((x - m) / s).clamp(-CLIP, CLIP);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn merged_statistics_equal_those_of_all_observations() {
        let data: Vec<[f32; 2]> = (0..40).map(|i| [i as f32, (i * i % 7) as f32]).collect();
        let mut all = ObsStats::new(2);
        data.iter().for_each(|x| all.push(x));
        let (mut a, mut b) = (ObsStats::new(2), ObsStats::new(2));
        data[..13].iter().for_each(|x| a.push(x));
        data[13..].iter().for_each(|x| b.push(x));
        a.merge(&b);
        assert_eq!(a.count(), 40.0);
        for i in 0..2 {
            assert!((a.mean[i] - all.mean[i]).abs() < 1e-12);
            assert!((a.m2[i] - all.m2[i]).abs() < 1e-9);
        }
        // 0..40: mean 19.5, population variance (40² − 1) / 12.
        let n = all.normalizer();
        assert!((n.mean()[0] - 19.5).abs() < 1e-6);
        assert!((n.std()[0] - (1599.0f32 / 12.0).sqrt()).abs() < 1e-4);
    }

    #[test]
    fn normalised_values_are_centred_scaled_and_clipped() {
        let mut s = ObsStats::new(2);
        for x in [[1.0, 5.0], [3.0, 5.0]] {
            s.push(&x);
        }
        let n = s.normalizer();
        let mut out = [0.0; 2];
        n.apply(&[3.0, 5.0], &mut out);
        // Mean 2, std 1; the constant column keeps std 1.
        assert_eq!(out, [1.0, 0.0]);
        n.apply(&[100.0, -100.0], &mut out);
        assert_eq!(out, [5.0, -5.0]);
        // No observations: the identity.
        ObsStats::new(2).normalizer().apply(&[0.5, -2.0], &mut out);
        assert_eq!(out, [0.5, -2.0]);
    }
}
