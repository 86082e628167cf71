//! The paper's 2-D data sets, generated (seeded): blobs, circles, moons and
//! two spirals, each with a little noise.

use plan_core::{Dataset, Matrix};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The generated sets, by name.
pub(crate) const SETS: [&str; 4] = ["blobs", "circles", "moons", "spirals"];

/// `n` points of the set `name`, drawn by `seed`.
pub(crate) fn make(name: &str, n: usize, seed: u64) -> Result<Dataset, String> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut noise = |s: f32| -> f32 { (rng.random::<f32>() - 0.5) * 2.0 * s };
    let (mut x, mut y) = (Vec::with_capacity(2 * n), Vec::with_capacity(n));
    for i in 0..n {
        let class = i % if name == "blobs" { 3 } else { 2 };
        let t = (i / 2) as f32 / (n / 2) as f32;
        let (a, b) = match name {
            "blobs" => {
                let centre = [(-2.0, -1.0), (2.0, -1.0), (0.0, 2.0)][class];
                (centre.0 + noise(1.2), centre.1 + noise(1.2))
            }
            "circles" => {
                let angle = t * std::f32::consts::TAU * 7.0;
                let r = if class == 0 { 1.0 } else { 0.45 } + noise(0.12);
                (r * angle.cos(), r * angle.sin())
            }
            "moons" => {
                let angle = t * std::f32::consts::PI;
                if class == 0 {
                    (angle.cos() + noise(0.15), angle.sin() + noise(0.15))
                } else {
                    (
                        1.0 - angle.cos() + noise(0.15),
                        0.5 - angle.sin() + noise(0.15),
                    )
                }
            }
            "spirals" => {
                let r = 0.3 + 2.7 * t;
                let angle = t * 3.0 * std::f32::consts::PI
                    + if class == 0 {
                        0.0
                    } else {
                        std::f32::consts::PI
                    };
                (r * angle.cos() + noise(0.12), r * angle.sin() + noise(0.12))
            }
            other => return Err(format!("unknown toy set {other}")),
        };
        x.extend([a, b]);
        y.push(class as i64);
    }
    Matrix::new(n, 2, x)
        .and_then(|m| Dataset::new(m, y))
        .and_then(|d| d.with_feature_names(vec!["x".into(), "y".into()]))
        .map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_set_has_its_shape_and_repeats_for_a_seed() {
        for set in SETS {
            let d = make(set, 100, 3).unwrap_or_else(|e| panic!("{set}: {e}"));
            assert_eq!((d.n_samples(), d.n_features()), (100, 2), "{set}");
            let classes = if set == "blobs" { 3 } else { 2 };
            assert_eq!(d.n_classes(), classes, "{set}");
            assert!(
                d.class_counts().iter().all(|&c| c >= 100 / classes - 1),
                "{set} is balanced"
            );
            assert_eq!(make(set, 100, 3).ok(), Some(d.clone()), "{set} repeats");
            assert_ne!(make(set, 100, 4).ok(), Some(d), "{set} depends on the seed");
        }
        assert!(make("squares", 10, 0).is_err());
    }
}
