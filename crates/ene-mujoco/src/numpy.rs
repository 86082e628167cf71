//! The reductions gymnasium's reward terms run through numpy, in numpy's
//! order, so that rewards agree to the last bit: `np.sum` adds up to eight
//! values one by one and longer arrays in eight interleaved partial sums
//! (its pairwise summation, which for the lengths here never splits
//! further); float32 arrays are summed in float32.

/// `np.sum` of `values` as numpy computes it for arrays of up to 128
/// contiguous values (longer ones are not needed here).
pub fn sum<T: Copy + std::ops::Add<Output = T> + Default>(values: &[T]) -> T {
    let n = values.len();
    if n < 8 {
        return values.iter().fold(T::default(), |s, &v| s + v);
    }
    let mut r = [T::default(); 8];
    r.copy_from_slice(&values[..8]);
    let blocks = n - n % 8;
    for chunk in values[8..blocks].chunks_exact(8) {
        for (acc, &v) in r.iter_mut().zip(chunk) {
            *acc = *acc + v;
        }
    }
    let mut total = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
    for &v in &values[blocks..] {
        total = total + v;
    }
    total
}

/// `np.sum(np.square(values))` for float32 values: squares and sum in
/// float32, as gymnasium's control cost of a float32 action.
pub fn sum_squares_f32(values: &[f32]) -> f32 {
    let mut squares = [0.0f32; 128];
    let n = values.len().min(squares.len());
    for (s, v) in squares.iter_mut().zip(values) {
        *s = v * v;
    }
    sum(&squares[..n])
}

/// `np.sum(np.square(values))` for float64 values.
pub fn sum_squares_f64(values: &[f64]) -> f64 {
    let mut squares = [0.0f64; 128];
    let n = values.len().min(squares.len());
    for (s, v) in squares.iter_mut().zip(values) {
        *s = v * v;
    }
    sum(&squares[..n])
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
        assert_eq!(sum_squares_f32(&v), expected);
    }
}
