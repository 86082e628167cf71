//! A MuJoCo task as a projection of its geoms onto two world axes: a side
//! view (x, z) for the walkers, a top view (x, y) for Pusher. Capsules and
//! cylinders become round-ended segments, spheres and ellipsoids circles,
//! boxes the outline of their projected corners, in the model's colours;
//! the ground plane of a side view is a band with a mark every half
//! metre, so that motion shows when the view follows the body.

use ene_env::{Rgb, Scene, Shape};
use mujoco_rs::wrappers::mj_model::MjtGeomBase;

use crate::sim::Sim;

/// The two world axes a picture shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum View {
    /// x across, z up, seen along +y (the walkers' plane).
    Side,
    /// x across, y up, seen from above.
    Top,
}

impl View {
    /// A world point's picture coordinates and its depth (drawn far
    /// first).
    fn project(self, p: [f64; 3]) -> ((f64, f64), f64) {
        match self {
            View::Side => ((p[0], p[2]), p[1]),
            View::Top => ((p[0], p[1]), -p[2]),
        }
    }
}

/// A side view `width` metres wide that follows the torso (the first
/// position), heights `y`.
pub(crate) fn side_view(sim: &Sim, width: f64, y: (f64, f64)) -> Scene {
    let x = sim.data.qpos()[0];
    scene(sim, View::Side, (x - width / 2.0, x + width / 2.0), y)
}

/// The scene of `sim`'s geoms in `view`, over the region `x` × `y`.
pub(crate) fn scene(sim: &Sim, view: View, x: (f64, f64), y: (f64, f64)) -> Scene {
    let model = sim.model();
    let data = &sim.data;
    let mut scene = Scene::new(x, y);
    scene.background = Rgb(235, 240, 250);
    let mut shapes: Vec<(f64, Shape)> = Vec::new();
    let (types, sizes, rgba) = (model.geom_type(), model.geom_size(), model.geom_rgba());
    for (i, (pos, mat)) in data.geom_xpos().iter().zip(data.geom_xmat()).enumerate() {
        let [r, g, b, a] = rgba[i];
        if a <= 0.0 {
            continue;
        }
        let colour = Rgb((r * 255.0) as u8, (g * 255.0) as u8, (b * 255.0) as u8);
        let size = sizes[i];
        // The geom's local axes in world coordinates (the columns of its
        // row-major orientation).
        let axis = |k: usize| [mat[k], mat[3 + k], mat[6 + k]];
        let along = |k: usize, t: f64| {
            let a = axis(k);
            [pos[0] + a[0] * t, pos[1] + a[1] * t, pos[2] + a[2] * t]
        };
        let (centre, depth) = view.project(*pos);
        let shape = match types[i] {
            MjtGeomBase::mjGEOM_PLANE => {
                if view == View::Side {
                    ground(&mut scene, pos[2]);
                }
                continue;
            }
            MjtGeomBase::mjGEOM_SPHERE | MjtGeomBase::mjGEOM_ELLIPSOID => Shape::Circle {
                centre,
                radius: size[0].max(size[1]).max(size[2]),
                colour,
            },
            MjtGeomBase::mjGEOM_CAPSULE | MjtGeomBase::mjGEOM_CYLINDER => Shape::Segment {
                from: view.project(along(2, -size[1])).0,
                to: view.project(along(2, size[1])).0,
                width: 2.0 * size[0],
                colour,
            },
            MjtGeomBase::mjGEOM_BOX => {
                let mut corners = Vec::with_capacity(8);
                for sx in [-1.0, 1.0] {
                    for sy in [-1.0, 1.0] {
                        for sz in [-1.0, 1.0] {
                            let (a, b, c) = (axis(0), axis(1), axis(2));
                            let p = std::array::from_fn(|d| {
                                pos[d]
                                    + a[d] * sx * size[0]
                                    + b[d] * sy * size[1]
                                    + c[d] * sz * size[2]
                            });
                            corners.push(view.project(p).0);
                        }
                    }
                }
                Shape::Polygon {
                    points: hull(corners),
                    colour,
                }
            }
            _ => continue,
        };
        shapes.push((depth, shape));
    }
    // Far first; the sort is stable, so equal depths keep the model's order.
    shapes.sort_by(|a, b| b.0.total_cmp(&a.0));
    scene.shapes.extend(shapes.into_iter().map(|(_, s)| s));
    scene
}

/// The ground of a side view at height `z`: a band below it across the
/// scene, with a mark every half metre.
fn ground(scene: &mut Scene, z: f64) {
    let (x0, x1) = scene.x;
    let depth = (scene.y.1 - scene.y.0) * 0.5;
    scene.shapes.push(Shape::Polygon {
        points: vec![(x0, z), (x1, z), (x1, z - depth), (x0, z - depth)],
        colour: Rgb(150, 140, 120),
    });
    let mut m = (x0 / 0.5).floor() * 0.5;
    while m <= x1 {
        scene.shapes.push(Shape::Segment {
            from: (m, z),
            to: (m, z - 0.08),
            width: 0.02,
            colour: Rgb(60, 55, 45),
        });
        m += 0.5;
    }
}

/// The convex hull of `points`, counter-clockwise (Andrew's monotone
/// chain; a box's eight projected corners).
fn hull(mut points: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    points.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    points.dedup();
    if points.len() < 3 {
        return points;
    }
    let cross = |o: (f64, f64), a: (f64, f64), b: (f64, f64)| {
        (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
    };
    let mut lower: Vec<(f64, f64)> = Vec::new();
    for &p in &points {
        while lower.len() >= 2 && cross(lower[lower.len() - 2], lower[lower.len() - 1], p) <= 0.0 {
            lower.pop();
        }
        lower.push(p);
    }
    let mut upper: Vec<(f64, f64)> = Vec::new();
    for &p in points.iter().rev() {
        while upper.len() >= 2 && cross(upper[upper.len() - 2], upper[upper.len() - 1], p) <= 0.0 {
            upper.pop();
        }
        upper.push(p);
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}
