//! Built without the `mujoco` feature, the MuJoCo tests do not exist:
//! this one test stands for them, ignored with the reason, so that `cargo
//! test` lists it as "ignored, …" instead of passing in silence. Run
//! anyway (`--include-ignored`), it fails: nothing of MuJoCo was tested.
#![cfg(not(feature = "mujoco"))]
#![allow(clippy::panic)]

#[test]
#[ignore = "ene-mujoco was built without its `mujoco` feature: `cargo xtask test-mujoco` fetches MuJoCo and runs the MuJoCo tests"]
fn mujoco_tests_need_the_mujoco_feature() {
    panic!("ene-mujoco was built without its `mujoco` feature: no MuJoCo test ran");
}
