//! The classic drawings of the four tasks, after gymnasium's renderers:
//! the cart and its pole on a track, the acrobot's two links and the
//! height it must reach, the pendulum's rod, and the car on its hill with
//! the goal's flag.

use ene_env::{Rgb, Scene, Shape};

const BLACK: Rgb = Rgb(0, 0, 0);

/// CartPole from `[x, ẋ, θ, θ̇]`: a 0.4 × 0.24 cart on the track, the
/// 1-long pole (gymnasium's `2 · length`) from its axle.
pub(crate) fn cartpole(state: &[f64; 4]) -> Scene {
    let (x, theta) = (state[0], state[2]);
    let mut scene = Scene::new((-2.4, 2.4), (-0.6, 1.6));
    scene.shapes.push(Shape::Segment {
        from: (-2.4, -0.12),
        to: (2.4, -0.12),
        width: 0.01,
        colour: BLACK,
    });
    scene.rectangle((x, 0.0), (0.4, 0.24), 0.0, BLACK);
    let axle = (x, 0.06);
    let tip = (axle.0 + theta.sin(), axle.1 + theta.cos());
    scene.shapes.push(Shape::Segment {
        from: axle,
        to: tip,
        width: 0.08,
        colour: Rgb(202, 152, 101),
    });
    scene.shapes.push(Shape::Circle {
        centre: axle,
        radius: 0.04,
        colour: Rgb(129, 132, 203),
    });
    scene
}

/// Acrobot from `[θ₁, θ₂, θ̇₁, θ̇₂]`: two 1-long links hanging from the
/// pivot, and the line 1 above it that the tip must pass.
pub(crate) fn acrobot(state: &[f64; 4]) -> Scene {
    let (t1, t2) = (state[0], state[1]);
    let mut scene = Scene::new((-2.2, 2.2), (-2.2, 2.2));
    scene.shapes.push(Shape::Segment {
        from: (-2.2, 1.0),
        to: (2.2, 1.0),
        width: 0.02,
        colour: BLACK,
    });
    let p1 = (t1.sin(), -t1.cos());
    let p2 = (p1.0 + (t1 + t2).sin(), p1.1 - (t1 + t2).cos());
    for (from, to) in [((0.0, 0.0), p1), (p1, p2)] {
        scene.shapes.push(Shape::Segment {
            from,
            to,
            width: 0.2,
            colour: Rgb(0, 204, 204),
        });
    }
    for centre in [(0.0, 0.0), p1] {
        scene.shapes.push(Shape::Circle {
            centre,
            radius: 0.1,
            colour: Rgb(204, 204, 0),
        });
    }
    scene
}

/// Pendulum from its angle (0 upright): the 1-long rod about its axle.
pub(crate) fn pendulum(theta: f64) -> Scene {
    let mut scene = Scene::new((-2.2, 2.2), (-2.2, 2.2));
    scene.shapes.push(Shape::Segment {
        from: (0.0, 0.0),
        to: (-theta.sin(), theta.cos()),
        width: 0.2,
        colour: Rgb(204, 77, 77),
    });
    scene.shapes.push(Shape::Circle {
        centre: (0.0, 0.0),
        radius: 0.05,
        colour: BLACK,
    });
    scene
}

/// MountainCar's hill: `0.45 sin(3x) + 0.55`.
fn height(x: f64) -> f64 {
    0.45 * (3.0 * x).sin() + 0.55
}

/// MountainCarContinuous from the car's position: the hill, the car along
/// its slope, and the flag at the goal (0.45).
pub(crate) fn mountain_car(position: f64) -> Scene {
    let (lo, hi) = (-1.2, 0.6);
    let mut scene = Scene::new((lo, hi), (0.0, 1.2));
    let n = 60;
    for i in 0..n {
        let a = lo + (hi - lo) * i as f64 / n as f64;
        let b = lo + (hi - lo) * (i + 1) as f64 / n as f64;
        scene.shapes.push(Shape::Segment {
            from: (a, height(a)),
            to: (b, height(b)),
            width: 0.01,
            colour: BLACK,
        });
    }
    let slope = (3.0 * position).cos() * 1.35;
    let angle = slope.atan();
    let (s, c) = angle.sin_cos();
    let lift = 0.05;
    let centre = (position - s * lift, height(position) + c * lift);
    scene.rectangle(centre, (0.16, 0.07), angle, BLACK);
    let goal = 0.45;
    let top = height(goal) + 0.15;
    scene.shapes.push(Shape::Segment {
        from: (goal, height(goal)),
        to: (goal, top),
        width: 0.008,
        colour: BLACK,
    });
    scene.shapes.push(Shape::Polygon {
        points: vec![(goal, top), (goal, top - 0.05), (goal + 0.08, top - 0.025)],
        colour: Rgb(204, 204, 0),
    });
    scene
}
