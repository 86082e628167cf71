//! The `plan` binary end to end: fit, predict, evaluate, explain, reverse,
//! inspect, and its error messages.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};
use std::process::Command;

mod common;

use common::{plan, stdout};

/// Iris as CSV files with a header and text labels, in a fresh folder.
fn iris_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("plan-cli-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let data = plan_fixtures::Fixture::Iris.load().unwrap();
    let (train, test) = plan_core::train_test_split(&data, 0.2, 0, true).unwrap();
    for (name, part) in [("train.csv", &train), ("test.csv", &test)] {
        let mut text = String::from("sepal_length,sepal_width,petal_length,petal_width,species\n");
        for (row, &t) in part.x().iter_rows().zip(part.targets()) {
            let values: Vec<String> = row.iter().map(ToString::to_string).collect();
            text.push_str(&format!(
                "{},{}\n",
                values.join(","),
                part.classes().labels()[t]
            ));
        }
        std::fs::write(dir.join(name), text).unwrap();
    }
    dir
}

/// `plan fit` of `train.csv`'s `target` column into `out`, then `extra`.
fn fit_args<'a>(target: &'a str, out: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut args = vec![
        "fit",
        "--data",
        "train.csv",
        "--target",
        target,
        "--out",
        out,
    ];
    args.extend_from_slice(extra);
    args
}

/// Asserts that `path` holds a PNG image.
fn assert_png(path: &Path) {
    assert_eq!(&std::fs::read(path).unwrap()[..8], b"\x89PNG\r\n\x1a\n");
}

#[test]
fn fit_evaluate_predict_explain_reverse_and_inspect() {
    let dir = iris_dir("flow");
    let fit = fit_args(
        "species",
        "iris.plan",
        &["--test", "test.csv", "--generations", "20", "--seed", "3"],
    );
    let out = stdout(&plan(&fit, &dir));
    assert!(out.contains("test accuracy:"), "{out}");

    let json: serde_json::Value = serde_json::from_str(&stdout(&plan(
        &[
            "evaluate",
            "--model",
            "iris.plan",
            "--data",
            "test.csv",
            "--json",
        ],
        &dir,
    )))
    .unwrap();
    assert_eq!(json["n"], 30);
    assert_eq!(
        json["classes"],
        serde_json::json!(["setosa", "versicolor", "virginica"])
    );
    assert!(json["accuracy"].as_f64().unwrap() > 0.7);
    let confusion: Vec<Vec<u64>> = serde_json::from_value(json["confusion"].clone()).unwrap();
    assert_eq!(confusion.iter().flatten().sum::<u64>(), 30);
    let table = stdout(&plan(
        &["evaluate", "--model", "iris.plan", "--data", "test.csv"],
        &dir,
    ));
    assert!(table.contains("precision") && table.contains("confusion"));

    let preds = stdout(&plan(
        &["predict", "--model", "iris.plan", "--data", "test.csv"],
        &dir,
    ));
    let lines: Vec<&str> = preds.lines().collect();
    assert_eq!(lines[0], "predicted,p_setosa,p_versicolor,p_virginica");
    assert_eq!(lines.len(), 31);
    let first: Vec<&str> = lines[1].split(',').collect();
    let total: f64 = first[1..].iter().map(|p| p.parse::<f64>().unwrap()).sum();
    assert!((total - 1.0).abs() < 1e-4);

    let explain = stdout(&plan(
        &[
            "explain",
            "--model",
            "iris.plan",
            "--top",
            "2",
            "--png",
            "w.png",
        ],
        &dir,
    ));
    assert!(explain.contains("class setosa: strongest features"));
    assert_png(&dir.join("w.png"));
    let reverse = stdout(&plan(
        &["reverse", "--model", "iris.plan", "--class", "virginica"],
        &dir,
    ));
    assert!(reverse.contains("petal_length"));
    let inspect: serde_json::Value =
        serde_json::from_str(&stdout(&plan(&["inspect", "iris.plan", "--json"], &dir))).unwrap();
    assert_eq!(inspect["kind"], "PLAN");
    assert_eq!(inspect["shape"], serde_json::json!([3, 4]));
    assert_eq!(inspect["metadata"]["generations"], 20);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `m.plan`: a quiet cumulative fit of `train.csv`.
fn fit_cumulative(dir: &Path) {
    let args = fit_args("species", "m.plan", &["--mode", "cumulative", "--quiet"]);
    stdout(&plan(&args, dir));
}

#[test]
fn class_images_need_a_matching_shape() {
    let dir = iris_dir("image");
    fit_cumulative(&dir);
    stdout(&plan(
        &[
            "explain", "--model", "m.plan", "--png", "c.png", "--image", "2x2",
        ],
        &dir,
    ));
    assert!(dir.join("c.png").exists());
    let bad = plan(
        &[
            "explain", "--model", "m.plan", "--png", "c.png", "--image", "3x3",
        ],
        &dir,
    );
    assert!(!bad.status.success());
    assert!(
        String::from_utf8_lossy(&bad.stderr).contains("3×3 = 9 pixels, the model has 4 features")
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn errors_are_one_line_and_a_failure_code() {
    let dir = iris_dir("errors");
    fit_cumulative(&dir);
    std::fs::write(dir.join("other.csv"), "a,b\n1,2\n").unwrap();
    std::fs::write(dir.join("junk.plan"), "not a model").unwrap();
    let no_target = fit_args("nope", "x.plan", &[]);
    let cases: [(&[&str], &str); 5] = [
        (
            &["predict", "--model", "absent.plan", "--data", "test.csv"],
            "absent.plan",
        ),
        (
            &["predict", "--model", "m.plan", "--data", "other.csv"],
            "missing [\"sepal_length\"",
        ),
        (&no_target, "no target column `nope`"),
        (&["inspect", "junk.plan"], "not a PLAN model file"),
        (
            &["reverse", "--model", "m.plan", "--class", "rose"],
            "classes: setosa, versicolor, virginica",
        ),
    ];
    for (args, expect) in cases {
        let o = plan(args, &dir);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{args:?} succeeded");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(
            err.starts_with("plan: error: ") && err.contains(expect),
            "{args:?}: {err}"
        );
        assert!(!err.contains("panicked"));
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn mlp_models_train_and_are_read_like_plan_models() {
    let dir = iris_dir("mlp");
    let fit = fit_args(
        "species",
        "mlp.plan",
        &[
            "--genome",
            "mlp",
            "--hidden",
            "8",
            "--hidden-activation",
            "tanh",
            "--generations",
            "30",
            "--population",
            "20",
            "--test",
            "test.csv",
        ],
    );
    let out = stdout(&plan(&fit, &dir));
    assert!(
        out.contains("MLP, layers 4 → 8 → 3, hidden activations tanh"),
        "{out}"
    );
    let json: serde_json::Value = serde_json::from_str(&stdout(&plan(
        &[
            "evaluate", "--model", "mlp.plan", "--data", "test.csv", "--json",
        ],
        &dir,
    )))
    .unwrap();
    assert_eq!(json["n"], 30);
    assert!(json["accuracy"].as_f64().unwrap() > 0.6, "{json}");
    let preds = stdout(&plan(
        &["predict", "--model", "mlp.plan", "--data", "test.csv"],
        &dir,
    ));
    assert_eq!(preds.lines().count(), 31);
    let inspect: serde_json::Value =
        serde_json::from_str(&stdout(&plan(&["inspect", "mlp.plan", "--json"], &dir))).unwrap();
    assert_eq!(inspect["kind"], "MLP");
    assert_eq!(inspect["shape"], serde_json::json!([4, 8, 3]));
    assert_eq!(inspect["metadata"]["mode"], "mlp");
    assert_eq!(inspect["metadata"]["generations"], 30);
    let explain = plan(&["explain", "--model", "mlp.plan"], &dir);
    assert!(!explain.status.success());
    assert!(String::from_utf8_lossy(&explain.stderr).contains("needs a PLAN model"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn options_of_the_other_kind_of_model_are_refused() {
    let dir = iris_dir("kinds");
    let base = fit_args("species", "x.plan", &[]);
    let cases: [(&[&str], &str); 3] = [
        (
            &["--genome", "mlp", "--mode", "weights"],
            "--mode only apply to a PLAN model",
        ),
        (
            &["--genome", "mlp", "--activations", "tanh"],
            "--activations only apply to a PLAN model",
        ),
        (&["--hidden", "8"], "--hidden only apply to --genome mlp"),
    ];
    for (extra, expect) in cases {
        let args: Vec<&str> = base.iter().chain(extra).copied().collect();
        let o = plan(&args, &dir);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{extra:?} succeeded");
        assert!(err.contains(expect), "{extra:?}: {err}");
    }
    assert!(!dir.join("x.plan").exists(), "nothing was trained");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn batch_fraction_and_its_deprecated_name() {
    let dir = iris_dir("batch");
    let base = fit_args("species", "b.plan", &["--generations", "3", "--quiet"]);
    let run = |flag: &str| {
        let args: Vec<&str> = base.iter().copied().chain([flag, "0.5"]).collect();
        plan(&args, &dir)
    };
    let new = run("--batch-fraction");
    assert!(new.status.success() && new.stderr.is_empty());
    let old = run("--batch-size");
    assert!(old.status.success());
    assert!(String::from_utf8_lossy(&old.stderr).contains("--batch-size is deprecated"));
    let help = stdout(&plan(&["fit", "--help"], &dir));
    assert!(help.contains("--batch-fraction") && !help.contains("--batch-size"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn repeated_genes_read_collapsed_and_heatmaps_can_show_values() {
    let dir = iris_dir("collapsed");
    let args = fit_args(
        "species",
        "r.plan",
        &[
            "--mode",
            "cumulative",
            "--activations",
            "sine,sine,sine,tanh",
            "--quiet",
        ],
    );
    stdout(&plan(&args, &dir));
    let inspect = stdout(&plan(&["inspect", "r.plan"], &dir));
    assert!(inspect.contains("activations:  sine×3+tanh"), "{inspect}");
    let explain = stdout(&plan(
        &[
            "explain",
            "--model",
            "r.plan",
            "--png",
            "v.png",
            "--annotate",
        ],
        &dir,
    ));
    assert!(explain.contains("potentiation: sine×3+tanh"), "{explain}");
    assert_png(&dir.join("v.png"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_output_that_is_an_input_is_refused_and_the_input_left_as_it_was() {
    let dir = iris_dir("overwrite");
    fit_cumulative(&dir);
    let before = std::fs::read(dir.join("test.csv")).unwrap();
    #[cfg(unix)]
    std::fs::hard_link(dir.join("test.csv"), dir.join("alias.csv")).unwrap();
    let mut outs = vec!["test.csv", "./test.csv"];
    if cfg!(unix) {
        outs.push("alias.csv");
    }
    for out in outs {
        let o = plan(
            &[
                "predict", "--model", "m.plan", "--data", "test.csv", "--out", out,
            ],
            &dir,
        );
        assert!(!o.status.success(), "--out {out} succeeded");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains("is the same file as --data"), "{err}");
        assert_eq!(std::fs::read(dir.join("test.csv")).unwrap(), before);
    }
    let o = plan(
        &[
            "predict", "--model", "m.plan", "--data", "test.csv", "--out", "m.plan",
        ],
        &dir,
    );
    assert!(String::from_utf8_lossy(&o.stderr).contains("same file as --model"));
    let o = plan(&fit_args("species", "train.csv", &[]), &dir);
    assert!(String::from_utf8_lossy(&o.stderr).contains("same file as --data"));
    assert!(dir.join("train.csv").exists());
    // A new output file is written whole, and no temporary is left.
    stdout(&plan(
        &[
            "predict", "--model", "m.plan", "--data", "test.csv", "--out", "p.csv",
        ],
        &dir,
    ));
    assert_eq!(
        std::fs::read_to_string(dir.join("p.csv"))
            .unwrap()
            .lines()
            .count(),
        31
    );
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn numbers_beyond_f32_are_located_by_line_column_and_name() {
    let dir = iris_dir("range");
    for (value, line) in [("1e39", 3), ("1e400", 3)] {
        std::fs::write(
            dir.join("big.csv"),
            format!("a,b,label\n1,2,x\n3,{value},y\n2,1,x\n"),
        )
        .unwrap();
        let o = plan(
            &[
                "fit", "--data", "big.csv", "--target", "label", "--out", "b.plan", "--quiet",
            ],
            &dir,
        );
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success());
        assert!(
            err.contains(&format!(
                "big.csv:{line}:2: `{value}` in column `b` is beyond the range"
            )),
            "{err}"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn predict_streams_long_files_chunk_by_chunk_to_the_same_answers() {
    let dir = iris_dir("stream");
    fit_cumulative(&dir);
    let test = std::fs::read_to_string(dir.join("test.csv")).unwrap();
    let mut lines = test.lines();
    let header = lines.next().unwrap();
    let rows: Vec<&str> = lines.collect();
    // 20,010 rows: more than two of predict's chunks of 8,192.
    let mut long = format!("{header}\n");
    for i in 0..20_010 {
        long.push_str(rows[i % rows.len()]);
        long.push('\n');
    }
    std::fs::write(dir.join("long.csv"), long).unwrap();
    let short = stdout(&plan(
        &["predict", "--model", "m.plan", "--data", "test.csv"],
        &dir,
    ));
    let short: Vec<&str> = short.lines().skip(1).collect();
    stdout(&plan(
        &[
            "predict",
            "--model",
            "m.plan",
            "--data",
            "long.csv",
            "--out",
            "long-pred.csv",
        ],
        &dir,
    ));
    let out = std::fs::read_to_string(dir.join("long-pred.csv")).unwrap();
    let predicted: Vec<&str> = out.lines().skip(1).collect();
    assert_eq!(predicted.len(), 20_010);
    for (i, p) in predicted.iter().enumerate() {
        assert_eq!(*p, short[i % short.len()], "row {i}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_reader_that_stops_reading_ends_the_command_quietly() {
    let dir = iris_dir("pipe");
    fit_cumulative(&dir);
    let cases: [&[&str]; 4] = [
        &["inspect", "m.plan"],
        &["explain", "--model", "m.plan"],
        &["evaluate", "--model", "m.plan", "--data", "test.csv"],
        &["predict", "--model", "m.plan", "--data", "test.csv"],
    ];
    for args in cases {
        // A pipe whose reading end is closed before the command writes:
        // every write fails with EPIPE (the signal is ignored by Rust).
        let (reader, writer) = std::io::pipe().unwrap();
        drop(reader);
        let o = Command::new(env!("CARGO_BIN_EXE_plan"))
            .args(args)
            .current_dir(&dir)
            .stdout(writer)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(o.status.success(), "{args:?}: {err}");
        assert!(err.is_empty(), "{args:?}: {err}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
