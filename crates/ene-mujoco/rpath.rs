// The build script of ene-mujoco and of ene-cli (each `include!`s it: a
// link argument of a dependency's build script does not reach another
// crate's targets). With the `mujoco` feature, it bakes the directory of
// MuJoCo's shared library (the `MUJOCO_DYNAMIC_LINK_DIR` that mujoco-rs
// links against, set by `.cargo/config.toml` to `target/mujoco/lib`) into
// the crate's tests, doctests, examples and binaries as an rpath, so they
// start without `LD_LIBRARY_PATH`.

fn main() {
    println!("cargo::rerun-if-env-changed=MUJOCO_DYNAMIC_LINK_DIR");
    if std::env::var_os("CARGO_FEATURE_MUJOCO").is_none() {
        return;
    }
    if let Some(dir) = std::env::var_os("MUJOCO_DYNAMIC_LINK_DIR") {
        println!("cargo::rustc-link-arg=-Wl,-rpath,{}", dir.to_string_lossy());
    }
}
