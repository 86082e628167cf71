//! Built without the `box2d` feature, the Box2D tests cannot run: say so
//! (and fail where `ENE_BOX2D_REQUIRED` is set).
#![cfg(not(feature = "box2d"))]

mod common;

#[test]
fn box2d_tests_need_the_box2d_feature() {
    common::skip(
        "ene-box2d was built without its `box2d` feature; `cargo xtask test-box2d` provides cmake and runs these tests",
    );
}
