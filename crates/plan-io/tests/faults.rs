//! Faults tried on model-file saves, with real processes: killed at random
//! moments, a file system that refuses to grow, two writers at once, and
//! paths that cannot be written. The previous file always survives whole,
//! and no temporary file is left behind.
//!
//! The writers are this test binary itself, run again as a child with
//! `--ignored --exact child_saver` and the job in environment variables.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;

use plan_core::{Classes, Matrix, MlpModel};
use plan_io::{ModelFile, ModelFileError, SavedModel};
use rand::{Rng, SeedableRng};

/// A model of `units` hidden units whose every weight is `tag`: big enough
/// (4 · 520 · `units` bytes) that a save takes a while, recognisable by
/// its first weight.
fn model(tag: f32, units: usize) -> ModelFile {
    let layers = vec![
        Matrix::new(units, 512, vec![tag; units * 512]).unwrap(),
        Matrix::new(2, units, vec![tag; 2 * units]).unwrap(),
    ];
    let classes = Classes::new(vec![0.into(), 1.into()]).unwrap();
    let mlp = MlpModel::new(
        layers,
        vec![plan_activations::Activation::Tanh],
        None,
        classes,
    );
    ModelFile::new(SavedModel::Mlp(mlp.unwrap()))
}

fn tag_of(file: &ModelFile) -> f32 {
    match &file.model {
        SavedModel::Mlp(m) => m.layers()[0].as_slice()[0],
        SavedModel::Plan(_) => panic!("not the test's model"),
    }
}

fn fresh_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("plan-io-faults-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn temporaries(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .filter_map(Result::ok)
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".tmp"))
        .collect()
}

/// A child process that saves the model tagged `tag` to `path`, `times`
/// times, and exits 0, or prints the error and exits 3.
fn saver(path: &Path, tag: f32, times: usize) -> Command {
    let mut c = Command::new(std::env::current_exe().unwrap());
    c.args([
        "--ignored",
        "--exact",
        "child_saver",
        "--nocapture",
        "--test-threads=1",
    ])
    .env("PLAN_FAULT_PATH", path)
    .env("PLAN_FAULT_TAG", tag.to_string())
    .env("PLAN_FAULT_TIMES", times.to_string())
    .stdout(Stdio::null())
    .stderr(Stdio::piped());
    c
}

/// Run only as a child of the tests below (it does nothing without its
/// environment variables).
#[test]
#[ignore = "a child process of the fault tests"]
fn child_saver() {
    let Ok(path) = std::env::var("PLAN_FAULT_PATH") else {
        return;
    };
    let tag: f32 = std::env::var("PLAN_FAULT_TAG").unwrap().parse().unwrap();
    let times: usize = std::env::var("PLAN_FAULT_TIMES").unwrap().parse().unwrap();
    let file = model(tag, 256);
    for _ in 0..times {
        if let Err(e) = file.save(Path::new(&path)) {
            eprintln!("save failed: {e}");
            std::process::exit(3);
        }
    }
}

#[test]
fn a_save_killed_at_any_moment_leaves_the_previous_file_whole() {
    let dir = fresh_dir("kill");
    let path = dir.join("m.plan");
    model(1.0, 256).save(&path).unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let mut killed_mid_run = 0;
    for trial in 0..60 {
        let mut child = saver(&path, 2.0 + trial as f32, 1000).spawn().unwrap();
        std::thread::sleep(Duration::from_micros(rng.random_range(0..40_000)));
        if child.try_wait().unwrap().is_none() {
            killed_mid_run += 1;
        }
        child.kill().unwrap(); // SIGKILL
        child.wait().unwrap();
        let file = ModelFile::load(&path).unwrap_or_else(|e| panic!("trial {trial}: {e}"));
        let tag = tag_of(&file);
        assert!(
            tag == 1.0 || tag == 2.0 + trial as f32,
            "trial {trial}: tag {tag}"
        );
        // A killed writer cannot clean up: its temporary may remain, but
        // it is never the model file.
        for t in temporaries(&dir) {
            std::fs::remove_file(dir.join(t)).unwrap();
        }
        model(1.0, 256).save(&path).unwrap();
    }
    assert!(
        killed_mid_run >= 50,
        "only {killed_mid_run} kills during a save loop"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
#[cfg(unix)]
fn a_file_system_that_refuses_to_grow_gives_an_error_and_keeps_the_old_file() {
    let dir = fresh_dir("full");
    let path = dir.join("m.plan");
    let small = model(1.0, 1);
    small.save(&path).unwrap();
    let before = std::fs::read(&path).unwrap();
    // A file-size limit of 64 KiB (`ulimit -f` counts 1024-byte blocks in
    // dash and bash alike here), with SIGXFSZ ignored so that the write
    // fails with EFBIG instead of killing the writer. The model is 520 KiB.
    let child = saver(&path, 5.0, 1);
    let program = child.get_program().to_string_lossy().into_owned();
    let args: Vec<String> = child
        .get_args()
        .map(|a| format!("'{}'", a.to_string_lossy()))
        .collect();
    let out = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "trap '' XFSZ; ulimit -f 64 && exec '{program}' {}",
            args.join(" ")
        ))
        .env("PLAN_FAULT_PATH", &path)
        .env("PLAN_FAULT_TAG", "5")
        .env("PLAN_FAULT_TIMES", "1")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        out.status.code(),
        Some(3),
        "the save must fail cleanly: {err}"
    );
    assert!(
        err.contains("save failed") && err.contains("m.plan"),
        "{err}"
    );
    assert_eq!(
        std::fs::read(&path).unwrap(),
        before,
        "the old file is intact"
    );
    assert!(temporaries(&dir).is_empty(), "{:?}", temporaries(&dir));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn two_writers_at_once_leave_one_of_their_files_whole() {
    let dir = fresh_dir("race");
    let path = dir.join("m.plan");
    for round in 0..100 {
        let mut a = saver(&path, 10.0, 1).spawn().unwrap();
        let mut b = saver(&path, 20.0, 1).spawn().unwrap();
        assert!(a.wait().unwrap().success() && b.wait().unwrap().success());
        let tag = tag_of(&ModelFile::load(&path).unwrap());
        assert!(tag == 10.0 || tag == 20.0, "round {round}: {tag}");
        assert!(temporaries(&dir).is_empty());
    }
    // And two threads of one process.
    std::thread::scope(|s| {
        for tag in [30.0, 40.0] {
            let path = &path;
            s.spawn(move || {
                for _ in 0..20 {
                    model(tag, 16).save(path).unwrap();
                }
            });
        }
    });
    let tag = tag_of(&ModelFile::load(&path).unwrap());
    assert!(tag == 30.0 || tag == 40.0);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn paths_that_cannot_be_written_are_clear_errors() {
    let dir = fresh_dir("paths");
    let file = model(1.0, 1);
    let says = |path: &Path, what: &str| match file.save(path) {
        Err(e @ ModelFileError::Io { .. }) => {
            let text = e.to_string();
            assert!(
                text.contains(&path.display().to_string()) && text.contains(what),
                "{text}"
            );
        }
        other => panic!("{}: expected an I/O error, got {other:?}", path.display()),
    };
    // A folder where the file should be.
    std::fs::create_dir(dir.join("taken.plan")).unwrap();
    says(&dir.join("taken.plan"), "folder");
    // A folder that does not exist.
    says(&dir.join("absent/m.plan"), "No such file");
    // A folder nobody may write into, root included (the test may run as
    // root, which file permissions do not stop): /proc.
    says(Path::new("/proc/plan-io-fault-test.plan"), "");
    #[cfg(unix)]
    {
        // A symbolic link to nothing.
        std::os::unix::fs::symlink(dir.join("nowhere.plan"), dir.join("dangling.plan")).unwrap();
        says(&dir.join("dangling.plan"), "does not exist");
        // A symbolic link to a model is written through, the link kept.
        file.save(&dir.join("real.plan")).unwrap();
        std::os::unix::fs::symlink(dir.join("real.plan"), dir.join("link.plan")).unwrap();
        model(2.0, 1).save(&dir.join("link.plan")).unwrap();
        assert!(
            std::fs::symlink_metadata(dir.join("link.plan"))
                .unwrap()
                .file_type()
                .is_symlink()
        );
        assert_eq!(
            tag_of(&ModelFile::load(&dir.join("real.plan")).unwrap()),
            2.0
        );
    }
    assert!(temporaries(&dir).is_empty());
    std::fs::remove_dir_all(&dir).unwrap();
}
