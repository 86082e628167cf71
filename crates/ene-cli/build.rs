//! With the `mujoco` feature, bakes the directory of MuJoCo's shared
//! library (`MUJOCO_DYNAMIC_LINK_DIR`, set by `.cargo/config.toml` to
//! `target/mujoco/lib`) into the `ene` binary, its tests and doctests as
//! an rpath, as ene-mujoco's build script does for its own: a link
//! argument of a dependency's build script does not reach this crate's
//! targets.

fn main() {
    println!("cargo::rerun-if-env-changed=MUJOCO_DYNAMIC_LINK_DIR");
    if std::env::var_os("CARGO_FEATURE_MUJOCO").is_none() {
        return;
    }
    if let Some(dir) = std::env::var_os("MUJOCO_DYNAMIC_LINK_DIR") {
        println!("cargo::rustc-link-arg=-Wl,-rpath,{}", dir.to_string_lossy());
    }
}
