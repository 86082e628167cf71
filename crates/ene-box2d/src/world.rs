//! The Box2D world of one episode: the moon, the lander and its two legs,
//! built in gymnasium's order with its shapes, masses, filters and joints,
//! and the contact listener that ends the game and senses the legs.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use wrapped2d::b2;
use wrapped2d::dynamics::world::callbacks::ContactAccess;
use wrapped2d::user_data::{UserData, UserDataTypes};

use crate::terrain::{H, Terrain, W};

/// gymnasium's game scale: pixels per metre.
pub(crate) const SCALE: f64 = 30.0;
const LANDER_POLY: [(f64, f64); 6] = [
    (-14.0, 17.0),
    (-17.0, 0.0),
    (-17.0, -10.0),
    (17.0, -10.0),
    (17.0, 0.0),
    (14.0, 17.0),
];
const LEG_AWAY: f64 = 20.0;
pub(crate) const LEG_DOWN: f64 = 18.0;
const LEG_W: f64 = 2.0;
const LEG_H: f64 = 8.0;
const LEG_SPRING_TORQUE: f64 = 40.0;
/// Where the lander starts: the top centre.
const START: (f64, f64) = (W / 2.0, H);
const GROUND: u16 = 0x0001;

/// What a body is, for the contact listener.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(crate) enum Part {
    #[default]
    Moon,
    Lander,
    Leg(usize),
}

/// The user data types of our world: a [`Part`] per body.
pub(crate) struct Parts;

impl UserDataTypes for Parts {
    type BodyData = Part;
    type JointData = ();
    type FixtureData = ();
}

/// What the contact listener has seen: gymnasium's `game_over` and each
/// leg's `ground_contact`.
#[derive(Debug, Default)]
pub(crate) struct Contacts {
    pub(crate) game_over: AtomicBool,
    pub(crate) legs: [AtomicBool; 2],
}

impl Contacts {
    /// Each leg's contact flag, and whether the game is over.
    pub(crate) fn read(&self) -> ([bool; 2], bool) {
        let load = |b: &AtomicBool| b.load(Ordering::Relaxed);
        (
            [load(&self.legs[0]), load(&self.legs[1])],
            load(&self.game_over),
        )
    }
}

struct Listener(Arc<Contacts>);

impl b2::ContactListener<Parts> for Listener {
    fn begin_contact(&mut self, c: ContactAccess<Parts>) {
        let parts = [*c.body_a.user_data(), *c.body_b.user_data()];
        if parts.contains(&Part::Lander) {
            self.0.game_over.store(true, Ordering::Relaxed);
        }
        for (i, leg) in self.0.legs.iter().enumerate() {
            if parts.contains(&Part::Leg(i)) {
                leg.store(true, Ordering::Relaxed);
            }
        }
    }

    fn end_contact(&mut self, c: ContactAccess<Parts>) {
        let parts = [*c.body_a.user_data(), *c.body_b.user_data()];
        for (i, leg) in self.0.legs.iter().enumerate() {
            if parts.contains(&Part::Leg(i)) {
                leg.store(false, Ordering::Relaxed);
            }
        }
    }
}

/// One episode's world.
pub(crate) struct World {
    pub(crate) world: b2::World<Parts>,
    pub(crate) lander: b2::BodyHandle,
    pub(crate) contacts: Arc<Contacts>,
}

// SAFETY: a `World` owns its Box2D world outright: no handle to it or to
// its bodies leaves this value, and the listener's state is behind an
// `Arc` of atomics. Box2D 2.3 keeps no thread-bound state, so the world
// may be used from another thread once moved there (never from two at
// once: all access goes through `&mut`). Its only globals are the block
// allocator's size table, filled by the first world ever made (see
// `prime`), and the GJK/TOI statistics counters, which it increments and
// never reads for a result.
#[allow(unsafe_code)]
unsafe impl Send for World {}

/// Makes one world on the calling thread before any other, so that the
/// block allocator's shared size table is filled once, not raced for.
fn prime() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| drop(b2::World::<Parts>::new(&vec2(0.0, -10.0))));
}

fn vec2(x: f64, y: f64) -> b2::Vec2 {
    b2::Vec2 {
        x: x as f32,
        y: y as f32,
    }
}

impl World {
    /// gymnasium's `reset` up to the first step: a fresh world, the moon,
    /// the lander pushed by `force` (applied in the first step), the legs.
    pub(crate) fn new(terrain: &Terrain, force: (f64, f64)) -> Self {
        prime();
        let mut world = b2::World::<Parts>::new(&vec2(0.0, -10.0));
        let contacts = Arc::new(Contacts::default());
        world.set_contact_listener(Box::new(Listener(Arc::clone(&contacts))));

        let moon = world.create_body_with(&b2::BodyDef::new(), Part::Moon);
        {
            let mut moon = world.body_mut(moon);
            // The edge along the bottom has Box2D's default friction.
            let bottom = b2::EdgeShape::new_with(&vec2(0.0, 0.0), &vec2(W, 0.0));
            moon.create_fixture(&bottom, &mut b2::FixtureDef::new());
            for ((x1, y1), (x2, y2)) in terrain.edges() {
                let edge = b2::EdgeShape::new_with(&vec2(x1, y1), &vec2(x2, y2));
                let mut def = b2::FixtureDef {
                    friction: 0.1,
                    ..b2::FixtureDef::new()
                };
                moon.create_fixture(&edge, &mut def);
            }
        }

        let lander = dynamic_body(&mut world, START, 0.0, Part::Lander);
        {
            let points: Vec<b2::Vec2> = LANDER_POLY
                .iter()
                .map(|&(x, y)| vec2(x / SCALE, y / SCALE))
                .collect();
            let mut def = fixture(5.0, 0.1, 0x0010);
            let mut body = world.body_mut(lander);
            body.create_fixture(&b2::PolygonShape::new_with(&points), &mut def);
            body.apply_force_to_center(&vec2(force.0, force.1), true);
        }

        for (leg, i) in [-1.0f64, 1.0].into_iter().enumerate() {
            let position = (START.0 - i * LEG_AWAY / SCALE, START.1);
            let body = dynamic_body(&mut world, position, i * 0.05, Part::Leg(leg));
            let shape = b2::PolygonShape::new_box((LEG_W / SCALE) as f32, (LEG_H / SCALE) as f32);
            let reference_angle = world.body(body).angle() - world.body(lander).angle();
            world
                .body_mut(body)
                .create_fixture(&shape, &mut fixture(1.0, 0.2, 0x0020));
            let (lower, upper) = if leg == 0 {
                (0.9 - 0.5, 0.9)
            } else {
                (-0.9, -0.9 + 0.5)
            };
            let mut joint = b2::RevoluteJointDef::new(lander, body);
            joint.local_anchor_b = vec2(i * LEG_AWAY / SCALE, LEG_DOWN / SCALE);
            // pybox2d sets the reference angle from the bodies' angles
            // when a joint definition is given both bodies.
            joint.reference_angle = reference_angle;
            joint.enable_motor = true;
            joint.enable_limit = true;
            joint.max_motor_torque = LEG_SPRING_TORQUE as f32;
            joint.motor_speed = (0.3 * i) as f32;
            joint.lower_angle = lower as f32;
            joint.upper_angle = upper as f32;
            world.create_joint(&joint);
        }
        Self {
            world,
            lander,
            contacts,
        }
    }
}

fn dynamic_body(
    world: &mut b2::World<Parts>,
    (x, y): (f64, f64),
    angle: f64,
    part: Part,
) -> b2::BodyHandle {
    let def = b2::BodyDef {
        body_type: b2::BodyType::Dynamic,
        position: vec2(x, y),
        angle: angle as f32,
        ..b2::BodyDef::new()
    };
    world.create_body_with(&def, part)
}

/// A fixture of the lander or a leg: it collides with the ground only.
fn fixture(density: f32, friction: f32, category: u16) -> b2::FixtureDef {
    b2::FixtureDef {
        density,
        friction,
        restitution: 0.0,
        filter: b2::Filter {
            category_bits: category,
            mask_bits: GROUND,
            group_index: 0,
        },
        ..b2::FixtureDef::new()
    }
}
