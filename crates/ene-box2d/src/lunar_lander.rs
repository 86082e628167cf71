//! LunarLanderContinuous-v3: gymnasium 1.4.0's `LunarLander-v3` with
//! `continuous=True` (no wind), its rules in Rust on Box2D's physics.

use std::sync::{Mutex, MutexGuard, PoisonError};

use ene_env::{Action, ActionSpace, EnvError, Environment, Step, check_observation, check_state};
use wrapped2d::b2;

use crate::numpy_random::NumpyRandom;
use crate::terrain::{DRAWS, H, Terrain, W};
use crate::world::{LEG_DOWN, SCALE, World};

const FPS: f64 = 50.0;
const MAIN_ENGINE_POWER: f64 = 13.0;
const SIDE_ENGINE_POWER: f64 = 0.6;
const INITIAL_RANDOM: f64 = 1000.0;
const SIDE_ENGINE_HEIGHT: f64 = 14.0;
const SIDE_ENGINE_AWAY: f64 = 12.0;
const MAIN_ENGINE_Y_LOCATION: f64 = 4.0;
/// gymnasium's `TimeLimit` for LunarLander-v3.
const MAX_STEPS: usize = 1000;
/// Values of [`Environment::state`]: the terrain's draws and the push.
const START_VALUES: usize = DRAWS + 2;

/// LunarLanderContinuous-v3, on Box2D.
///
/// A seed gives gymnasium's episode: the same terrain, initial push and
/// engine noise, drawn from numpy's `PCG64(SeedSequence(seed))`
/// ([`NumpyRandom`]). Actions are `[main, lateral]` in `[−1, 1]`: the main
/// engine fires for `main > 0` at 50–100 % power, a side engine for
/// `|lateral| > 0.5`. An episode ends with −100 when the lander's body
/// touches the moon or leaves the screen, with +100 when it comes to rest
/// (Box2D puts it to sleep), and is truncated after 1000 steps.
///
/// Box2D's world cannot be copied, so a clone rebuilds its episode by
/// replaying the actions taken so far from the same start: it is exact,
/// and costs a step per step taken (none for the trainer's clones, which
/// are made before an episode).
pub struct LunarLander {
    /// A `Mutex` only to make the value `Sync` for the trainer, which
    /// shares a template across threads and clones it. Resetting and
    /// stepping go through `&mut self` (`get_mut`, no lock); only the
    /// `&self` accessors and `clone` lock it.
    episode: Mutex<Episode>,
}

struct Episode {
    world: World,
    /// The generator as it was when the world was built (the engines'
    /// noise of the episode continues from it), for replays.
    start_rng: NumpyRandom,
    rng: NumpyRandom,
    terrain: Terrain,
    force: (f64, f64),
    prev_shaping: Option<f64>,
    /// Actions taken since the start, reset's own `[0, 0]` first.
    actions: Vec<[f64; 2]>,
    /// The last observation in float64, as gymnasium computes it.
    state: [f64; 8],
}

impl LunarLander {
    /// The task, at the start of seed 0's episode.
    pub fn new() -> Self {
        Self::from_episode(Episode::draw(0))
    }

    fn from_episode(episode: Episode) -> Self {
        Self {
            episode: Mutex::new(episode),
        }
    }

    fn episode(&mut self) -> &mut Episode {
        self.episode
            .get_mut()
            .unwrap_or_else(PoisonError::into_inner)
    }

    fn shared(&self) -> MutexGuard<'_, Episode> {
        self.episode.lock().unwrap_or_else(PoisonError::into_inner)
    }

    /// The last observation in float64, exactly as gymnasium computes it
    /// (the `Environment` observation is its float32 rounding).
    pub fn observation(&self) -> [f64; 8] {
        self.shared().state
    }

    /// The episode's terrain.
    pub fn terrain(&self) -> Terrain {
        self.shared().terrain.clone()
    }

    /// Whether each leg touches the ground, and whether the lander's body
    /// has (gymnasium's `ground_contact` flags and `game_over`).
    pub fn contacts(&self) -> ([bool; 2], bool) {
        self.shared().world.contacts.read()
    }
}

impl Default for LunarLander {
    fn default() -> Self {
        Self::new()
    }
}

impl Clone for LunarLander {
    fn clone(&self) -> Self {
        let e = self.shared();
        let mut copy = Episode::start(e.terrain.clone(), e.force, e.start_rng.clone());
        // The first action is the reset's own, which `start` takes again.
        for a in e.actions.iter().skip(1) {
            copy.step(*a);
        }
        Self::from_episode(copy)
    }
}

impl std::fmt::Debug for LunarLander {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LunarLander").finish_non_exhaustive()
    }
}

impl Episode {
    /// gymnasium's `reset(seed=seed)`: the terrain, the push, then the
    /// engines' noise, all from seed's generator.
    fn draw(seed: u64) -> Self {
        let mut rng = NumpyRandom::new(seed);
        let terrain = Terrain::draw(&mut rng);
        let force = (
            rng.uniform(-INITIAL_RANDOM, INITIAL_RANDOM),
            rng.uniform(-INITIAL_RANDOM, INITIAL_RANDOM),
        );
        Self::start(terrain, force, rng)
    }

    /// A fresh world, then gymnasium's first `step([0, 0])`.
    fn start(terrain: Terrain, force: (f64, f64), rng: NumpyRandom) -> Self {
        let mut e = Self {
            world: World::new(&terrain, force),
            start_rng: rng.clone(),
            rng,
            terrain,
            force,
            prev_shaping: None,
            actions: Vec::with_capacity(MAX_STEPS + 1),
            state: [0.0; 8],
        };
        e.step([0.0, 0.0]);
        e
    }

    /// Fires the engines for `action` (clipped to [−1, 1]), steps the
    /// world, and returns the reward and whether the episode ended.
    fn step(&mut self, action: [f64; 2]) -> (f64, bool) {
        self.actions.push(action);
        let [main, lateral] = action.map(|a| a.clamp(-1.0, 1.0));
        let (angle, position) = {
            let lander = self.world.world.body(self.world.lander);
            (f64::from(lander.angle()), *lander.position())
        };
        let (x, y) = (f64::from(position.x), f64::from(position.y));
        let tip = (angle.sin(), angle.cos());
        let side = (-tip.1, tip.0);
        // Drawn every step, whether or not an engine fires.
        let dispersion = [
            self.rng.uniform(-1.0, 1.0) / SCALE,
            self.rng.uniform(-1.0, 1.0) / SCALE,
        ];
        let mut m_power = 0.0;
        if main > 0.0 {
            m_power = (main.clamp(0.0, 1.0) + 1.0) * 0.5;
            let reach = MAIN_ENGINE_Y_LOCATION / SCALE + 2.0 * dispersion[0];
            let ox = tip.0 * reach + side.0 * dispersion[1];
            let oy = -tip.1 * reach - side.1 * dispersion[1];
            let at = (x + ox, y + oy);
            let power = MAIN_ENGINE_POWER;
            self.impulse((-ox * power * m_power, -oy * power * m_power), at);
        }
        let mut s_power = 0.0;
        if lateral.abs() > 0.5 {
            let direction = lateral.signum();
            s_power = lateral.abs().clamp(0.5, 1.0);
            let reach = 3.0 * dispersion[1] + direction * SIDE_ENGINE_AWAY / SCALE;
            let ox = tip.0 * dispersion[0] + side.0 * reach;
            let oy = -tip.1 * dispersion[0] - side.1 * reach;
            let at = (
                x + ox - tip.0 * 17.0 / SCALE,
                y + oy + tip.1 * SIDE_ENGINE_HEIGHT / SCALE,
            );
            let power = SIDE_ENGINE_POWER;
            self.impulse((-ox * power * s_power, -oy * power * s_power), at);
        }
        self.world.world.step((1.0 / FPS) as f32, 6 * 30, 2 * 30);

        let lander = self.world.world.body(self.world.lander);
        let (p, v) = (lander.position(), lander.linear_velocity());
        let (legs, game_over) = self.world.contacts.read();
        let contact = |on: bool| if on { 1.0 } else { 0.0 };
        let s = [
            (f64::from(p.x) - W / 2.0) / (W / 2.0),
            (f64::from(p.y) - (self.terrain.pad_y + LEG_DOWN / SCALE)) / (H / 2.0),
            f64::from(v.x) * (W / 2.0) / FPS,
            f64::from(v.y) * (H / 2.0) / FPS,
            f64::from(lander.angle()),
            20.0 * f64::from(lander.angular_velocity()) / FPS,
            contact(legs[0]),
            contact(legs[1]),
        ];
        let awake = lander.is_awake();
        drop(lander);
        self.state = s;
        let shaping = -100.0 * (s[0] * s[0] + s[1] * s[1]).sqrt()
            - 100.0 * (s[2] * s[2] + s[3] * s[3]).sqrt()
            - 100.0 * s[4].abs()
            + 10.0 * s[6]
            + 10.0 * s[7];
        let mut reward = self.prev_shaping.map_or(0.0, |prev| shaping - prev);
        self.prev_shaping = Some(shaping);
        reward -= m_power * 0.30;
        reward -= s_power * 0.03;
        let mut terminated = false;
        if game_over || s[0].abs() >= 1.0 {
            terminated = true;
            reward = -100.0;
        }
        if !awake {
            terminated = true;
            reward = 100.0;
        }
        (reward, terminated)
    }

    fn impulse(&mut self, (ix, iy): (f64, f64), (x, y): (f64, f64)) {
        let v = |x: f64, y: f64| b2::Vec2 {
            x: x as f32,
            y: y as f32,
        };
        self.world
            .world
            .body_mut(self.world.lander)
            .apply_linear_impulse(&v(ix, iy), &v(x, y), true);
    }
}

impl Environment for LunarLander {
    fn name(&self) -> &'static str {
        "LunarLanderContinuous-v3"
    }

    fn observation_dim(&self) -> usize {
        8
    }

    fn action_space(&self) -> ActionSpace {
        ActionSpace::Continuous {
            low: vec![-1.0; 2],
            high: vec![1.0; 2],
        }
    }

    fn max_steps(&self) -> usize {
        MAX_STEPS
    }

    fn reset(&mut self, seed: u64, obs: &mut [f32]) -> Result<(), EnvError> {
        check_observation(self.name(), obs, 8)?;
        *self.episode() = Episode::draw(seed);
        write_f32(&self.episode().state, obs);
        Ok(())
    }

    /// Starts from `state`: the terrain's 12 draws and the push (what
    /// [`Environment::state`] returns). The engines' noise then comes
    /// from seed 0's generator: the start is the state's, the noise is
    /// not any seeded episode's.
    fn reset_to(&mut self, state: &[f64], obs: &mut [f32]) -> Result<(), EnvError> {
        check_state(self.name(), state, START_VALUES)?;
        check_observation(self.name(), obs, 8)?;
        let mut draws = [0.0; DRAWS];
        draws.copy_from_slice(&state[..DRAWS]);
        let force = (state[DRAWS], state[DRAWS + 1]);
        *self.episode() = Episode::start(Terrain::from_draws(draws), force, NumpyRandom::new(0));
        write_f32(&self.episode().state, obs);
        Ok(())
    }

    fn scene(&self) -> Option<ene_env::Scene> {
        let e = self.shared();
        let last = e.actions.last().copied().unwrap_or([0.0, 0.0]);
        Some(crate::drawing::scene(&e.world, &e.terrain, last))
    }

    /// The episode's start: the terrain's 12 draws, then the push's two
    /// components.
    fn state(&self) -> Vec<f64> {
        let e = self.shared();
        let mut v = e.terrain.draws.to_vec();
        v.extend([e.force.0, e.force.1]);
        v
    }

    fn step(&mut self, action: Action<'_>, obs: &mut [f32]) -> Result<Step, EnvError> {
        check_observation(self.name(), obs, 8)?;
        let a = action.continuous(self.name(), 2)?;
        let e = self.episode();
        let (reward, terminated) = e.step([f64::from(a[0]), f64::from(a[1])]);
        write_f32(&e.state, obs);
        Ok(Step {
            reward,
            terminated,
            // Reset's own step is not counted.
            truncated: e.actions.len() > MAX_STEPS,
        })
    }
}

fn write_f32(state: &[f64; 8], obs: &mut [f32]) {
    for (o, v) in obs.iter_mut().zip(state) {
        *o = *v as f32;
    }
}
