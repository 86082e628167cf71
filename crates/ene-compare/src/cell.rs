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

use serde::{Deserialize, Serialize};

use crate::error::CompareError;
use crate::run::{Point, Run};
use crate::seeds::Seeds;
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
    /// Cells from before there was a first seed ran from 0.
    #[serde(default)]
    first_seed: u64,
}

#[derive(Serialize, Deserialize)]
struct StoredRun {
    seed: u64,
    seconds: f64,
    curve: Vec<Point>,
}

impl Cells {
    /// Cells under `dir`, valid for the code `fingerprint` names (see
    /// `plan_setup::code_fingerprint`, which xtask hands in).
    pub fn new(dir: impl Into<PathBuf>, fingerprint: impl Into<String>) -> Self {
        Self {
            dir: dir.into(),
            fingerprint: fingerprint.into(),
        }
    }

    fn path(&self, task: &Task, strategy: Strategy) -> PathBuf {
        self.dir.join(format!("{}.{}.json", task.id, strategy.id()))
    }

    fn stamp(&self, task: &Task, strategy: Strategy, seeds: Seeds) -> Stamp {
        Stamp {
            fingerprint: self.fingerprint.clone(),
            task: format!("{task:?}"),
            strategy: format!("{strategy:?}"),
            seeds: seeds.count(),
            first_seed: seeds.first(),
        }
    }

    /// The runs of a stored cell for exactly this task, strategy, seeds
    /// and code; `None` when there is none (or another one).
    pub(crate) fn load(
        &self,
        task: &Task,
        strategy: Strategy,
        seeds: Seeds,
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
        seeds: Seeds,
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
        let two = Seeds::new(0, 2).unwrap();
        let runs: Vec<Run> = two
            .range()
            .map(|s| run(&iris, Strategy::Cmaes, s).unwrap())
            .collect();
        let cells = Cells::new(&dir, "code-a");
        assert!(cells.load(&iris, Strategy::Cmaes, two).unwrap().is_none());
        cells.store(&iris, Strategy::Cmaes, two, &runs).unwrap();
        let back = cells.load(&iris, Strategy::Cmaes, two).unwrap().unwrap();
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
                .load(&iris, Strategy::Cmaes, two)
                .unwrap()
                .is_none()
        );
        for other in [Seeds::new(0, 3).unwrap(), Seeds::new(1, 2).unwrap()] {
            assert!(cells.load(&iris, Strategy::Cmaes, other).unwrap().is_none());
        }
        let full = TASKS.iter().find(|t| t.id == "iris").unwrap();
        assert!(cells.load(full, Strategy::Cmaes, two).unwrap().is_none());
        // A cell edited by hand is an error that names it.
        std::fs::write(cells.path(&iris, Strategy::Cmaes), "{").unwrap();
        let e = cells
            .load(&iris, Strategy::Cmaes, two)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("iris.cmaes.json") && e.contains("delete it"),
            "{e}"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
