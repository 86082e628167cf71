//! LunarLander as gymnasium draws it, from the world's Box2D bodies: the
//! sky, the moon below its surface, the pad's flags, the lander and its
//! legs, and a flame under each engine that fired in the last step.

use ene_env::{Rgb, Scene, Shape};
use wrapped2d::b2;
use wrapped2d::user_data::UserData;

use crate::terrain::{H, Terrain, W};
use crate::world::{Part, SCALE, World};

const LANDER: Rgb = Rgb(128, 102, 230);
const LEGS: Rgb = Rgb(77, 77, 128);
const FLAME: Rgb = Rgb(255, 140, 30);

/// The scene of `world` over `terrain`, the last step's `action` firing
/// its engines.
pub(crate) fn scene(world: &World, terrain: &Terrain, action: [f64; 2]) -> Scene {
    let mut scene = Scene::new((0.0, W), (0.0, H));
    scene.background = Rgb(0, 0, 0);
    let mut moon = vec![(0.0, 0.0)];
    moon.extend(terrain.x.iter().copied().zip(terrain.y.iter().copied()));
    moon.push((W, 0.0));
    scene.shapes.push(Shape::Polygon {
        points: moon,
        colour: Rgb(255, 255, 255),
    });
    let (x1, x2) = terrain.pad();
    for x in [x1, x2] {
        let (base, top) = (terrain.pad_y, terrain.pad_y + 50.0 / SCALE);
        scene.shapes.push(Shape::Segment {
            from: (x, base),
            to: (x, top),
            width: 1.0 / SCALE,
            colour: Rgb(255, 255, 255),
        });
        scene.shapes.push(Shape::Polygon {
            points: vec![
                (x, top),
                (x, top - 10.0 / SCALE),
                (x + 25.0 / SCALE, top - 5.0 / SCALE),
            ],
            colour: Rgb(204, 204, 0),
        });
    }
    let lander = world.world.body(world.lander);
    let at = |x: f64, y: f64| {
        let p = lander.world_point(&b2::Vec2 {
            x: x as f32,
            y: y as f32,
        });
        (f64::from(p.x), f64::from(p.y))
    };
    // Flames: the main engine's below the body, a side engine's beside it.
    let [main, lateral] = action;
    if main > 0.0 {
        let length = (1.0 + main.min(1.0)) * 12.0 / SCALE;
        let points = vec![
            at(-5.0 / SCALE, -8.0 / SCALE),
            at(5.0 / SCALE, -8.0 / SCALE),
            at(0.0, -8.0 / SCALE - length),
        ];
        scene.shapes.push(Shape::Polygon {
            points,
            colour: FLAME,
        });
    }
    if lateral.abs() > 0.5 {
        let side = lateral.signum();
        let (x, y) = (-side * 14.0 / SCALE, 10.0 / SCALE);
        let points = vec![
            at(x, y + 3.0 / SCALE),
            at(x, y - 3.0 / SCALE),
            at(x - side * 12.0 / SCALE, y),
        ];
        scene.shapes.push(Shape::Polygon {
            points,
            colour: FLAME,
        });
    }
    drop(lander);
    for (_, body) in world.world.bodies() {
        let body = body.borrow();
        let colour = match *body.user_data() {
            Part::Moon => continue,
            Part::Lander => LANDER,
            Part::Leg(_) => LEGS,
        };
        for (_, fixture) in body.fixtures() {
            let fixture = fixture.borrow();
            if let b2::UnknownShape::Polygon(p) = &*fixture.shape() {
                let points = (0..p.vertex_count())
                    .map(|i| {
                        let v = body.world_point(p.vertex(i));
                        (f64::from(v.x), f64::from(v.y))
                    })
                    .collect();
                scene.shapes.push(Shape::Polygon { points, colour });
            }
        }
    }
    scene
}
