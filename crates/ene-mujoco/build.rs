//! With the `mujoco` feature, bakes the directory of MuJoCo's shared
//! library into this crate's tests, examples and binaries as an rpath
//! (`rpath.rs`, shared with ene-cli).

include!("rpath.rs");
