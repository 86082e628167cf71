//! The physics a task runs on, and whether this build has it.

/// The physics a task runs on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Engine {
    /// Written here in Rust: always available.
    Classic,
    /// MuJoCo 3.17.0, linked (the `mujoco` feature).
    Mujoco,
    /// Box2D, built in (the `box2d` feature).
    Box2d,
}

impl Engine {
    /// Its name.
    pub fn name(self) -> &'static str {
        match self {
            Engine::Classic => "classic control",
            Engine::Mujoco => "MuJoCo",
            Engine::Box2d => "Box2D",
        }
    }

    /// Whether this build has it.
    pub fn built_in(self) -> bool {
        match self {
            Engine::Classic => true,
            Engine::Mujoco => cfg!(feature = "mujoco"),
            Engine::Box2d => cfg!(feature = "box2d"),
        }
    }
}
