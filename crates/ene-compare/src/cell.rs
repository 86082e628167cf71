//! A comparison's finished cells (one task, one strategy, all its seeds)
//! on disk, so a comparison that is stopped picks up where it was: the
//! full run takes hours, longer than a session or a laptop's battery.
//!
//! A cell is stamped with a fingerprint of the code that ran it and the
//! whole configuration of its task, strategy and seeds. Runs are
//! deterministic for a seed, so a cell whose stamp matches is exactly what
//! running it again would give; any other cell is run again and
//! overwritten.

use std::path::{Path, PathBuf};
use std::process::Command;

use serde::{Deserialize, Serialize};

use crate::error::CompareError;
use crate::run::{Point, Run};
use crate::strategy::Strategy;
use crate::task::Task;

/// Where the cells of a comparison are kept, and the code they must come
/// from.
#[derive(Debug, Clone)]
pub struct Cells {
    dir: PathBuf,
    fingerprint: String,
}

/// What a cell holds: its stamp and each seed's curve.
#[derive(Serialize, Deserialize)]
struct Cell {
    stamp: Stamp,
    runs: Vec<StoredRun>,
}

#[derive(Serialize, Deserialize, PartialEq, Debug)]
struct Stamp {
    fingerprint: String,
    /// The task's whole configuration (its `Debug` form: budget,
    /// population, data, threshold).
    task: String,
    strategy: String,
    seeds: u64,
}

#[derive(Serialize, Deserialize)]
struct StoredRun {
    seed: u64,
    seconds: f64,
    curve: Vec<Point>,
}

impl Cells {
    /// Cells under `dir`, valid for the code `fingerprint` names (see
    /// [`code_fingerprint`]).
    pub fn new(dir: impl Into<PathBuf>, fingerprint: impl Into<String>) -> Self {
        Self {
            dir: dir.into(),
            fingerprint: fingerprint.into(),
        }
    }

    fn path(&self, task: &Task, strategy: Strategy) -> PathBuf {
        self.dir.join(format!("{}.{}.json", task.id, strategy.id()))
    }

    fn stamp(&self, task: &Task, strategy: Strategy, seeds: u64) -> Stamp {
        Stamp {
            fingerprint: self.fingerprint.clone(),
            task: format!("{task:?}"),
            strategy: format!("{strategy:?}"),
            seeds,
        }
    }

    /// The runs of a stored cell for exactly this task, strategy, seeds
    /// and code; `None` when there is none (or another one).
    pub(crate) fn load(
        &self,
        task: &Task,
        strategy: Strategy,
        seeds: u64,
    ) -> Result<Option<Vec<Run>>, CompareError> {
        let path = self.path(task, strategy);
        let text = match std::fs::read_to_string(&path) {
            Ok(text) => text,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(e) => return Err(unreadable(&path, e)),
        };
        // Cells are written atomically, so one that does not parse was
        // edited by hand: say so rather than run it again unseen.
        let cell: Cell = serde_json::from_str(&text).map_err(|e| unreadable(&path, e))?;
        if cell.stamp != self.stamp(task, strategy, seeds) {
            return Ok(None);
        }
        let threshold = task.threshold();
        Ok(Some(
            cell.runs
                .into_iter()
                .map(|r| Run::of(r.seed, r.curve, threshold, r.seconds))
                .collect(),
        ))
    }

    /// Stores a finished cell, atomically.
    pub(crate) fn store(
        &self,
        task: &Task,
        strategy: Strategy,
        seeds: u64,
        runs: &[Run],
    ) -> Result<(), CompareError> {
        let path = self.path(task, strategy);
        let write = |reason: String| CompareError::Write {
            path: path.clone(),
            reason,
        };
        std::fs::create_dir_all(&self.dir).map_err(|e| write(e.to_string()))?;
        let cell = Cell {
            stamp: self.stamp(task, strategy, seeds),
            runs: runs
                .iter()
                .map(|r| StoredRun {
                    seed: r.seed,
                    seconds: r.seconds,
                    curve: r.curve.clone(),
                })
                .collect(),
        };
        let json = serde_json::to_string(&cell).map_err(|e| write(e.to_string()))?;
        plan_io::write_atomic(&path, json.as_bytes()).map_err(|e| write(e.to_string()))
    }
}

fn unreadable(path: &Path, e: impl std::fmt::Display) -> CompareError {
    CompareError::Run {
        what: format!("the stored cell {}", path.display()),
        reason: format!("{e}; delete it to run that cell again"),
    }
}

/// The paths whose content decides a comparison's results: the code, the
/// xtask that builds `ene` for the native tasks, the pinned dependencies.
const CODE: [&str; 4] = ["crates", "xtask", "Cargo.toml", "Cargo.lock"];

/// A fingerprint of the code in the git checkout at `root`: the git
/// hashes of its committed crates, xtask and manifests. An `Err` says why
/// there is none (not a checkout, no git, or uncommitted changes there,
/// which a hash of the commit would not show).
pub fn code_fingerprint(root: &Path) -> Result<String, String> {
    let git = |args: &[&str]| -> Result<String, String> {
        let out = Command::new("git")
            .arg("-C")
            .arg(root)
            .args(args)
            .output()
            .map_err(|e| format!("git could not run: {e}"))?;
        if !out.status.success() {
            return Err(format!(
                "git {}: {}",
                args.join(" "),
                String::from_utf8_lossy(&out.stderr).trim()
            ));
        }
        Ok(String::from_utf8_lossy(&out.stdout).trim().to_owned())
    };
    let mut status = vec!["status", "--porcelain", "--"];
    status.extend(CODE);
    let changed = git(&status)?;
    if !changed.is_empty() {
        let first = changed.lines().next().unwrap_or_default();
        return Err(format!("uncommitted changes in the code ({first} …)"));
    }
    let revs: Vec<String> = CODE.iter().map(|p| format!("HEAD:{p}")).collect();
    let mut parse = vec!["rev-parse"];
    parse.extend(revs.iter().map(String::as_str));
    Ok(git(&parse)?
        .split_whitespace()
        .collect::<Vec<_>>()
        .join("-"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::run;
    use crate::task::TASKS;

    fn scratch(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("ene-compare-cells-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn a_stored_cell_gives_back_its_runs_only_for_the_same_code_task_strategy_and_seeds() {
        let dir = scratch("stamp");
        let iris = TASKS.iter().find(|t| t.id == "iris").unwrap().quick();
        let runs: Vec<Run> = (0..2)
            .map(|s| run(&iris, Strategy::Cmaes, s).unwrap())
            .collect();
        let cells = Cells::new(&dir, "code-a");
        assert!(cells.load(&iris, Strategy::Cmaes, 2).unwrap().is_none());
        cells.store(&iris, Strategy::Cmaes, 2, &runs).unwrap();
        let back = cells.load(&iris, Strategy::Cmaes, 2).unwrap().unwrap();
        assert_eq!(back.len(), 2);
        for (a, b) in runs.iter().zip(&back) {
            assert_eq!(
                (a.seed, a.score, a.evaluations),
                (b.seed, b.score, b.evaluations)
            );
            assert_eq!(a.curve.len(), b.curve.len());
            assert_eq!(a.reached.map(|p| p.score), b.reached.map(|p| p.score));
        }
        // Other code, other seeds, another budget: not this cell.
        assert!(
            Cells::new(&dir, "code-b")
                .load(&iris, Strategy::Cmaes, 2)
                .unwrap()
                .is_none()
        );
        assert!(cells.load(&iris, Strategy::Cmaes, 3).unwrap().is_none());
        let full = TASKS.iter().find(|t| t.id == "iris").unwrap();
        assert!(cells.load(full, Strategy::Cmaes, 2).unwrap().is_none());
        // A cell edited by hand is an error that names it.
        std::fs::write(cells.path(&iris, Strategy::Cmaes), "{").unwrap();
        let e = cells
            .load(&iris, Strategy::Cmaes, 2)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("iris.cmaes.json") && e.contains("delete it"),
            "{e}"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn the_fingerprint_follows_the_committed_code_and_refuses_uncommitted_changes() {
        let dir = scratch("git");
        std::fs::create_dir_all(dir.join("crates")).unwrap();
        std::fs::create_dir_all(dir.join("xtask")).unwrap();
        for (file, text) in [
            ("crates/a.rs", "a"),
            ("xtask/b.rs", "b"),
            ("Cargo.toml", "t"),
            ("Cargo.lock", "l"),
            ("README.md", "r"),
        ] {
            std::fs::write(dir.join(file), text).unwrap();
        }
        let git = |args: &[&str]| {
            let ok = Command::new("git")
                .arg("-C")
                .arg(&dir)
                .args(["-c", "user.name=t", "-c", "user.email=t@t"])
                .args(args)
                .output()
                .unwrap()
                .status
                .success();
            assert!(ok, "git {args:?}");
        };
        git(&["init", "-q"]);
        git(&["add", "."]);
        git(&["commit", "-q", "-m", "one"]);
        let first = code_fingerprint(&dir).unwrap();
        // Docs are not code: a commit of them keeps the fingerprint.
        std::fs::write(dir.join("README.md"), "r2").unwrap();
        git(&["commit", "-q", "-am", "docs"]);
        assert_eq!(code_fingerprint(&dir).unwrap(), first);
        std::fs::write(dir.join("crates/a.rs"), "a2").unwrap();
        let e = code_fingerprint(&dir).unwrap_err();
        assert!(
            e.contains("uncommitted") && e.contains("crates/a.rs"),
            "{e}"
        );
        git(&["commit", "-q", "-am", "code"]);
        assert_ne!(code_fingerprint(&dir).unwrap(), first);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_folder_outside_git_has_no_fingerprint_and_says_why() {
        let dir = scratch("nogit");
        std::fs::create_dir_all(&dir).unwrap();
        let e = code_fingerprint(&dir).unwrap_err();
        assert!(e.contains("git"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
