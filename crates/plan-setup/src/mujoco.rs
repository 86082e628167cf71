//! `setup-mujoco`: MuJoCo 3.17.0's shared library and gymnasium 1.4.0's
//! model files, taken from their wheels on the Python package registry
//! (downloaded by pip, hashes checked here) into `target/mujoco/`, once.
//! Nothing of either is committed.

use std::fs;
use std::path::{Path, PathBuf};

use crate::native_crate::NativeCrate;
use crate::wheels::{self, Wheel};

/// Where everything goes (ene-mujoco's `setup_dir` default).
pub const DIR: &str = "target/mujoco";

const LIBRARY: &str = "libmujoco.so.3.17.0";

const WHEELS: [Wheel; 2] = [
    Wheel {
        requirement: "mujoco==3.17.0",
        file: "mujoco-3.17.0-cp311-cp311-manylinux_2_27_x86_64.manylinux_2_28_x86_64.whl",
        sha256: "d66928d86a2d1b601bbaa4dc11db50214d17d5301bb8afd84721313b67ff0874",
        members: &[("mujoco/libmujoco.so.3.17.0", "lib/libmujoco.so.3.17.0")],
    },
    Wheel {
        requirement: "gymnasium==1.4.0",
        file: "gymnasium-1.4.0-py3-none-any.whl",
        sha256: "1cb947c59e7c72d8eabb2c2274c00cd20948e69f8452a9ef4092223be24fdf0e",
        members: &[
            (
                "gymnasium/envs/mujoco/assets/half_cheetah.xml",
                "assets/half_cheetah.xml",
            ),
            (
                "gymnasium/envs/mujoco/assets/pusher_v5.xml",
                "assets/pusher_v5.xml",
            ),
            (
                "gymnasium/envs/mujoco/assets/humanoid.xml",
                "assets/humanoid.xml",
            ),
        ],
    },
];

/// Runs the setup if it has not run; returns the setup directory, or why
/// it cannot run here and how to fix that.
pub fn ensure(python: &str) -> Result<PathBuf, String> {
    let dir = Path::new(DIR);
    let ready = dir.join("READY");
    if fs::read_to_string(&ready).is_ok_and(|s| s == wheels::stamp(&WHEELS)) {
        return Ok(absolute(dir));
    }
    if !cfg!(all(target_os = "linux", target_arch = "x86_64")) {
        return Err("MuJoCo's library is taken from its manylinux x86_64 wheel, and this is not x86_64 Linux".into());
    }
    crate::wheels::fetch(python, &WHEELS, dir, "setup-mujoco")?;
    // mujoco-rs links `-lmujoco`: the unversioned name, as a link.
    let link = dir.join("lib/libmujoco.so");
    let _ = fs::remove_file(&link);
    std::os::unix::fs::symlink(LIBRARY, &link)
        .map_err(|e| format!("linking {}: {e}", link.display()))?;
    fs::write(&ready, wheels::stamp(&WHEELS))
        .map_err(|e| format!("writing {}: {e}", ready.display()))?;
    eprintln!(
        "[setup-mujoco] MuJoCo 3.17.0 and gymnasium 1.4.0's model files are in {}",
        dir.display()
    );
    Ok(absolute(dir))
}

fn absolute(dir: &Path) -> PathBuf {
    std::path::absolute(dir).unwrap_or_else(|_| dir.to_path_buf())
}

/// ene-mujoco with MuJoCo linked against the setup in `dir` (its library
/// to link, its model files to load).
pub fn native(dir: &Path) -> NativeCrate {
    NativeCrate {
        package: "ene-mujoco",
        feature: "mujoco",
        env: vec![
            ("MUJOCO_DYNAMIC_LINK_DIR", dir.join("lib")),
            ("ENE_MUJOCO_DIR", dir.to_path_buf()),
        ],
        hint: "",
    }
}

/// `test-mujoco`: the setup, then ene-mujoco's tests with MuJoCo linked,
/// told that skipping is a failure.
pub fn test(python: &str) -> Result<(), String> {
    native(&ensure(python)?).test()
}
