//! Built without the `mujoco` feature, the MuJoCo tests cannot run: say
//! so (and fail where `ENE_MUJOCO_REQUIRED` is set).
#![cfg(not(feature = "mujoco"))]

mod common;

#[test]
fn mujoco_tests_need_the_mujoco_feature() {
    let _: Option<()> = common::skip(
        "ene-mujoco was built without its `mujoco` feature; `cargo xtask test-mujoco` fetches MuJoCo and runs these tests",
    );
}
