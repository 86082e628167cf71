//! Built without the `box2d` feature, the Box2D tests do not exist: this
//! one test stands for them, ignored with the reason, so that `cargo test`
//! lists it as "ignored, …" instead of passing in silence. Run anyway
//! (`--include-ignored`), it fails: nothing of Box2D was tested.
#![cfg(not(feature = "box2d"))]
#![allow(clippy::panic)]

#[test]
#[ignore = "ene-box2d was built without its `box2d` feature: `cargo xtask test-box2d` provides cmake and runs the Box2D tests"]
fn box2d_tests_need_the_box2d_feature() {
    panic!("ene-box2d was built without its `box2d` feature: no Box2D test ran");
}
