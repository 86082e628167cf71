//! The moon's surface of an episode: eleven points joined by ten edges,
//! flat around the pad, from twelve uniform draws. Pure arithmetic, in
//! gymnasium's order, so that the edges are the same float32 values.

use crate::numpy_random::NumpyRandom;

/// Points of the surface.
pub const CHUNKS: usize = 11;
/// Draws a terrain takes.
pub const DRAWS: usize = CHUNKS + 1;
/// The world's width and height (the viewport over the scale).
pub const W: f64 = 600.0 / 30.0;
/// See [`W`].
pub const H: f64 = 400.0 / 30.0;

/// The surface of one episode.
#[derive(Debug, Clone, PartialEq)]
pub struct Terrain {
    /// The draws it was made from (before the pad was flattened).
    pub draws: [f64; DRAWS],
    /// The x of each point.
    pub x: [f64; CHUNKS],
    /// The (smoothed) y of each point.
    pub y: [f64; CHUNKS],
    /// The pad's height; it spans x from `x[4]` to `x[6]`.
    pub pad_y: f64,
}

impl Terrain {
    /// Draws a terrain as gymnasium's `reset` does.
    pub fn draw(rng: &mut NumpyRandom) -> Self {
        let draws = std::array::from_fn(|_| rng.uniform(0.0, H / 2.0));
        Self::from_draws(draws)
    }

    /// The terrain of `draws`.
    pub fn from_draws(draws: [f64; DRAWS]) -> Self {
        let pad_y = H / 4.0;
        let mut height = draws;
        let mid = CHUNKS / 2;
        height[mid - 2..=mid + 2].fill(pad_y);
        let x = std::array::from_fn(|i| W / (CHUNKS - 1) as f64 * i as f64);
        // gymnasium's `height[i - 1]` at i = 0 is Python's height[-1]: the
        // last draw, which no point owns.
        let y = std::array::from_fn(|i| {
            let before = height[(i + DRAWS - 1) % DRAWS];
            0.33 * (before + height[i] + height[i + 1])
        });
        Self { draws, x, y, pad_y }
    }

    /// The pad's left and right ends.
    pub fn pad(&self) -> (f64, f64) {
        (self.x[CHUNKS / 2 - 1], self.x[CHUNKS / 2 + 1])
    }

    /// The ten edges, as ((x1, y1), (x2, y2)).
    pub fn edges(&self) -> impl Iterator<Item = ((f64, f64), (f64, f64))> + '_ {
        (0..CHUNKS - 1).map(|i| ((self.x[i], self.y[i]), (self.x[i + 1], self.y[i + 1])))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pad_is_flat_and_at_a_quarter_height() {
        let t = Terrain::draw(&mut NumpyRandom::new(1));
        let (x1, x2) = t.pad();
        assert_eq!((x1, x2), (8.0, 12.0));
        for i in 4..=6 {
            assert!(
                (t.y[i] - 0.99 * t.pad_y).abs() < 1e-12,
                "point {i}: {}",
                t.y[i]
            );
        }
    }

    #[test]
    fn the_first_point_wraps_around_to_the_last_draw() {
        let mut draws = [1.0; DRAWS];
        draws[DRAWS - 1] = 4.0;
        let t = Terrain::from_draws(draws);
        assert_eq!(t.y[0], 0.33 * (4.0 + 1.0 + 1.0));
        assert_eq!(t.y[1], 0.33 * (1.0 + 1.0 + 1.0));
    }
}
