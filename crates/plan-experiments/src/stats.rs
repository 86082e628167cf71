//! Statistics of small samples (a handful of seeds), with one rule: a
//! statistic of no values is `None`.

use std::borrow::Borrow;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

/// The mean of `values`; `None` for none.
pub fn mean(values: &[f64]) -> Option<f64> {
    (!values.is_empty()).then(|| values.iter().sum::<f64>() / values.len() as f64)
}

/// The median of `values` (the mean of the middle two for an even count);
/// `None` for none. Takes values or references to them, from a slice or
/// any iterator.
pub fn median<T: Borrow<f64>>(values: impl IntoIterator<Item = T>) -> Option<f64> {
    let mut sorted: Vec<f64> = values.into_iter().map(|v| *v.borrow()).collect();
    sorted.sort_by(f64::total_cmp);
    let n = sorted.len();
    (n > 0).then(|| (sorted[(n - 1) / 2] + sorted[n / 2]) / 2.0)
}

/// The quantile `q` (0 to 1) of `values`, linear between order statistics
/// (numpy's default); `None` for none.
///
/// ```
/// use plan_experiments::stats::quantile;
/// assert_eq!(quantile(&[4.0, 1.0, 3.0, 2.0], 0.25), Some(1.75));
/// assert_eq!(quantile(&[], 0.5), None);
/// ```
pub fn quantile(values: &[f64], q: f64) -> Option<f64> {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let n = sorted.len();
    (n > 0).then(|| {
        let pos = q.clamp(0.0, 1.0) * (n - 1) as f64;
        let (lo, hi) = (pos.floor() as usize, pos.ceil() as usize);
        sorted[lo] + (sorted[hi] - sorted[lo]) * (pos - lo as f64)
    })
}

/// Resamples of the bootstrap.
const RESAMPLES: usize = 2000;

/// A median over seeds and its percentile-bootstrap 95 % interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MedianCi {
    /// The sample's median.
    pub median: f64,
    /// The 2.5 % percentile of the resampled medians.
    pub lo: f64,
    /// The 97.5 % percentile of the resampled medians.
    pub hi: f64,
    /// Values in the sample.
    pub n: usize,
}

impl MedianCi {
    /// The median of `values` and the 2.5 % and 97.5 % percentiles of the
    /// medians of 2000 resamples (seeded: the same values give the same
    /// interval); `None` for no values.
    pub fn of(values: &[f64]) -> Option<Self> {
        let m = median(values)?;
        let n = values.len();
        let mut rng = ChaCha8Rng::seed_from_u64(0x5eed);
        let mut resample = vec![0.0; n];
        let mut medians: Vec<f64> = (0..RESAMPLES)
            .map(|_| {
                for r in &mut resample {
                    *r = values[rng.random_range(0..n)];
                }
                median(&resample).unwrap_or(m)
            })
            .collect();
        medians.sort_by(f64::total_cmp);
        let at =
            |q: f64| medians[((q * (RESAMPLES - 1) as f64).round() as usize).min(RESAMPLES - 1)];
        Some(Self {
            median: m,
            lo: at(0.025),
            hi: at(0.975),
            n,
        })
    }

    /// `median [lo, hi]` with `decimals` decimals, or `—` for no values.
    pub fn show_of(ci: Option<&Self>, decimals: usize) -> String {
        ci.map_or_else(|| "—".into(), |c| c.show(decimals))
    }

    /// `median [lo, hi]` with `decimals` decimals.
    pub fn show(&self, decimals: usize) -> String {
        format!(
            "{:.d$} [{:.d$}, {:.d$}]",
            self.median,
            self.lo,
            self.hi,
            d = decimals
        )
    }
}

/// A sample's mean, spread and the mean's normal 95 % interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MeanCi {
    /// The mean.
    pub mean: f64,
    /// The sample standard deviation (divisor n − 1; 0 for one value).
    pub std: f64,
    /// Half the width of the mean's normal 95 % interval (1.96 standard
    /// errors).
    pub half_width: f64,
    /// Values.
    pub n: usize,
}

impl MeanCi {
    /// The mean and interval of `values`; `None` for none.
    ///
    /// ```
    /// use plan_experiments::stats::MeanCi;
    /// let m = MeanCi::of(&[1.0, 2.0, 3.0]).unwrap();
    /// assert_eq!((m.mean, m.std), (2.0, 1.0));
    /// assert!((m.half_width - 1.96 / 3f64.sqrt()).abs() < 1e-12);
    /// assert!(MeanCi::of(&[]).is_none());
    /// ```
    pub fn of(values: &[f64]) -> Option<Self> {
        let m = mean(values)?;
        let n = values.len();
        let var = values.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (n as f64 - 1.0).max(1.0);
        Some(Self {
            mean: m,
            std: var.sqrt(),
            half_width: 1.96 * (var / n as f64).sqrt(),
            n,
        })
    }
}

/// Two sides measured on the same episodes (or seeds), pair by pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Paired {
    /// The first side's mean.
    pub mean_a: f64,
    /// The second side's mean.
    pub mean_b: f64,
    /// The mean of the differences `b − a`.
    pub difference: f64,
    /// Half the width of its normal 95 % interval (1.96 standard errors;
    /// 0 for one pair).
    pub half_width: f64,
    /// Pairs.
    pub n: usize,
}

impl Paired {
    /// The paired comparison of `a` and `b`; `None` unless both hold the
    /// same number of values, at least one.
    ///
    /// ```
    /// use plan_experiments::stats::Paired;
    /// let p = Paired::of(&[1.0, 2.0, 3.0], &[2.0, 3.0, 4.0]).unwrap();
    /// assert_eq!((p.difference, p.half_width), (1.0, 0.0));
    /// assert!(Paired::of(&[1.0], &[1.0, 2.0]).is_none());
    /// ```
    pub fn of(a: &[f64], b: &[f64]) -> Option<Self> {
        if a.len() != b.len() {
            return None;
        }
        let diffs: Vec<f64> = a.iter().zip(b).map(|(x, y)| y - x).collect();
        let d = MeanCi::of(&diffs)?;
        Some(Self {
            mean_a: mean(a)?,
            mean_b: mean(b)?,
            difference: d.mean,
            half_width: d.half_width,
            n: d.n,
        })
    }
}

/// The two-sided p-value of the Mann–Whitney U statistic of `a` against
/// `b` (ties count one half): exact, by enumerating every split of the
/// pooled values, up to 20 values in all (10 seeds a side); beyond, the
/// normal approximation with the tie correction. `None` for an empty side.
pub fn mann_whitney_p(a: &[f64], b: &[f64]) -> Option<f64> {
    let (n, m) = (a.len(), b.len());
    if n == 0 || m == 0 {
        return None;
    }
    if n + m > 20 {
        return Some(normal_approximation(a, b));
    }
    let u = |x: &[f64], y: &[f64]| -> f64 {
        x.iter()
            .map(|&xi| {
                y.iter()
                    .map(|&yj| match xi.total_cmp(&yj) {
                        std::cmp::Ordering::Greater => 1.0,
                        std::cmp::Ordering::Equal => 0.5,
                        std::cmp::Ordering::Less => 0.0,
                    })
                    .sum::<f64>()
            })
            .sum()
    };
    let centre = (n * m) as f64 / 2.0;
    let observed = (u(a, b) - centre).abs();
    let pooled: Vec<f64> = a.iter().chain(b).copied().collect();
    let (mut extreme, mut total) = (0u64, 0u64);
    // Every subset of n of the pooled values as the first side.
    for mask in 0u32..(1 << (n + m)) {
        if mask.count_ones() as usize != n {
            continue;
        }
        let (mut x, mut y) = (Vec::with_capacity(n), Vec::with_capacity(m));
        for (i, &v) in pooled.iter().enumerate() {
            if mask & (1 << i) != 0 {
                x.push(v);
            } else {
                y.push(v);
            }
        }
        total += 1;
        if (u(&x, &y) - centre).abs() >= observed - 1e-9 {
            extreme += 1;
        }
    }
    Some(extreme as f64 / total as f64)
}

/// The large-sample p-value: U standardised with its tie-corrected
/// variance, two-sided against the standard normal (erfc by the
/// Abramowitz–Stegun 7.1.26 rational approximation, |error| < 1.5e−7).
fn normal_approximation(a: &[f64], b: &[f64]) -> f64 {
    let (n, m) = (a.len() as f64, b.len() as f64);
    let mut pooled: Vec<(f64, bool)> = a
        .iter()
        .map(|&v| (v, true))
        .chain(b.iter().map(|&v| (v, false)))
        .collect();
    pooled.sort_by(|x, y| x.0.total_cmp(&y.0));
    // Mid-ranks, and the tie term Σ (t³ − t).
    let (mut rank_sum_a, mut ties, mut i) = (0.0, 0.0, 0);
    while i < pooled.len() {
        let mut j = i;
        while j + 1 < pooled.len() && pooled[j + 1].0 == pooled[i].0 {
            j += 1;
        }
        let t = (j - i + 1) as f64;
        let mid = (i + j) as f64 / 2.0 + 1.0;
        rank_sum_a += mid * pooled[i..=j].iter().filter(|p| p.1).count() as f64;
        ties += t * t * t - t;
        i = j + 1;
    }
    let u = rank_sum_a - n * (n + 1.0) / 2.0;
    let total = n + m;
    let var = n * m / 12.0 * ((total + 1.0) - ties / (total * (total - 1.0)));
    if var <= 0.0 {
        return 1.0;
    }
    let z = ((u - n * m / 2.0).abs() / var.sqrt()) / std::f64::consts::SQRT_2;
    let t = 1.0 / (1.0 + 0.327_591_1 * z);
    let poly = t
        * (0.254_829_592
            + t * (-0.284_496_736
                + t * (1.421_413_741 + t * (-1.453_152_027 + t * 1.061_405_429))));
    (poly * (-z * z).exp()).min(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_statistic_of_no_values_is_none() {
        assert_eq!(mean(&[]), None);
        assert_eq!(median(Vec::<f64>::new()), None);
        assert_eq!(quantile(&[], 0.9), None);
        assert_eq!(MedianCi::of(&[]), None);
        assert_eq!(Paired::of(&[], &[]), None);
        assert_eq!(mann_whitney_p(&[], &[1.0]), None);
    }

    #[test]
    fn medians_and_quantiles_of_known_samples() {
        assert_eq!(median([3.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median([4.0, 1.0, 3.0, 2.0]), Some(2.5));
        assert_eq!(quantile(&[1.0, 2.0, 3.0, 4.0, 5.0], 0.75), Some(4.0));
        assert_eq!(mean(&[1.0, 2.0, 6.0]), Some(3.0));
    }

    #[test]
    fn the_interval_holds_the_median_and_lies_within_the_values() {
        let v = [3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0, 5.0, 3.0];
        let ci = MedianCi::of(&v).unwrap();
        assert_eq!(ci.median, 3.5);
        assert!(ci.lo <= ci.median && ci.median <= ci.hi);
        assert!(ci.lo >= 1.0 && ci.hi <= 9.0 && ci.hi > ci.lo);
        let same = MedianCi::of(&[2.0; 5]).unwrap();
        assert_eq!((same.lo, same.hi), (2.0, 2.0));
    }

    #[test]
    fn a_paired_difference_and_its_interval() {
        let a = [10.0, 20.0, 30.0, 40.0];
        let b = [11.0, 19.0, 32.0, 42.0];
        let p = Paired::of(&a, &b).unwrap();
        assert_eq!(
            (p.mean_a, p.mean_b, p.difference, p.n),
            (25.0, 26.0, 1.0, 4)
        );
        // Differences 1, −1, 2, 2: sample variance 2, standard error √(2/4).
        assert!((p.half_width - 1.96 * 0.5f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn fully_separated_samples_give_the_smallest_p() {
        // 3 against 3: 20 splits, 2 as extreme (either way): p = 0.1.
        let p = mann_whitney_p(&[4.0, 5.0, 6.0], &[1.0, 2.0, 3.0]).unwrap();
        assert!((p - 0.1).abs() < 1e-12, "{p}");
        // 5 against 5: 252 splits, 2 as extreme: p = 2/252.
        let p = mann_whitney_p(&[6.0, 7.0, 8.0, 9.0, 10.0], &[1.0, 2.0, 3.0, 4.0, 5.0]).unwrap();
        assert!((p - 2.0 / 252.0).abs() < 1e-12, "{p}");
    }

    #[test]
    fn the_normal_approximation_agrees_with_known_values() {
        // 15 against 15, fully separated: z = 4.666, p ≈ 3.1e−6.
        let a: Vec<f64> = (0..15).map(f64::from).collect();
        let b: Vec<f64> = (15..30).map(f64::from).collect();
        let p = mann_whitney_p(&a, &b).unwrap();
        assert!((p - 3.07e-6).abs() < 2e-7, "{p}");
        // Interleaved: no evidence.
        let c: Vec<f64> = (0..30).filter(|i| i % 2 == 0).map(f64::from).collect();
        let d: Vec<f64> = (0..30).filter(|i| i % 2 == 1).map(f64::from).collect();
        assert!(mann_whitney_p(&c, &d).unwrap() > 0.7);
        // All tied.
        assert_eq!(mann_whitney_p(&[1.0; 12], &[1.0; 12]), Some(1.0));
    }

    #[test]
    fn interleaved_samples_are_not_significant() {
        let p = mann_whitney_p(&[1.0, 4.0, 5.0], &[2.0, 3.0, 6.0]).unwrap();
        assert!(p > 0.5, "{p}");
        assert_eq!(mann_whitney_p(&[], &[1.0]), None);
    }
}
