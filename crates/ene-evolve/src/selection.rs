//! Choosing parents.

use rand::Rng;

use crate::random;

/// The second parent of a child: with probability `bad_selection_prob` a
/// uniformly drawn genome of `bad`, else one of `good` (every genome of the
/// half reachable, the last included). Returns an element of the chosen
/// slice; both slices must be non-empty.
pub fn select_second_parent(
    rng: &mut impl Rng,
    good: &[usize],
    bad: &[usize],
    bad_selection_prob: f64,
) -> usize {
    let half = if random::chance(rng, bad_selection_prob) {
        bad
    } else {
        good
    };
    half[random::index(rng, half.len())]
}

/// Whether the first parent dominates the crossover: with probability
/// `1 − bad_selection_prob` it does, else the second parent does.
pub fn first_parent_dominates(rng: &mut impl Rng, bad_selection_prob: f64) -> bool {
    random::chance(rng, 1.0 - bad_selection_prob)
}
