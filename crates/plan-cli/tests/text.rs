//! The `plan` binary on documents: a CSV text column and a folder of one
//! sub-folder per class, fitted, evaluated, predicted and explained, and
//! the errors of text input.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};
use std::process::Output;

mod common;

use common::{plan, stdout};

/// The one error line of a failed run.
fn error(o: &Output) -> String {
    assert!(
        !o.status.success(),
        "succeeded: {}",
        String::from_utf8_lossy(&o.stdout)
    );
    let err = String::from_utf8(o.stderr.clone()).unwrap();
    assert_eq!(err.trim_end().lines().count(), 1, "not one line: {err}");
    err
}

const SPORT: [&str; 6] = ["goal", "match", "striker", "league", "keeper", "score"];
const POLITICS: [&str; 6] = ["vote", "senate", "budget", "minister", "election", "law"];
const SHARED: [&str; 4] = ["the", "a", "today", "after"];

/// Sentence `i` of a class: three of its words and two shared ones.
fn sentence(words: &[&str; 6], i: usize) -> String {
    format!(
        "{} {} {} {}, {}",
        SHARED[i % 4],
        words[i % 6],
        words[(i * 5 + 1) % 6],
        SHARED[(i + 1) % 4],
        words[(i * 7 + 2) % 6]
    )
}

fn fresh(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("plan-cli-text-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// 40 sentences per class as a CSV (`text`, `topic`), quoted as CSV
/// writers quote a cell with a comma.
fn corpus_csv(dir: &Path) {
    let mut s = String::from("id,text,topic\n");
    for i in 0..40 {
        s.push_str(&format!("{i},\"{}\",sport\n", sentence(&SPORT, i)));
        s.push_str(&format!(
            "{},\"{}\",politics\n",
            i + 40,
            sentence(&POLITICS, i)
        ));
    }
    std::fs::write(dir.join("train.csv"), s).unwrap();
}

/// `plan fit` on `data`, labels in `topic`, into `out`, with `extra`
/// options.
fn fit(dir: &Path, data: &str, out: &str, extra: &[&str]) -> Output {
    let mut args = vec!["fit", "--data", data, "--target", "topic", "--out", out];
    args.extend_from_slice(extra);
    plan(&args, dir)
}

#[test]
fn a_text_column_fits_evaluates_predicts_and_explains() {
    let dir = fresh("csv");
    corpus_csv(&dir);
    let out = stdout(&fit(
        &dir,
        "train.csv",
        "m.plan",
        &["--text", "text", "--test-fraction", "0.25"],
    ));
    assert!(out.contains("PLAN on text, 2 classes × 15 terms"), "{out}");
    assert!(
        out.contains("test  accuracy: 1.0000 (20 documents)"),
        "{out}"
    );

    let out = stdout(&plan(
        &["evaluate", "--model", "m.plan", "--data", "train.csv"],
        &dir,
    ));
    assert!(out.starts_with("accuracy 1.0000"), "{out}");

    std::fs::write(
        dir.join("new.csv"),
        "text\n\"what a goal by the keeper\"\n\"the senate passed the budget\"\n\"\"\n",
    )
    .unwrap();
    let out = stdout(&plan(
        &["predict", "--model", "m.plan", "--data", "new.csv"],
        &dir,
    ));
    let predicted: Vec<&str> = out
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(out.lines().next().unwrap(), "predicted,p_politics,p_sport");
    // An empty document has none of the terms: it is predicted, not refused.
    assert_eq!(predicted.len(), 3);
    assert_eq!(predicted[..2], ["sport", "politics"]);

    let out = stdout(&plan(
        &[
            "explain",
            "--model",
            "m.plan",
            "--top",
            "6",
            "--png",
            "words.png",
        ],
        &dir,
    ));
    let (politics, sport) = out.split_once("class sport").unwrap();
    for w in POLITICS {
        assert!(politics.contains(w) && !sport.contains(w), "{w}: {out}");
    }
    for w in SPORT {
        assert!(sport.contains(w), "{w}: {out}");
    }
    assert!(
        std::fs::read(dir.join("words.png"))
            .unwrap()
            .starts_with(b"\x89PNG")
    );

    // The selection keeps k features and the model reads only those.
    let out = stdout(&fit(
        &dir,
        "train.csv",
        "k.plan",
        &[
            "--text",
            "text",
            "--select",
            "4",
            "--ngrams",
            "2",
            "--sublinear-tf",
        ],
    ));
    assert!(out.contains("4 selected by chi²"), "{out}");
    // ENE searches the activations of the sparse fit.
    let out = stdout(&fit(
        &dir,
        "train.csv",
        "e.plan",
        &[
            "--text",
            "text",
            "--mode",
            "activations",
            "--generations",
            "3",
            "--quiet",
        ],
    ));
    assert!(out.is_empty(), "{out}");
    let out = stdout(&plan(&["inspect", "e.plan"], &dir));
    assert!(out.contains("mode activations, 3 generations"), "{out}");
    let out = stdout(&plan(&["inspect", "k.plan"], &dir));
    assert!(
        out.contains("(runs of 1 to 2 words, lower-cased, 1 + ln(count)), 4 selected by chi²"),
        "{out}"
    );
}

#[test]
fn a_folder_of_class_folders_fits_and_predicts_its_files() {
    let dir = fresh("folder");
    for (class, words) in [("sport", &SPORT), ("politics", &POLITICS)] {
        std::fs::create_dir_all(dir.join("train").join(class)).unwrap();
        for i in 0..20 {
            let path = dir.join("train").join(class).join(format!("{i:02}.txt"));
            std::fs::write(path, sentence(words, i)).unwrap();
        }
    }
    // One class of a single document is a class like the others.
    std::fs::create_dir_all(dir.join("train/weather")).unwrap();
    std::fs::write(dir.join("train/weather/only.txt"), "rain and wind and snow").unwrap();
    std::fs::write(dir.join("train/.hidden"), "not a document").unwrap();
    let out = stdout(&plan(&["fit", "--data", "train", "--out", "f.plan"], &dir));
    assert!(out.contains("3 classes"), "{out}");
    assert!(
        out.contains("train accuracy: 1.0000 (41 documents)"),
        "{out}"
    );

    std::fs::create_dir_all(dir.join("new/inner")).unwrap();
    std::fs::write(dir.join("new/a.txt"), "the striker, the keeper").unwrap();
    std::fs::write(dir.join("new/inner/b.txt"), "snow and rain").unwrap();
    let out = stdout(&plan(
        &["predict", "--model", "f.plan", "--data", "new"],
        &dir,
    ));
    let lines: Vec<&str> = out.lines().collect();
    assert!(lines[0].starts_with("file,predicted,"), "{out}");
    assert!(lines[1].contains("a.txt,sport,"), "{out}");
    assert!(lines[2].contains("b.txt,weather,"), "{out}");
    let out = stdout(&plan(
        &["evaluate", "--model", "f.plan", "--data", "train"],
        &dir,
    ));
    assert!(out.starts_with("accuracy 1.0000"), "{out}");
    // A model of a folder predicts folders; a CSV has no column it knows.
    corpus_csv(&dir);
    let e = error(&plan(
        &["predict", "--model", "f.plan", "--data", "train.csv"],
        &dir,
    ));
    assert!(e.contains("give it a folder"), "{e}");
}

#[test]
fn bad_text_input_is_one_clear_error() {
    let dir = fresh("errors");
    corpus_csv(&dir);
    let fit_train = |extra: &[&str]| fit(&dir, "train.csv", "m.plan", extra);
    let e = error(&fit_train(&["--text", "body"]));
    assert!(
        e.contains("no column \"body\"") && e.contains("\"text\""),
        "{e}"
    );
    let e = error(&fit_train(&["--text", "text", "--genome", "mlp"]));
    assert!(e.contains("--genome mlp do not apply to documents"), "{e}");
    let e = error(&fit_train(&["--text", "text", "--validation", "0.2"]));
    assert!(e.contains("--validation without a search --mode"), "{e}");
    let e = error(&fit_train(&["--select", "3"]));
    assert!(e.contains("--select only apply to documents"), "{e}");
    let e = error(&fit_train(&["--text", "text", "--select", "0"]));
    assert!(e.contains("0 features cannot be selected"), "{e}");

    let mut bytes = b"text,topic\n\"fine words\",a\n\"bad ".to_vec();
    bytes.extend_from_slice(&[0xff, 0xfe]);
    bytes.extend_from_slice(b" bytes\",b\n");
    std::fs::write(dir.join("latin1.csv"), bytes).unwrap();
    let e = error(&fit(&dir, "latin1.csv", "x.plan", &["--text", "text"]));
    assert!(e.contains("line 3 is not UTF-8"), "{e}");

    std::fs::create_dir_all(dir.join("docs/a")).unwrap();
    std::fs::write(dir.join("docs/a/1.txt"), [0x66, 0x6f, 0xff]).unwrap();
    let e = error(&plan(&["fit", "--data", "docs", "--out", "x.plan"], &dir));
    assert!(e.contains("1.txt") && e.contains("not UTF-8"), "{e}");

    std::fs::write(dir.join("empty.csv"), "text,topic\n\"\",a\n\"!!\",b\n").unwrap();
    let e = error(&fit(&dir, "empty.csv", "x.plan", &["--text", "text"]));
    assert!(e.contains("empty vocabulary"), "{e}");
}
