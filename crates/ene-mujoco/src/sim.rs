//! One MuJoCo simulation as gymnasium's `MujocoEnv` drives it: the model
//! shared between copies, one `MjData` per copy.

use std::path::Path;
use std::sync::{Arc, Once};

use mujoco_rs::prelude::*;

use crate::error::MujocoError;

/// A loaded model and its data, stepped `frame_skip` times per action.
#[derive(Debug, Clone)]
pub(crate) struct Sim {
    pub(crate) data: MjData<Arc<MjModel>>,
    frame_skip: usize,
    bounds: (Vec<f32>, Vec<f32>),
}

impl Sim {
    /// Loads `file`, with `timestep` replacing the model's own if given,
    /// and checks that its sizes are `sizes` (nq, nv, nu, nbody): the
    /// tasks index the observation by them.
    pub(crate) fn load(
        file: &Path,
        frame_skip: usize,
        timestep: Option<f64>,
        sizes: [usize; 4],
    ) -> Result<Self, MujocoError> {
        quiet_log_file();
        let mut model = MjModel::from_xml(file).map_err(|e| MujocoError::Load {
            path: file.to_path_buf(),
            reason: e.to_string(),
        })?;
        let found = [model.nq(), model.nv(), model.nu(), model.nbody()].map(|n| n as usize);
        for ((what, expected), found) in ["nq", "nv", "nu", "nbody"]
            .into_iter()
            .zip(sizes)
            .zip(found)
        {
            if expected != found {
                return Err(MujocoError::WrongModel {
                    path: file.to_path_buf(),
                    what,
                    expected,
                    found,
                });
            }
        }
        if let Some(t) = timestep {
            model.opt_mut().timestep = t;
        }
        // gymnasium's action space: the control ranges, in float32.
        let bounds = model
            .actuator_ctrlrange()
            .iter()
            .map(|[lo, hi]| (*lo as f32, *hi as f32))
            .unzip();
        let data = MjData::new(Arc::new(model));
        Ok(Self {
            data,
            frame_skip,
            bounds,
        })
    }

    pub(crate) fn model(&self) -> &MjModel {
        self.data.model()
    }

    /// The id of body `name`.
    pub(crate) fn body(&self, file: &Path, name: &'static str) -> Result<usize, MujocoError> {
        self.model()
            .name_to_id(MjtObjBase::mjOBJ_BODY, name)
            .ok_or_else(|| MujocoError::MissingBody {
                path: file.to_path_buf(),
                name,
            })
    }

    /// Seconds per action: gymnasium's `dt`.
    pub(crate) fn dt(&self) -> f64 {
        self.model().opt().timestep * self.frame_skip as f64
    }

    /// The lower and upper control bounds.
    pub(crate) fn bounds(&self) -> &(Vec<f32>, Vec<f32>) {
        &self.bounds
    }

    /// The model's default pose (gymnasium's `init_qpos`).
    pub(crate) fn qpos0(&self) -> Vec<f64> {
        self.model().qpos0().to_vec()
    }

    pub(crate) fn nv(&self) -> usize {
        self.model().nv() as usize
    }

    /// `mj_resetData`, then gymnasium's `set_state`: the positions and
    /// velocities (of the model's lengths: the tasks check them), then
    /// `mj_forward`.
    pub(crate) fn reset(&mut self, qpos: &[f64], qvel: &[f64]) {
        self.data.reset();
        for (d, s) in self.data.qpos_mut().iter_mut().zip(qpos) {
            *d = *s;
        }
        for (d, s) in self.data.qvel_mut().iter_mut().zip(qvel) {
            *d = *s;
        }
        self.data.forward();
    }

    /// gymnasium's `do_simulation`: the controls (the float32 action
    /// widened, of the model's length: the tasks check it; MuJoCo clamps
    /// them to their ranges),
    /// `frame_skip` calls of `mj_step`, then `mj_rnePostConstraint` (which
    /// fills `cfrc_ext`).
    pub(crate) fn step(&mut self, action: &[f32]) {
        for (i, c) in self.data.ctrl_mut().iter_mut().enumerate() {
            *c = action.get(i).map_or(0.0, |a| f64::from(*a));
        }
        for _ in 0..self.frame_skip {
            self.data.step();
        }
        self.data.rne_post_constraint();
    }

    /// `qpos ++ qvel`: gymnasium's `state_vector()`.
    pub(crate) fn state(&self) -> Vec<f64> {
        let mut s = self.data.qpos().to_vec();
        s.extend_from_slice(self.data.qvel());
        s
    }

    /// Values of a [`Sim::state`]: positions and velocities.
    pub(crate) fn state_len(&self) -> usize {
        self.model().nq() as usize + self.nv()
    }

    /// Splits a [`Sim::state`] into positions and velocities.
    pub(crate) fn split_state<'a>(&self, state: &'a [f64]) -> (&'a [f64], &'a [f64]) {
        state.split_at(state.len().min(self.model().nq() as usize))
    }
}

/// MuJoCo's messages, routed once through [`forward`] instead of its own
/// handler, which writes every warning to `MUJOCO_LOG.TXT` in the working
/// directory as well as to the console.
fn quiet_log_file() {
    static QUIET: Once = Once::new();
    QUIET.call_once(|| {
        // SAFETY: MuJoCo's log handler is a global that must not be
        // written while another thread uses MuJoCo. Every use of MuJoCo in
        // this crate starts with a model loaded here, after this `Once`,
        // which holds every other loader until the write is done.
        #[allow(unsafe_code)]
        unsafe {
            set_log_handler(forward);
        }
    });
}

/// Warnings and errors to stderr, except one: gymnasium's HalfCheetah
/// model sets the compiler's `settotalmass`, which MuJoCo 3.17 calls
/// deprecated on every load, though the model (not ours to change) is
/// what the golden trajectories were recorded with.
fn forward(message: &MjLogMessage) {
    let level = message.level();
    if level != MjtLogLevel::mjLOG_WARNING && level != MjtLogLevel::mjLOG_ERROR {
        return;
    }
    let subject = message.subject();
    if is_settotalmass_deprecation(subject) {
        return;
    }
    match message.body() {
        Some(body) if !body.is_empty() => eprintln!("MuJoCo: {subject}\n{body}"),
        _ => eprintln!("MuJoCo: {subject}"),
    }
}

/// Whether a message is MuJoCo's deprecation of `settotalmass`.
fn is_settotalmass_deprecation(subject: &str) -> bool {
    subject.contains("'settotalmass' is deprecated")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_settotalmass_deprecation_is_dropped() {
        assert!(is_settotalmass_deprecation(
            "compiler attribute 'settotalmass' is deprecated and will be removed in a future release: scale the masses and densities in the model, or call mj_setTotalmass and mj_setConst on the compiled model"
        ));
        assert!(!is_settotalmass_deprecation(
            "Nan, Inf or huge value in QACC at DOF 0. The simulation is unstable. Time = 0.0100."
        ));
    }
}
