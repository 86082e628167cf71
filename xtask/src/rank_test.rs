//! The Mann–Whitney rank test for two small samples: is one side's
//! return larger than the other's more often than chance would make it?

/// The two-sided p-value of the Mann–Whitney U statistic of `a` against
/// `b` (ties count one half): exact, by enumerating every split of the
/// pooled values, up to 20 values in all (10 seeds a side); beyond, the
/// normal approximation with the tie correction. `None` for an empty side.
pub(crate) fn mann_whitney_p(a: &[f64], b: &[f64]) -> Option<f64> {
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
