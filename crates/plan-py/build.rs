//! The build with MuJoCo finds MuJoCo's library where the `mujoco`
//! wheel puts it: `site-packages/mujoco/`, two folders up from
//! `site-packages/plan_ene/_with_mujoco/`, where the wheel keeps this
//! build of the module.

fn main() {
    if std::env::var_os("CARGO_FEATURE_MUJOCO").is_some() {
        println!("cargo::rustc-link-arg-cdylib=-Wl,-rpath,$ORIGIN/../../mujoco");
    }
}
