//! The report: one row per experiment, as a Markdown table and as JSON.

use std::fmt::Write as _;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::control::{ControlEntry, RunSummary};
use crate::error::ReproduceError;

/// Accuracy over the runs of one experiment.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct AccuracySummary {
    /// Mean accuracy.
    pub mean: f64,
    /// Lowest.
    pub min: f64,
    /// Highest.
    pub max: f64,
    /// Runs (0 for a row of the paper only, or skipped).
    pub runs: usize,
}

impl AccuracySummary {
    /// Mean, min and max of `values` (all 0 when there are none).
    pub fn of(values: &[f64]) -> Self {
        if values.is_empty() {
            return Self {
                mean: 0.0,
                min: 0.0,
                max: 0.0,
                runs: 0,
            };
        }
        Self {
            mean: values.iter().sum::<f64>() / values.len() as f64,
            min: values.iter().copied().fold(f64::INFINITY, f64::min),
            max: values.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            runs: values.len(),
        }
    }
}

/// One experiment's result.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Entry {
    /// The row's id.
    pub id: String,
    /// The data set.
    pub dataset: String,
    /// What ran.
    pub method: String,
    /// The paper's figure, when it gives one.
    pub paper: Option<f64>,
    /// Test accuracy over the runs.
    pub accuracy: AccuracySummary,
    /// Mean seconds per run (fit and predict).
    pub seconds: f64,
    /// The figures it is drawn in.
    pub figures: Vec<String>,
    /// Why a row has no runs, or a remark on it.
    pub note: Option<String>,
}

/// The Markdown table of all entries.
pub fn markdown(entries: &[Entry]) -> String {
    let mut s = String::from(
        "| experiment | dataset | method | paper | accuracy mean | min | max | runs | seconds/run | note |\n\
         |---|---|---|---|---|---|---|---|---|---|\n",
    );
    for e in entries {
        let paper = e.paper.map_or("—".to_owned(), |p| format!("{p:.4}"));
        let a = &e.accuracy;
        let note = e.note.as_deref().unwrap_or("");
        if a.runs == 0 {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {paper} | — | — | — | 0 | — | {note} |",
                e.id, e.dataset, e.method
            );
            continue;
        }
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {:.4} | {:.4} | {:.4} | {} | {:.4} | {} |",
            e.id, e.dataset, e.method, paper, a.mean, a.min, a.max, a.runs, e.seconds, note
        );
    }
    s
}

/// Writes `report.md` and `report.json` into `dir`, each atomically
/// (a temporary file renamed into place).
pub fn write(
    dir: &Path,
    entries: &[Entry],
    control: &[ControlEntry],
) -> Result<(), ReproduceError> {
    let file = |path: &Path, e: &dyn std::fmt::Display| ReproduceError::File {
        path: path.to_path_buf(),
        reason: e.to_string(),
    };
    std::fs::create_dir_all(dir).map_err(|e| file(dir, &e))?;
    let json = serde_json::to_string_pretty(&Report {
        experiments: entries.to_vec(),
        control: control.to_vec(),
    })
    .map_err(|e| file(&dir.join("report.json"), &e))?;
    let mut md = format!(
        "# reproduce-paper report\n\n{}\n## Control\n\n{}",
        markdown(entries),
        control_markdown(control)
    );
    let mut figures: Vec<&str> = entries
        .iter()
        .flat_map(|e| e.figures.iter())
        .chain(control.iter().flat_map(|e| e.figures.iter()))
        .map(String::as_str)
        .collect();
    figures.sort_unstable();
    figures.dedup();
    if !figures.is_empty() {
        md.push_str("\n## Figures\n\n");
        for f in figures {
            let _ = writeln!(md, "![{f}]({f})\n");
        }
    }
    for (name, text) in [("report.json", json), ("report.md", md)] {
        let path = dir.join(name);
        plan_io::write_atomic(&path, text.as_bytes()).map_err(|e| file(&path, &e))?;
    }
    Ok(())
}

/// The JSON document: `{"experiments": [...], "control": [...]}`.
#[derive(Debug, Serialize, Deserialize)]
struct Report {
    experiments: Vec<Entry>,
    control: Vec<ControlEntry>,
}

/// The Markdown table of the control runs: how many solved, and when.
pub fn control_markdown(control: &[ControlEntry]) -> String {
    let mut s = String::from(
        "Solved: the best genome of a generation reaches the threshold as its mean return over \
         10 held-out episodes. Generation and seconds are medians over the solved runs; seconds \
         are wall-clock, all threads, held-out evaluations included.\n\n\
         | experiment | environment | method | budget | threshold | solved | generation | seconds | best held-out return (mean) | note |\n\
         |---|---|---|---|---|---|---|---|---|---|\n",
    );
    for e in control {
        let show =
            |v: Option<f64>, digits: usize| v.map_or("—".to_owned(), |v| format!("{v:.digits$}"));
        let summary = RunSummary::of(&e.runs);
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {}/{} | {} | {} | {} | {} |",
            e.id,
            e.environment,
            e.method,
            e.budget,
            show(e.threshold, 1),
            summary.solved,
            summary.runs,
            show(summary.median_generation_to_solve, 0),
            show(summary.median_seconds_to_solve, 3),
            show((summary.runs > 0).then_some(summary.mean_best_held_out), 1),
            e.note.as_deref().unwrap_or("")
        );
    }
    s
}

/// Parses `path` as a report (every field of every entry must be present)
/// and checks that each of `ids` is among its experiments, and that each
/// of `ran` is among them with runs (not skipped).
pub fn check(path: &Path, ids: &[String], ran: &[String]) -> Result<(), ReproduceError> {
    checked(path, ids, ran).map_err(|reason| ReproduceError::Check {
        path: path.to_path_buf(),
        reason,
    })
}

fn checked(path: &Path, ids: &[String], ran: &[String]) -> Result<(), String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let report: Report =
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    let missing: Vec<&String> = ids
        .iter()
        .filter(|id| {
            !report.experiments.iter().any(|e| &e.id == *id)
                && !report.control.iter().any(|e| &e.id == *id)
        })
        .collect();
    if !missing.is_empty() {
        return Err(format!("{} lacks experiments {missing:?}", path.display()));
    }
    let dir = path.parent().unwrap_or_else(|| Path::new("."));
    let listed = report
        .experiments
        .iter()
        .map(|e| (&e.id, &e.figures))
        .chain(report.control.iter().map(|e| (&e.id, &e.figures)));
    for (id, figures) in listed {
        if let Some(f) = figures.iter().find(|f| !dir.join(f).is_file()) {
            return Err(format!(
                "{}: experiment {id} lists figure {f}, which is not there",
                path.display()
            ));
        }
    }
    // A control row without runs must say why (MuJoCo not set up).
    if let Some(bad) = report
        .control
        .iter()
        .find(|e| e.runs.is_empty() && e.note.is_none())
    {
        return Err(format!(
            "{}: control experiment {} has no runs and no note",
            path.display(),
            bad.id
        ));
    }
    let skipped: Vec<&String> = ran
        .iter()
        .filter(|id| {
            !report
                .control
                .iter()
                .any(|e| &e.id == *id && !e.runs.is_empty())
                && !report
                    .experiments
                    .iter()
                    .any(|e| &e.id == *id && e.accuracy.runs > 0)
        })
        .collect();
    if !skipped.is_empty() {
        return Err(format!(
            "{}: experiments {skipped:?} must have run but did not",
            path.display()
        ));
    }
    // A row without runs must say why (data not found, paper-only row).
    if let Some(bad) = report
        .experiments
        .iter()
        .find(|e| e.accuracy.runs == 0 && e.note.is_none())
    {
        return Err(format!(
            "{}: experiment {} has no runs and no note",
            path.display(),
            bad.id
        ));
    }
    let skipped = report
        .experiments
        .iter()
        .filter(|e| e.accuracy.runs == 0)
        .count();
    if skipped > 0 {
        println!(
            "{}: {skipped} experiments without runs (see their notes)",
            path.display()
        );
    }
    println!(
        "{}: {} experiments, all {} required present",
        path.display(),
        report.experiments.len() + report.control.len(),
        ids.len()
    );
    Ok(())
}
