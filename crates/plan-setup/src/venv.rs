//! The one way this xtask makes a Python environment: a venv of
//! hash-pinned wheels, rebuilt from scratch whenever its requirement files
//! change.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::process::succeed;

/// The virtual environment `dir` made by `python` with the wheels of
/// `requirements` installed: every file a complete, hash-pinned closure,
/// installed in one `pip install --require-hashes --only-binary=:all:
/// --no-deps` (so nothing outside the files is ever fetched, and a file
/// that misses a dependency fails at import, not silently at install).
/// The marker file names a checksum of the files' contents: an edited file
/// removes the venv and installs it again from nothing. Returns its Python.
pub fn pinned_venv(python: &str, dir: &str, requirements: &[&str]) -> Result<PathBuf, String> {
    let mut digest = crc32fast::Hasher::new();
    for file in requirements {
        let text = std::fs::read(file).map_err(|e| format!("{file}: {e}"))?;
        digest.update(file.as_bytes());
        digest.update(&text);
    }
    let root = Path::new(dir);
    let bin = root.join("bin/python");
    let ready = root.join(format!(".ready-{:08x}", digest.finalize()));
    if ready.exists() {
        return Ok(bin);
    }
    if root.exists() {
        eprintln!("[xtask] {dir} is out of date: making it again");
        std::fs::remove_dir_all(root).map_err(|e| format!("removing {dir}: {e}"))?;
    }
    eprintln!("[xtask] creating the Python environment {dir}");
    succeed(
        Command::new(python).args(["-m", "venv", dir]),
        &format!("this needs Python 3 with pip: `{python} -m venv`"),
    )?;
    let pip = root.join("bin/pip");
    if !pip.exists() {
        return Err(format!("this needs Python 3 with pip: {dir} has no pip"));
    }
    let mut install = Command::new(&pip);
    install.args([
        "install",
        "-q",
        "--require-hashes",
        "--only-binary=:all:",
        "--no-deps",
    ]);
    for file in requirements {
        install.args(["-r", file]);
    }
    succeed(
        &mut install,
        &format!(
            "pip install -r {} (is the Python package registry reachable?)",
            requirements.join(" -r ")
        ),
    )?;
    std::fs::write(&ready, "").map_err(|e| format!("writing {}: {e}", ready.display()))?;
    Ok(bin)
}
