//! With the `mujoco` feature, bakes the directory of MuJoCo's shared
//! library into the `ene` binary, its tests and doctests as an rpath
//! (ene-mujoco's `rpath.rs`, which its own build script runs too).

include!("../ene-mujoco/rpath.rs");
