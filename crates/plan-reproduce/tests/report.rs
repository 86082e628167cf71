//! The report's files and the checks CI makes of them: a report written
//! is one `check` accepts, and each thing `check` exists for (a missing
//! row, a row that had to run and did not, a skipped row without its
//! reason) is an error that names it.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::PathBuf;

use plan_reproduce::control::ControlEntry;
use plan_reproduce::native::run_or_skip;
use plan_reproduce::report::{self, AccuracySummary, Entry};
use plan_reproduce::{ReproduceError, box2d, mujoco};

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("plan-reproduce-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn entry(id: &str, accuracies: &[f64]) -> Entry {
    Entry {
        id: id.into(),
        dataset: "iris".into(),
        method: "PLAN".into(),
        paper: None,
        accuracy: AccuracySummary::of(accuracies),
        seconds: 0.1,
        figures: Vec::new(),
        note: None,
    }
}

fn ids(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| (*s).to_owned()).collect()
}

#[test]
fn a_written_report_passes_its_check_and_each_fault_is_named() {
    let dir = temp("check");
    let native: Vec<ControlEntry> = run_or_skip(
        &box2d::EXPERIMENTS,
        Err("no Box2D here".into()),
        (1, true),
        &dir,
    )
    .unwrap();
    let paper_only = Entry {
        note: Some("the paper's row".into()),
        ..entry("paper-only", &[])
    };
    let entries = [entry("iris-plan", &[0.9, 1.0]), paper_only];
    report::write(&dir, &entries, &native).unwrap();
    let path = dir.join("report.json");
    assert!(dir.join("report.md").is_file());
    report::check(
        &path,
        &ids(&["iris-plan", "control-lunarlander-plan"]),
        &ids(&["iris-plan"]),
    )
    .unwrap();
    let err = |ids_: &[&str], ran: &[&str]| match report::check(&path, &ids(ids_), &ids(ran)) {
        Err(ReproduceError::Check { reason, .. }) => reason,
        other => panic!("{other:?}"),
    };
    assert!(err(&["iris-plan", "nowhere"], &[]).contains("nowhere"));
    assert!(err(&[], &["paper-only"]).contains("paper-only"));
    assert!(err(&[], &["control-lunarlander-plan"]).contains("control-lunarlander-plan"));
    // A row without runs must say why.
    let silent = entry("silent", &[]);
    report::write(&dir, &[silent], &[]).unwrap();
    assert!(err(&[], &[]).contains("silent"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn without_an_engine_every_native_row_is_reported_skipped_with_the_reason() {
    let dir = temp("skipped");
    for rows in [&mujoco::EXPERIMENTS[..], &box2d::EXPERIMENTS[..]] {
        let entries =
            run_or_skip(rows, Err("MuJoCo is not set up".into()), (3, false), &dir).unwrap();
        assert_eq!(entries.len(), rows.len());
        for (e, row) in entries.iter().zip(rows) {
            assert_eq!(e.id, row.id);
            assert!(e.runs.is_empty() && e.figures.is_empty());
            assert!(
                e.note
                    .as_deref()
                    .is_some_and(|n| n.contains("MuJoCo is not set up"))
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn every_row_of_our_default_ene_has_the_paper_s_row_beside_it() {
    let rows: Vec<_> = mujoco::EXPERIMENTS
        .iter()
        .chain(&box2d::EXPERIMENTS)
        .collect();
    for ours in rows
        .iter()
        .filter(|e| e.strategy == plan_reproduce::native::OURS)
    {
        let paper_id = ours.id.strip_suffix("-ours").unwrap();
        let paper = rows.iter().find(|e| e.id == paper_id).unwrap();
        assert_eq!(paper.strategy, plan_reproduce::native::PAPER);
        assert_eq!(
            (
                paper.task,
                paper.population,
                paper.episodes,
                paper.generations
            ),
            (ours.task, ours.population, ours.episodes, ours.generations),
            "{}",
            ours.id
        );
    }
}
