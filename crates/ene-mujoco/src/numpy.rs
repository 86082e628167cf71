//! The reductions gymnasium's reward terms run through numpy, in numpy's
//! order, so that rewards agree to the last bit: `np.sum` is numpy's
//! pairwise summation (fewer than 8 values one by one, up to 128 in eight
//! interleaved partial sums, longer arrays split in two halves summed the
//! same way); float32 arrays are summed in float32.

use std::ops::{Add, Mul};

/// `np.sum` of `values`, in numpy's order.
pub fn sum<T: Copy + Add<Output = T> + Default>(values: &[T]) -> T {
    pairwise(values, &|v| v)
}

/// `np.sum(np.square(values))`: each value squared in its own type (for a
/// float32 action, float32, as gymnasium's control cost), then summed in
/// numpy's order.
pub fn sum_squares<T: Copy + Add<Output = T> + Mul<Output = T> + Default>(values: &[T]) -> T {
    pairwise(values, &|v| v * v)
}

/// numpy's `pairwise_sum` of `map` of each value, without materialising
/// the mapped array.
fn pairwise<T: Copy + Add<Output = T> + Default>(values: &[T], map: &impl Fn(T) -> T) -> T {
    let n = values.len();
    if n < 8 {
        return values.iter().fold(T::default(), |s, &v| s + map(v));
    }
    if n > 128 {
        // numpy splits at half the length, rounded down to a multiple of 8.
        let half = n / 2 - (n / 2) % 8;
        return pairwise(&values[..half], map) + pairwise(&values[half..], map);
    }
    let mut r = [T::default(); 8];
    for (acc, &v) in r.iter_mut().zip(values) {
        *acc = map(v);
    }
    let blocks = n - n % 8;
    for chunk in values[8..blocks].chunks_exact(8) {
        for (acc, &v) in r.iter_mut().zip(chunk) {
            *acc = *acc + map(v);
        }
    }
    let mut total = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
    for &v in &values[blocks..] {
        total = total + map(v);
    }
    total
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_arrays_are_summed_in_order() {
        // In order, (1e8 + 1) − 1e8 loses the 1 in float32.
        assert_eq!(sum(&[1e8f32, 1.0, -1e8]), 0.0);
    }

    #[test]
    fn long_arrays_use_eight_partial_sums() {
        // 1e16 and 1.0 share the first partial sum, where the 1 is lost
        // (the spacing of doubles there is 2); in order, 1e16 − 1e16
        // would cancel first and keep it.
        let mut v = vec![0.0f64; 16];
        (v[0], v[1], v[8]) = (1e16, -1e16, 1.0);
        assert_eq!(sum(&v), 0.0);
        assert_eq!(v.iter().sum::<f64>(), 1.0);
        // A remainder past the blocks of eight is added at the end.
        let w: Vec<f64> = (1..=19).map(f64::from).collect();
        assert_eq!(sum(&w), 190.0);
    }

    #[test]
    fn squares_in_float32() {
        let v = [0.1f32, 0.2, 0.3];
        let expected = 0.1f32 * 0.1 + 0.2 * 0.2 + 0.3 * 0.3;
        assert_eq!(sum_squares(&v), expected);
    }

    #[test]
    fn arrays_past_128_values_split_in_halves_as_numpy_does() {
        // np.sum of this array under numpy 2.4.6 is -4.5648012345790235e19;
        // one pass of eight partial sums, or an in-order sum, differ.
        let v: Vec<f64> = (0..300)
            .map(|i: i32| f64::from((i * 7919) % 1000 - 500) * 10f64.powi(i % 19))
            .collect();
        assert_eq!(sum(&v), -4.5648012345790235e19);
        assert_ne!(v.iter().sum::<f64>(), -4.5648012345790235e19);
    }
}
