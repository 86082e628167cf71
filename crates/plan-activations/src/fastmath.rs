//! Branch-free `exp`, `tanh`, `ln`, `sin`, `cos` and `atan` for `f32` that
//! the compiler can vectorise. [`exp`] and [`ln_at_least_one`] are public
//! for the training loss of `ene-fitness`; the others serve the
//! activations of this crate.
//!
//! The standard library's `f32` functions call libm one element at a time
//! (about 15 ns per `tanh` on our machines), which would make the
//! activation loops slower than numpy. These use the classic Cephes-style
//! range reductions and minimax polynomials: a handful of multiply-adds and
//! integer bit tricks, no branches and no calls, so a loop over a slice
//! compiles to SIMD. Each is within a few ulp (or, for `sin`/`cos`, 3e−7
//! absolute) of the correctly rounded result over the range it is used on
//! (tested against `f64`); `sin` and `cos` only up to `TRIG_LIMIT`.

// The coefficients are kept as published, digits beyond f32 included.
#![allow(clippy::excessive_precision)]

const LOG2E: f32 = std::f32::consts::LOG2_E;
/// ln 2 split in a high part exact in few bits and a low correction.
const LN2_HI: f32 = 0.693_359_4;
const LN2_LO: f32 = -2.121_944_4e-4;
/// Adding 1.5·2²³ rounds an `f32` of magnitude < 2²² to the nearest integer,
/// and leaves that integer in the low mantissa bits.
const ROUND_MAGIC: f32 = 12_582_912.0;
/// Bounds that keep 2ⁿ a normal `f32`.
const EXP_MIN: f32 = -87.0;
const EXP_MAX: f32 = 88.0;
/// Below this, `exp` returns exactly 0.
const EXP_FLUSH: f32 = -80.0;

/// `e^x`, saturating at e^88 ≈ 1.7e38 above and exactly 0 below −80.
///
/// The flush to 0 is there for speed: a softmax term e^−87 divided by its
/// row sum would be a denormal, and every later operation on a denormal
/// costs a microcode assist (measured: cross-entropy on such probabilities
/// ran an order of magnitude slower). e^−80 ≈ 1.8e−35, and no caller needs
/// values that small (sigmoid, tanh, softmax of x − max).
#[inline(always)]
pub fn exp(x: f32) -> f32 {
    let flush = x < EXP_FLUSH;
    let x = x.clamp(EXP_MIN, EXP_MAX);
    let shifted = x * LOG2E + ROUND_MAGIC;
    let n = shifted - ROUND_MAGIC;
    let r = x - n * LN2_HI - n * LN2_LO;
    let r2 = r * r;
    let p = ((((1.987_569_1e-4 * r + 1.398_199_9e-3) * r + 8.333_452e-3) * r + 4.166_579_6e-2) * r
        + 1.666_666_5e-1)
        * r
        + 5.000_000_1e-1;
    let e_r = p * r2 + r + 1.0;
    // The rounded integer n sits in the low mantissa bits of `shifted`.
    let n_int = shifted.to_bits().wrapping_sub(ROUND_MAGIC.to_bits());
    let two_n = f32::from_bits(n_int.wrapping_add(127) << 23);
    if flush { 0.0 } else { e_r * two_n }
}

/// `tanh x`: an odd polynomial near 0 (where `1 − 2/(e^2x + 1)` would lose
/// digits to cancellation), the exponential form elsewhere.
#[inline(always)]
pub(crate) fn tanh(x: f32) -> f32 {
    let a = x.abs();
    let z = x * x;
    let small =
        ((((-5.704_988_7e-3 * z + 2.063_908_9e-2) * z - 5.373_971_6e-2) * z + 1.333_144_2e-1) * z
            - 3.333_328_2e-1)
            * z
            * x
            + x;
    let large = (1.0 - 2.0 / (exp(2.0 * a) + 1.0)).copysign(x);
    if a < 0.625 { small } else { large }
}

/// `1 / (1 + e^−x)`.
#[inline(always)]
pub(crate) fn sigmoid(x: f32) -> f32 {
    1.0 / (1.0 + exp(-x))
}

/// `ln x` for positive normal `x`: `x = m·2ᵉ` with `m` in [√½, √2), then
/// `ln m = 2·atanh((m − 1)/(m + 1))` as an odd polynomial. Used where the
/// argument is known to be at least 1 (a softmax row sum), so zero,
/// negative and subnormal inputs are not handled.
#[inline(always)]
pub(crate) fn ln(x: f32) -> f32 {
    let bits = x.to_bits();
    let mantissa = f32::from_bits((bits & 0x007f_ffff) | 0x3f80_0000);
    let big = mantissa > std::f32::consts::SQRT_2;
    let m = if big { mantissa * 0.5 } else { mantissa };
    let e = ((bits >> 23) as i32 - 127 + i32::from(big)) as f32;
    let s = (m - 1.0) / (m + 1.0);
    let z = s * s;
    let p = (((2.0 / 9.0 * z + 2.0 / 7.0) * z + 0.4) * z + 2.0 / 3.0) * z * s + 2.0 * s;
    e * LN2_HI + (p + e * LN2_LO)
}

/// `ln x` for `x ≥ 1`, the range of a loss's logarithms (a sum of
/// exponentials whose largest term is 1, or `1 + e^−|d|`); a smaller `x`
/// counts as 1, so the result is never below 0 and never meaningless.
#[inline(always)]
pub fn ln_at_least_one(x: f32) -> f32 {
    ln(x.max(1.0))
}

/// π/2 in three parts, the first two with 12 significant bits each, so
/// that `j·P1` and `j·P2` are exact for `|j| < 2¹²`.
const HALF_PI_1: f32 = 1.570_312_5;
const HALF_PI_2: f32 = 4.837_513e-4;
const HALF_PI_3: f32 = 7.549_79e-8;

/// The largest `|x|` the fast [`sin`] and [`cos`] reduce accurately; the
/// activations fall back to libm beyond it.
pub(crate) const TRIG_LIMIT: f32 = 4096.0;

/// `x = j·π/2 + r` with `|r| ≤ π/4`: the quadrant `j mod 4` and `r`.
#[inline(always)]
fn reduce_half_pi(x: f32) -> (u32, f32) {
    let shifted = x * std::f32::consts::FRAC_2_PI + ROUND_MAGIC;
    let j = shifted - ROUND_MAGIC;
    let quadrant = shifted.to_bits().wrapping_sub(ROUND_MAGIC.to_bits()) & 3;
    let r = ((x - j * HALF_PI_1) - j * HALF_PI_2) - j * HALF_PI_3;
    (quadrant, r)
}

/// `sin r` and `cos r` for `|r| ≤ π/4` (minimax polynomials).
#[inline(always)]
fn sin_cos_reduced(r: f32) -> (f32, f32) {
    let z = r * r;
    let s = ((-1.951_529_6e-4 * z + 8.332_161e-3) * z - 1.666_665_5e-1) * z * r + r;
    let c = ((2.443_315_7e-5 * z - 1.388_731_6e-3) * z + 4.166_664_6e-2) * z * z - 0.5 * z + 1.0;
    (s, c)
}

/// `sin x` for `|x| ≤ TRIG_LIMIT`, branch-free.
#[inline(always)]
pub(crate) fn sin(x: f32) -> f32 {
    let (q, r) = reduce_half_pi(x);
    let (s, c) = sin_cos_reduced(r);
    let v = if q & 1 == 0 { s } else { c };
    if q & 2 == 0 { v } else { -v }
}

/// `cos x` for `|x| ≤ TRIG_LIMIT`, branch-free.
#[inline(always)]
pub(crate) fn cos(x: f32) -> f32 {
    let (q, r) = reduce_half_pi(x);
    let (s, c) = sin_cos_reduced(r);
    let v = if q & 1 == 0 { c } else { s };
    if (q + 1) & 2 == 0 { v } else { -v }
}

/// `atan x` for every `x`: reduced to `|t| ≤ tan(π/8)` by `atan a = π/2 −
/// atan(1/a)` or `π/4 + atan((a − 1)/(a + 1))`, then an odd polynomial.
#[inline(always)]
pub(crate) fn atan(x: f32) -> f32 {
    use std::f32::consts::{FRAC_PI_2, FRAC_PI_4};
    let a = x.abs();
    let (base, t) = if a > 2.414_213_7 {
        (FRAC_PI_2, -1.0 / a)
    } else if a > 0.414_213_57 {
        (FRAC_PI_4, (a - 1.0) / (a + 1.0))
    } else {
        (0.0, a)
    };
    let z = t * t;
    let p =
        (((8.053_744_5e-2 * z - 1.387_768_5e-1) * z + 1.997_771_1e-1) * z - 3.333_295e-1) * z * t
            + t;
    (base + p).copysign(x)
}

/// `ln(1 + y)` for `y ≥ 0` (or NaN), as `ln` of the rounded `1 + y`: the
/// absolute error stays near one `f32` ulp of 1, which is what the
/// activations' tolerance asks; infinities and NaN pass through.
#[inline(always)]
pub(crate) fn ln_1p_nonnegative(y: f32) -> f32 {
    if y.is_finite() { ln(1.0 + y) } else { y }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ulps(a: f32, b: f64) -> f64 {
        let b32 = b as f32;
        (a as f64 - b).abs()
            / (f32::EPSILON as f64 * (b32.abs() as f64).max(f32::MIN_POSITIVE as f64))
    }

    #[test]
    fn exp_is_within_a_few_ulp() {
        let mut worst: f64 = 0.0;
        let mut x = -80.0f32;
        while x < 88.0 {
            worst = worst.max(ulps(exp(x), (x as f64).exp()));
            x += 0.0137;
        }
        assert!(worst < 4.0, "exp worst error {worst} ulp");
    }

    #[test]
    fn tanh_is_within_a_few_ulp() {
        let mut worst: f64 = 0.0;
        let mut x = -12.0f32;
        while x < 12.0 {
            // Relative to 1 for |x| large, relative to x near 0.
            let r = (x as f64).tanh();
            let err = (tanh(x) as f64 - r).abs() / (f32::EPSILON as f64 * r.abs().max(1e-30));
            worst = worst.max(err);
            x += 0.00731;
        }
        assert!(worst < 6.0, "tanh worst error {worst} ulp");
        assert_eq!(tanh(0.0), 0.0);
        assert_eq!(tanh(1e4), 1.0);
        assert_eq!(tanh(-1e4), -1.0);
    }

    #[test]
    fn trig_is_close_to_libm_within_its_range() {
        let mut x = -TRIG_LIMIT;
        while x <= TRIG_LIMIT {
            for (name, ours, want) in [
                ("sin", sin(x), f64::from(x).sin()),
                ("cos", cos(x), f64::from(x).cos()),
            ] {
                let err = (f64::from(ours) - want).abs();
                assert!(
                    err <= 3e-7,
                    "{name}({x}) = {ours}, want {want}, error {err:e}"
                );
            }
            x += 0.000_37 + x.abs() * 1e-4;
        }
    }

    #[test]
    fn atan_is_within_a_few_ulp_everywhere() {
        for &x in &[
            0.0f32,
            -0.0,
            1e-30,
            0.4142,
            0.4143,
            1.0,
            2.4142,
            2.4143,
            1e10,
            f32::MAX,
            f32::INFINITY,
        ] {
            for x in [x, -x] {
                assert!(
                    ulps(atan(x), f64::from(x).atan()) <= 3.0,
                    "atan({x}) = {}",
                    atan(x)
                );
            }
        }
        let mut x = -50.0f32;
        while x < 50.0 {
            assert!(
                ulps(atan(x), f64::from(x).atan()) <= 3.0,
                "atan({x}) = {}",
                atan(x)
            );
            x += 0.001_3;
        }
        assert!(atan(f32::NAN).is_nan());
    }

    #[test]
    fn ln_1p_of_squares_stays_within_an_ulp_of_one() {
        let mut x = 0.0f32;
        while x < 1e4 {
            let want = f64::from(x * x).ln_1p();
            let err = (f64::from(ln_1p_nonnegative(x * x)) - want).abs();
            assert!(
                err <= 2e-7 * want.max(1.0),
                "ln_1p({}) error {err:e}",
                x * x
            );
            x += 0.000_7 + x * 1e-3;
        }
        assert_eq!(ln_1p_nonnegative(f32::INFINITY), f32::INFINITY);
        assert!(ln_1p_nonnegative(f32::NAN).is_nan());
    }

    #[test]
    fn ln_is_within_a_few_ulp() {
        let mut worst: f64 = 0.0;
        let mut x = 1e-30f32;
        while x < 1e30 {
            worst = worst.max(ulps(ln(x), (x as f64).ln()));
            x *= 1.000_731;
        }
        assert!(worst < 4.0, "ln worst error {worst} ulp");
        assert_eq!(ln(1.0), 0.0);
    }

    #[test]
    fn sigmoid_saturates_without_nan() {
        assert_eq!(exp(-80.5), 0.0);
        assert_eq!(exp(f32::NEG_INFINITY), 0.0);
        assert_eq!(sigmoid(1e4), 1.0);
        assert!(sigmoid(-1e4) < 1e-30);
        assert!((sigmoid(0.0) - 0.5).abs() < 1e-7);
    }
}
