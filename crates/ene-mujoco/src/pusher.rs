//! Pusher-v5: a 7-joint arm pushing a cylinder to a goal, paid minus the
//! object–goal distance, minus half the fingertip–object distance, minus
//! 0.1 × the squared action; never terminated, truncated at 100 steps.

use std::path::Path;

use rand::Rng;
use rand_chacha::ChaCha8Rng;

use crate::assets::{model_file, setup_dir};
use crate::error::MujocoError;
use crate::numpy::sum_squares;
use crate::sim::Sim;
use crate::task::{Core, Task, environment};

const NEAR_WEIGHT: f64 = 0.5;
const CTRL_WEIGHT: f32 = 0.1;

/// Pusher: 23 observations (the arm's 7 angles and 7 velocities, then the
/// fingertip, object and goal positions), 7 torques in [−2, 2].
#[derive(Debug, Clone)]
pub struct Pusher {
    core: Core,
    /// Body ids of the fingertip, the object and the goal.
    tips: usize,
    object: usize,
    goal: usize,
}

impl Pusher {
    /// Pusher-v5 from the setup directory ([`crate::setup_dir`]).
    pub fn new() -> Result<Self, MujocoError> {
        Self::load(&setup_dir())
    }

    /// Pusher-v5 from the model files in `dir` (`assets/pusher_v5.xml`).
    pub fn load(dir: &Path) -> Result<Self, MujocoError> {
        let file = model_file(dir, "pusher_v5.xml")?;
        let sim = Sim::load(&file, 5, None, [11, 11, 7, 13])?;
        let (tips, object, goal) = (
            sim.body(&file, "tips_arm")?,
            sim.body(&file, "object")?,
            sim.body(&file, "goal")?,
        );
        Ok(Self {
            core: Core::new(sim, 23),
            tips,
            object,
            goal,
        })
    }
}

/// `np.linalg.norm` of a 3-vector (numpy's dot product goes through BLAS,
/// which may fuse; rewards agree to about 1e−16 relative).
fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

fn sub(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

impl Task for Pusher {
    const NAME: &'static str = "Pusher-v5";
    const MAX_STEPS: usize = 100;

    /// The table from above: the arm, the object and the goal.
    fn scene(&self) -> ene_env::Scene {
        crate::drawing::scene(
            &self.core.sim,
            crate::drawing::View::Top,
            (-1.0, 1.2),
            (-1.2, 1.0),
        )
    }

    crate::task::core_field!();

    /// The arm at its default pose; the cylinder uniform in
    /// [−0.3, 0] × [−0.2, 0.2] but farther than 0.17 from the goal at the
    /// origin; velocities of the arm uniform within ±0.005, of the object
    /// and goal zero.
    fn draw_start(&self, rng: &mut ChaCha8Rng) -> (Vec<f64>, Vec<f64>) {
        let mut qpos = self.core.sim.qpos0();
        let cylinder = loop {
            let c = [rng.random_range(-0.3..0.0), rng.random_range(-0.2..0.2)];
            if f64::hypot(c[0], c[1]) > 0.17 {
                break c;
            }
        };
        let n = qpos.len();
        qpos[n - 4..n - 2].copy_from_slice(&cylinder);
        qpos[n - 2..].fill(0.0);
        let nv = self.core.sim.nv();
        let mut qvel: Vec<f64> = (0..nv).map(|_| rng.random_range(-0.005..0.005)).collect();
        qvel[nv - 4..].fill(0.0);
        (qpos, qvel)
    }

    fn observe(&mut self) {
        let data = &self.core.sim.data;
        let xpos = data.xpos();
        let obs = &mut self.core.obs;
        obs[..7].copy_from_slice(&data.qpos()[..7]);
        obs[7..14].copy_from_slice(&data.qvel()[..7]);
        for (k, body) in [self.tips, self.object, self.goal].into_iter().enumerate() {
            obs[14 + 3 * k..17 + 3 * k].copy_from_slice(&xpos[body]);
        }
    }

    fn advance(&mut self, action: &[f32]) -> (f64, bool) {
        self.core.sim.step(action);
        let xpos = self.core.sim.data.xpos();
        let near = -norm(sub(&xpos[self.object], &xpos[self.tips])) * NEAR_WEIGHT;
        let dist = -norm(sub(&xpos[self.object], &xpos[self.goal]));
        // float32, as gymnasium computes it from the float32 action.
        let ctrl = -sum_squares(action) * CTRL_WEIGHT;
        (dist + f64::from(ctrl) + near, false)
    }
}

environment!(Pusher);
