//! Summaries of a handful of seeds: the median with a bootstrap 95 %
//! interval.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use crate::report::median;

/// Resamples of the bootstrap.
const RESAMPLES: usize = 2000;

/// A median over seeds and its percentile-bootstrap 95 % interval.
#[derive(Debug, Clone, Copy, Serialize)]
pub(crate) struct MedianCi {
    pub(crate) median: f64,
    pub(crate) lo: f64,
    pub(crate) hi: f64,
    pub(crate) n: usize,
}

impl MedianCi {
    /// The median of `values` and the 2.5 % and 97.5 % percentiles of the
    /// medians of 2000 resamples (seeded: the same values give the same
    /// interval). NaN for no values.
    pub(crate) fn of(values: &[f64]) -> Self {
        let n = values.len();
        let Some(m) = median(values.iter().copied()) else {
            return Self {
                median: f64::NAN,
                lo: f64::NAN,
                hi: f64::NAN,
                n,
            };
        };
        let mut rng = ChaCha8Rng::seed_from_u64(0x5eed);
        let mut medians: Vec<f64> = (0..RESAMPLES)
            .map(|_| {
                let resample = (0..n).map(|_| values[rng.random_range(0..n)]);
                median(resample).unwrap_or(m)
            })
            .collect();
        medians.sort_by(f64::total_cmp);
        let at =
            |q: f64| medians[((q * (RESAMPLES - 1) as f64).round() as usize).min(RESAMPLES - 1)];
        Self {
            median: m,
            lo: at(0.025),
            hi: at(0.975),
            n,
        }
    }

    /// `median [lo, hi]` with `decimals` decimals.
    pub(crate) fn show(&self, decimals: usize) -> String {
        if self.median.is_nan() {
            return "—".into();
        }
        format!(
            "{:.d$} [{:.d$}, {:.d$}]",
            self.median,
            self.lo,
            self.hi,
            d = decimals
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_interval_holds_the_median_and_lies_within_the_values() {
        let v = [3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0, 5.0, 3.0];
        let ci = MedianCi::of(&v);
        assert_eq!(ci.median, 3.5);
        assert!(ci.lo <= ci.median && ci.median <= ci.hi);
        assert!(ci.lo >= 1.0 && ci.hi <= 9.0 && ci.hi > ci.lo);
        let same = MedianCi::of(&[2.0; 5]);
        assert_eq!((same.lo, same.hi), (2.0, 2.0));
        assert!(MedianCi::of(&[]).median.is_nan());
    }
}
