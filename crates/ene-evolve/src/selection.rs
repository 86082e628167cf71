//! Choosing parents.

use rand::Rng;

use crate::random;

/// The second parent of a child: with probability `bad_selection_prob` a
/// randomly drawn genome of `bad`, else one of `good` (uniformly, the last
/// included, unless `uniform_indices` is off: the reference never draws the
/// last). Returns an element of the chosen slice; both slices must be
/// non-empty.
pub fn select_second_parent(
    rng: &mut impl Rng,
    good: &[usize],
    bad: &[usize],
    bad_selection_prob: f64,
    uniform_indices: bool,
) -> usize {
    let half = if random::chance(rng, bad_selection_prob) {
        bad
    } else {
        good
    };
    half[random::pick(rng, half.len(), uniform_indices)]
}

/// Whether the first parent dominates the crossover: with probability
/// `1 − bad_selection_prob` it does, else the second parent does.
pub fn first_parent_dominates(rng: &mut impl Rng, bad_selection_prob: f64) -> bool {
    random::chance(rng, 1.0 - bad_selection_prob)
}
