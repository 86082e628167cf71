//! The pool of 25 activations, each named by the reference's string.

use std::f32::consts::{FRAC_2_SQRT_PI, SQRT_2};
use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::error::ActivationError;
use crate::fastmath;

/// One activation of the pool.
///
/// Names (`Display`, `FromStr`, serde) are the reference implementation's
/// strings, so they read the same in model files and user code. Every
/// activation but [`Activation::Sglu`] is element-wise; `sglu` needs the
/// whole sample (its softmax runs over the sample's features).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Activation {
    /// `x`
    Linear,
    /// `1/(1+e^−x)`
    Sigmoid,
    /// `max(0, x)`
    Relu,
    /// `tanh x`
    Tanh,
    /// `(sin x + 1)/2`
    SinPlus,
    /// `(x mod 2π)/2π`, floored modulo, in [0, 1)
    ModCircular,
    /// `(tanh x + 1)/2`
    TanhCircular,
    /// `x` for x > 0, else `0.01x`
    LeakyRelu,
    /// `0.5x(1 + tanh(√(2/π)(x + 0.044715x³)))`
    Gelu,
    /// `sin x + cos x`
    Sinakt,
    /// `x²`
    PSquared,
    /// `softmax(x)·x`, softmax over the features of one sample
    Sglu,
    /// `max(0.01x, x) + min(0.01x, 0.1x)`
    Dlrelu,
    /// `cos x` (the reference's name; it is not arccos)
    Acos,
    /// `x/√(|x|+1)`
    Isra,
    /// `sin x · cos 2x · sin 3x`
    Waveakt,
    /// `atan x`
    Arctan,
    /// `(√(x²+1) − 1)/2 + x`
    BentIdentity,
    /// `x/(1+|x|)`
    Softsign,
    /// `0.5x` for x ≤ 0, else `1.5x`
    Pwl,
    /// `sin x`
    Sine,
    /// `tanh² x`
    TanhSquare,
    /// `sin² x`
    SineSquare,
    /// `ln(x²+1)`
    Logarithmic,
    /// `sin(x+1)`
    SineOffset,
}

/// Something done with one activation's formula: applied to a slice, to a
/// scalar, and so on. [`Activation::dispatch`] holds the only `match` over
/// the formulas, so each use is monomorphised into its own tight loop.
pub(crate) trait Kernel {
    type Output;
    /// Run with an element-wise formula.
    fn elementwise<F: Fn(f32) -> f32>(self, f: F) -> Self::Output;
    /// Run with an element-wise formula that has a fast, vectorisable form
    /// for `|x| ≤ limit` and an exact (libm) one for the rest, NaN
    /// included. The default applies the choice per element.
    #[inline(always)]
    fn ranged<F: Fn(f32) -> f32, G: Fn(f32) -> f32>(
        self,
        fast: F,
        exact: G,
        limit: f32,
    ) -> Self::Output
    where
        Self: Sized,
    {
        self.elementwise(|x| if x.abs() <= limit { fast(x) } else { exact(x) })
    }
    /// Run with `sglu`, which needs whole samples.
    fn sglu(self) -> Self::Output;
}

impl Activation {
    /// Every activation of the pool, in the reference's order. This is the
    /// evolution pool: the reference's `spiral` and `circular` mix features
    /// and are excluded from it, and are not implemented here.
    pub const ALL: [Activation; 25] = [
        Activation::Linear,
        Activation::Sigmoid,
        Activation::Relu,
        Activation::Tanh,
        Activation::SinPlus,
        Activation::ModCircular,
        Activation::TanhCircular,
        Activation::LeakyRelu,
        Activation::Gelu,
        Activation::Sinakt,
        Activation::PSquared,
        Activation::Sglu,
        Activation::Dlrelu,
        Activation::Acos,
        Activation::Isra,
        Activation::Waveakt,
        Activation::Arctan,
        Activation::BentIdentity,
        Activation::Softsign,
        Activation::Pwl,
        Activation::Sine,
        Activation::TanhSquare,
        Activation::SineSquare,
        Activation::Logarithmic,
        Activation::SineOffset,
    ];

    /// The reference's name for this activation.
    pub const fn name(self) -> &'static str {
        match self {
            Activation::Linear => "linear",
            Activation::Sigmoid => "sigmoid",
            Activation::Relu => "relu",
            Activation::Tanh => "tanh",
            Activation::SinPlus => "sin_plus",
            Activation::ModCircular => "mod_circular",
            Activation::TanhCircular => "tanh_circular",
            Activation::LeakyRelu => "leaky_relu",
            Activation::Gelu => "gelu",
            Activation::Sinakt => "sinakt",
            Activation::PSquared => "p_squared",
            Activation::Sglu => "sglu",
            Activation::Dlrelu => "dlrelu",
            Activation::Acos => "acos",
            Activation::Isra => "isra",
            Activation::Waveakt => "waveakt",
            Activation::Arctan => "arctan",
            Activation::BentIdentity => "bent_identity",
            Activation::Softsign => "softsign",
            Activation::Pwl => "pwl",
            Activation::Sine => "sine",
            Activation::TanhSquare => "tanh_square",
            Activation::SineSquare => "sine_square",
            Activation::Logarithmic => "logarithmic",
            Activation::SineOffset => "sine_offset",
        }
    }

    /// The activation's position in [`Activation::ALL`] (0..25), for tables
    /// indexed by activation.
    ///
    /// ```
    /// use plan_activations::Activation;
    /// assert!(Activation::ALL.iter().enumerate().all(|(i, a)| a.index() == i));
    /// ```
    pub const fn index(self) -> usize {
        // Variants are declared in the order of `ALL`.
        self as usize
    }

    /// Whether the activation treats every element on its own (all but
    /// `sglu`).
    pub const fn is_elementwise(self) -> bool {
        !matches!(self, Activation::Sglu)
    }

    /// The activation of one value, or `None` for `sglu`, which needs the
    /// whole sample (use [`Activation::apply`]).
    ///
    /// ```
    /// use plan_activations::Activation;
    /// assert_eq!(Activation::Relu.scalar(-2.0), Some(0.0));
    /// assert_eq!(Activation::Sglu.scalar(1.0), None);
    /// ```
    pub fn scalar(self, x: f32) -> Option<f32> {
        struct Scalar(f32);
        impl Kernel for Scalar {
            type Output = Option<f32>;
            fn elementwise<F: Fn(f32) -> f32>(self, f: F) -> Option<f32> {
                Some(f(self.0))
            }
            fn sglu(self) -> Option<f32> {
                None
            }
        }
        self.dispatch(Scalar(x))
    }

    /// Writes the activation of a row-major batch (`n_features` values per
    /// sample) into `out`, which must have the input's length.
    pub fn apply(
        self,
        input: &[f32],
        n_features: usize,
        out: &mut [f32],
    ) -> Result<(), ActivationError> {
        crate::batch::apply_checked::<false>(self, input, n_features, out)
    }

    /// Adds the activation of a row-major batch to `out` (same shapes as
    /// [`Activation::apply`]).
    pub fn apply_add(
        self,
        input: &[f32],
        n_features: usize,
        out: &mut [f32],
    ) -> Result<(), ActivationError> {
        crate::batch::apply_checked::<true>(self, input, n_features, out)
    }

    /// Runs `kernel` with this activation's formula. Inlined, so that the
    /// formula is compiled for the SIMD level of the caller.
    #[inline(always)]
    pub(crate) fn dispatch<K: Kernel>(self, kernel: K) -> K::Output {
        // √(2/π), the GELU constant.
        const GELU_C: f32 = FRAC_2_SQRT_PI / SQRT_2;
        const TRIG: f32 = fastmath::TRIG_LIMIT;
        match self {
            Activation::Linear => kernel.elementwise(|x| x),
            Activation::Sigmoid => kernel.elementwise(fastmath::sigmoid),
            Activation::Relu => kernel.elementwise(|x| x.max(0.0)),
            Activation::Tanh => kernel.elementwise(fastmath::tanh),
            Activation::SinPlus => kernel.ranged(
                |x| (fastmath::sin(x) + 1.0) * 0.5,
                |x| (x.sin() + 1.0) * 0.5,
                TRIG,
            ),
            Activation::ModCircular => kernel.elementwise(mod_circular),
            Activation::TanhCircular => kernel.elementwise(|x| (fastmath::tanh(x) + 1.0) * 0.5),
            Activation::LeakyRelu => kernel.elementwise(|x| if x > 0.0 { x } else { 0.01 * x }),
            Activation::Gelu => kernel.elementwise(|x| {
                0.5 * x * (1.0 + fastmath::tanh(GELU_C * (x + 0.044_715 * x * x * x)))
            }),
            Activation::Sinakt => kernel.ranged(
                |x| fastmath::sin(x) + fastmath::cos(x),
                |x| x.sin() + x.cos(),
                TRIG,
            ),
            Activation::PSquared => kernel.elementwise(|x| x * x),
            Activation::Sglu => kernel.sglu(),
            Activation::Dlrelu => {
                kernel.elementwise(|x| (0.01 * x).max(x) + (0.01 * x).min(0.1 * x))
            }
            Activation::Acos => kernel.ranged(fastmath::cos, f32::cos, TRIG),
            Activation::Isra => kernel.elementwise(|x| x / (x.abs() + 1.0).sqrt()),
            Activation::Waveakt => kernel.ranged(
                waveakt,
                |x| x.sin() * (2.0 * x).cos() * (3.0 * x).sin(),
                TRIG,
            ),
            Activation::Arctan => kernel.elementwise(fastmath::atan),
            Activation::BentIdentity => {
                kernel.elementwise(|x| ((x * x + 1.0).sqrt() - 1.0) * 0.5 + x)
            }
            Activation::Softsign => kernel.elementwise(|x| x / (1.0 + x.abs())),
            Activation::Pwl => kernel.elementwise(|x| if x <= 0.0 { 0.5 * x } else { 1.5 * x }),
            Activation::Sine => kernel.ranged(fastmath::sin, f32::sin, TRIG),
            Activation::TanhSquare => kernel.elementwise(|x| {
                let t = fastmath::tanh(x);
                t * t
            }),
            Activation::SineSquare => kernel.ranged(
                |x| {
                    let s = fastmath::sin(x);
                    s * s
                },
                |x| {
                    let s = x.sin();
                    s * s
                },
                TRIG,
            ),
            Activation::Logarithmic => kernel.elementwise(|x| fastmath::ln_1p_nonnegative(x * x)),
            Activation::SineOffset => {
                kernel.ranged(|x| fastmath::sin(x + 1.0), |x| (x + 1.0).sin(), TRIG - 1.0)
            }
        }
    }
}

/// `sin x · cos 2x · sin 3x` for `|x| ≤ TRIG_LIMIT`, from one sine: with
/// `s = sin x`, `cos 2x = 1 − 2s²` and `sin 3x = s·(3 − 4s²)`. Three sines
/// made the loop too large to inline and vectorise.
#[inline(always)]
fn waveakt(x: f32) -> f32 {
    let s = fastmath::sin(x);
    let z = s * s;
    z * (1.0 - 2.0 * z) * (3.0 - 4.0 * z)
}

/// `(x mod 2π)/2π` with a floored modulo, computed in `f64`: in `f32` the
/// error of 2π itself grows with the number of periods in `x`.
fn mod_circular(x: f32) -> f32 {
    const TAU: f64 = std::f64::consts::TAU;
    let x = f64::from(x);
    let r = ((x - TAU * (x / TAU).floor()) / TAU) as f32;
    // Rounding to f32 can reach 1.0 for tiny negative x; keep [0, 1).
    r.min(1.0 - f32::EPSILON / 2.0)
}

/// The comma-separated list of valid names, for error messages.
pub(crate) fn valid_names() -> String {
    Activation::ALL.map(Activation::name).join(", ")
}

impl fmt::Display for Activation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Activation {
    type Err = ActivationError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let trimmed = s.trim();
        Activation::ALL
            .into_iter()
            .find(|a| a.name() == trimmed)
            .ok_or_else(|| ActivationError::UnknownName {
                name: s.to_owned(),
                valid: valid_names(),
            })
    }
}

impl Serialize for Activation {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.name())
    }
}

impl<'de> Deserialize<'de> for Activation {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let name = String::deserialize(deserializer)?;
        name.parse().map_err(serde::de::Error::custom)
    }
}
