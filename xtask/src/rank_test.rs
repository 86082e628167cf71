//! The Mann–Whitney rank test for two small samples: is one side's
//! return larger than the other's more often than chance would make it?

/// The two-sided exact p-value of the Mann–Whitney U statistic of `a`
/// against `b` (ties count one half), by enumerating every split of the
/// pooled values: exact and fast for the handful of seeds a side that
/// control comparisons run (up to 20 values in all; `None` beyond, or for
/// an empty side).
pub(crate) fn mann_whitney_p(a: &[f64], b: &[f64]) -> Option<f64> {
    let (n, m) = (a.len(), b.len());
    if n == 0 || m == 0 || n + m > 20 {
        return None;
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
    fn interleaved_samples_are_not_significant() {
        let p = mann_whitney_p(&[1.0, 4.0, 5.0], &[2.0, 3.0, 6.0]).unwrap();
        assert!(p > 0.5, "{p}");
        assert_eq!(mann_whitney_p(&[], &[1.0]), None);
    }
}
