//! How a policy's raw outputs become a continuous action.

use serde::Serialize;

/// The map from raw policy outputs to a continuous action (discrete
/// actions are always the argmax).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub enum ActionMap {
    /// `tanh` of each output, scaled to its bounds: smooth, and every
    /// output moves its own action value (the default).
    #[default]
    Tanh,
    /// The reference's normalisation (`data_ops.normalization` in its
    /// control scripts): the outputs divided by their largest magnitude,
    /// then clipped to the bounds; all-zero outputs give a zero action
    /// where the reference would divide by zero.
    MaxAbs,
}

impl ActionMap {
    /// Maps `out` in place to an action within `[low, high]`.
    pub(crate) fn apply(self, out: &mut [f32], low: &[f32], high: &[f32]) {
        match self {
            ActionMap::Tanh => {
                for ((o, lo), hi) in out.iter_mut().zip(low).zip(high) {
                    *o = lo + (o.tanh() + 1.0) * 0.5 * (hi - lo);
                }
            }
            ActionMap::MaxAbs => {
                let max = out.iter().fold(0.0f32, |m, o| m.max(o.abs()));
                let scale = if max > 0.0 { 1.0 / max } else { 0.0 };
                for ((o, lo), hi) in out.iter_mut().zip(low).zip(high) {
                    *o = (*o * scale).clamp(*lo, *hi);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn max_abs_scales_the_largest_output_to_one() {
        let mut out = [2.0, -4.0, 1.0];
        ActionMap::MaxAbs.apply(&mut out, &[-1.0; 3], &[1.0; 3]);
        assert_eq!(out, [0.5, -1.0, 0.25]);
        let mut zeros = [0.0, 0.0];
        ActionMap::MaxAbs.apply(&mut zeros, &[-1.0; 2], &[1.0; 2]);
        assert_eq!(zeros, [0.0, 0.0]);
        let mut narrow = [3.0, 1.0];
        ActionMap::MaxAbs.apply(&mut narrow, &[-0.4; 2], &[0.4; 2]);
        assert_eq!(narrow, [0.4, 1.0f32 / 3.0]);
    }

    #[test]
    fn tanh_stays_inside_the_bounds() {
        let mut out = [100.0, -100.0, 0.0];
        ActionMap::Tanh.apply(&mut out, &[-2.0; 3], &[2.0; 3]);
        assert_eq!(out, [2.0, -2.0, 0.0]);
    }
}
