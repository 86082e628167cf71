//! CSV data sets: encodings, imputation, and every error case with its
//! message.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::PathBuf;

use plan_core::{Classifier, Label, PlanModel};
use plan_io::{CsvError, CsvOptions, UCI_HEART_COLUMNS, fit_csv_chunked, read_csv, read_features};

/// A file with `text` in a fresh temporary folder.
fn file(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("plan-io-csv-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(format!("{name}.csv"));
    std::fs::write(&p, text).unwrap();
    p
}

fn err(name: &str, text: &str, options: &CsvOptions) -> CsvError {
    read_csv(&file(name, text), options).unwrap_err()
}

#[test]
fn numbers_text_and_missing_values_become_features() {
    let p = file(
        "mixed",
        "size,colour,weight,label\n1.0,red,10,cat\n2.0,blue,?,dog\n,red,30,cat\n4.0,green,NA,dog\n",
    );
    let (data, prep) = read_csv(&p, &CsvOptions::target_name("label").build().unwrap()).unwrap();
    assert_eq!(
        prep.feature_names(),
        [
            "size",
            "colour=blue",
            "colour=green",
            "colour=red",
            "weight"
        ]
    );
    assert_eq!(
        data.classes().labels(),
        &[Label::from("cat"), Label::from("dog")]
    );
    let rows: Vec<Vec<f32>> = data.x().iter_rows().map(<[f32]>::to_vec).collect();
    // size mean of 1, 2, 4 = 7/3 imputed on line 4; weight mean of 10, 30 = 20.
    assert_eq!(rows[0], vec![1.0, 0.0, 0.0, 1.0, 10.0]);
    assert_eq!(rows[1], vec![2.0, 1.0, 0.0, 0.0, 20.0]);
    assert!((rows[2][0] - 7.0 / 3.0).abs() < 1e-6);
    assert_eq!(rows[3][1..], [0.0, 1.0, 0.0, 20.0]);
    // Predict time replays the encoding, columns in any order, target ignored.
    let q = file(
        "predict",
        "weight,label,colour,size\n15,cat,blue,3\nNaN,dog,red,\n",
    );
    let x = read_features(&q, &prep).unwrap();
    assert_eq!(x.row(0).unwrap(), &[3.0, 1.0, 0.0, 0.0, 15.0]);
    assert_eq!(x.row(1).unwrap()[4], 20.0);
}

#[test]
fn numeric_labels_and_target_by_index() {
    let p = file("numeric", "a,b,c\n1,2,0\n2,1,1\n3,3,1\n");
    let (data, _) = read_csv(&p, &CsvOptions::target_index(2).build().unwrap()).unwrap();
    assert_eq!(data.classes().labels(), &[Label::Int(0), Label::Int(1)]);
    assert_eq!(data.n_features(), 2);
}

#[test]
fn every_error_names_the_file_line_and_column() {
    let opts = CsvOptions::target_name("y").build().unwrap();
    let e = err("ragged", "a,b,y\n1,2,0\n1,0\n", &opts);
    assert!(
        matches!(
            e,
            CsvError::Ragged {
                line: 3,
                expected: 3,
                found: 2,
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("ragged.csv:3: 2 fields, expected 3"));

    let e = err("text", "a,b,y\n1,2,0\n1,oops,1\n", &opts);
    assert!(
        matches!(
            e,
            CsvError::TextInNumeric {
                line: 3,
                column: 2,
                ..
            }
        ),
        "{e}"
    );
    assert!(
        e.to_string()
            .contains("text.csv:3:2: `oops` is not a number, but column `b` is numeric")
    );

    let e = err("empty", "", &opts);
    assert!(
        matches!(e, CsvError::Empty(_)) && e.to_string().contains("empty"),
        "{e}"
    );

    let e = err("header", "a,b,y\n", &opts);
    assert!(
        matches!(e, CsvError::HeaderOnly(_)) && e.to_string().contains("no data rows"),
        "{e}"
    );

    let e = err("notarget", "a,b,c\n1,2,0\n", &opts);
    assert!(matches!(e, CsvError::MissingTarget { .. }), "{e}");
    assert!(
        e.to_string()
            .contains("no target column `y` (columns: a, b, c)")
    );
    assert!(matches!(
        err(
            "notarget2",
            "a,b\n1,2\n",
            &CsvOptions::target_index(5).build().unwrap()
        ),
        CsvError::MissingTarget { .. }
    ));

    let e = err("oneclass", "a,y\n1,x\n2,x\n", &opts);
    assert!(e.to_string().contains("only one class (x)"), "{e}");

    let e = err("blank", "a,b,y\n1,,0\n2,?,1\n", &opts);
    assert!(
        matches!(e, CsvError::EmptyColumn { .. })
            && e.to_string().contains("column `b` has no values"),
        "{e}"
    );

    let e = err("nolabel", "a,y\n1,0\n2,\n", &opts);
    assert!(
        e.to_string()
            .contains("nolabel.csv:3:2: the label (column `y`) is missing"),
        "{e}"
    );
}

#[test]
fn predict_time_errors_say_what_does_not_match() {
    let (_, prep) = read_csv(
        &file("train", "a,colour,y\n1,red,0\n2,blue,1\n"),
        &CsvOptions::target_name("y").build().unwrap(),
    )
    .unwrap();
    let e = read_features(&file("unseen", "a,colour\n1,green\n"), &prep).unwrap_err();
    assert!(
        matches!(
            e,
            CsvError::UnseenCategory {
                line: 2,
                column: 2,
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains(
        "unseen.csv:2:2: category `green` of column `colour` was never seen in training"
    ));
    let e = read_features(&file("cols", "colour,b\nred,1\n"), &prep).unwrap_err();
    assert!(
        e.to_string().contains("missing [\"a\"], extra [\"b\"]"),
        "{e}"
    );
    let e = read_features(&file("badnum", "a,colour\nx,red\n"), &prep).unwrap_err();
    assert!(
        matches!(
            e,
            CsvError::TextInNumeric {
                line: 2,
                column: 1,
                ..
            }
        ),
        "{e}"
    );
    assert!(matches!(
        read_features(&file("hdr", "a,colour\n"), &prep),
        Err(CsvError::HeaderOnly(_))
    ));
    // Finite as f64, infinite as the f32 features: out of range, located.
    let e = read_features(&file("big", "a,colour\n1,red\n1e39,blue\n"), &prep).unwrap_err();
    assert!(
        matches!(
            &e,
            CsvError::OutOfRange {
                line: 3,
                column: 1,
                name,
                ..
            } if name == "a"
        ),
        "{e}"
    );
    let e = err(
        "big",
        "a,y\n1,0\n1e400,1\n",
        &CsvOptions::target_name("y").build().unwrap(),
    );
    assert!(
        matches!(
            e,
            CsvError::OutOfRange {
                line: 3,
                column: 1,
                ..
            }
        ),
        "{e}"
    );
}

#[test]
fn two_columns_of_one_name_are_refused_at_fit_and_at_predict_time() {
    let e = err(
        "dup",
        "a,a,y\n1,2,0\n2,1,1\n",
        &CsvOptions::target_name("y").build().unwrap(),
    );
    assert!(
        matches!(&e, CsvError::DuplicateColumn { name, first: 1, second: 2, .. } if name == "a"),
        "{e}"
    );
    assert!(
        e.to_string()
            .ends_with("dup.csv: columns 1 and 2 are both named `a`; rename one"),
        "{e}"
    );
    let (_, prep) = read_csv(
        &file("train-dup", "a,b,y\n1,2,0\n2,1,1\n"),
        &CsvOptions::target_name("y").build().unwrap(),
    )
    .unwrap();
    let e = read_features(&file("dup-predict", "a,b,b\n1,2,3\n"), &prep).unwrap_err();
    assert!(
        matches!(
            e,
            CsvError::DuplicateColumn {
                first: 2,
                second: 3,
                ..
            }
        ),
        "{e}"
    );
}

#[test]
fn an_error_quotes_a_long_field_in_part() {
    let long = "9".repeat(10_000_000);
    let e = err(
        "long",
        &format!("a,y\n1,0\n{long},1\n"),
        &CsvOptions::target_name("y").build().unwrap(),
    );
    assert!(matches!(e, CsvError::OutOfRange { line: 3, .. }), "{e}");
    let line = e.to_string();
    assert!(line.len() < 300, "{} bytes", line.len());
    assert!(line.contains(&format!("`{}…`", "9".repeat(60))), "{line}");
    let e = err(
        "longtext",
        &format!("a,y\n1,0\n{}x,1\n", "é".repeat(100)),
        &CsvOptions::target_name("y").build().unwrap(),
    );
    assert!(
        e.to_string().contains(&format!("`{}…`", "é".repeat(60))),
        "{e}"
    );
}

#[test]
fn headerless_files_take_given_names() {
    // The UCI heart file's layout: 14 columns, `?` for missing values.
    let text = "63.0,1.0,1.0,145.0,233.0,1.0,2.0,150.0,0.0,2.3,3.0,0.0,6.0,0\n\
                67.0,1.0,4.0,160.0,286.0,0.0,2.0,108.0,1.0,1.5,2.0,3.0,3.0,2\n\
                67.0,1.0,4.0,120.0,229.0,0.0,2.0,129.0,1.0,2.6,2.0,?,7.0,1\n";
    let opts = CsvOptions::target_name("num")
        .column_names(&UCI_HEART_COLUMNS)
        .build()
        .unwrap();
    let (data, prep) = read_csv(&file("heart", text), &opts).unwrap();
    assert_eq!(
        (data.n_samples(), data.n_features(), data.n_classes()),
        (3, 13, 3)
    );
    assert_eq!(prep.feature_names()[11], "ca");
    assert_eq!(
        data.x().row(2).unwrap()[11],
        1.5,
        "missing `ca` is the mean of 0 and 3"
    );
    // The real file, shipped in fixtures/.
    let real = plan_fixtures::datasets_dir().join("heart-cleveland.data");
    let (heart, _) = read_csv(&real, &opts).unwrap();
    assert_eq!((heart.n_samples(), heart.n_features()), (303, 13));
    assert_eq!(heart.n_classes(), 5);
}

#[test]
fn the_chunked_fit_equals_the_in_memory_fit() {
    let mut text = String::from("x1,x2,kind,x3,y\n");
    for i in 0..503 {
        let (a, b) = ((i * 37 % 101) as f32 / 10.0, (i * 53 % 89) as f32 / 7.0);
        let kind = ["p", "q", "r"][i % 3];
        let x3 = if i % 17 == 0 {
            "?".to_owned()
        } else {
            format!("{}", (i % 13) as f32 - 6.0)
        };
        let y = if a + b > 10.0 { "high" } else { "low" };
        text.push_str(&format!("{a},{b},{kind},{x3},{y}\n"));
    }
    let p = file("chunked", &text);
    let opts = CsvOptions::target_name("y").build().unwrap();
    let (data, _) = read_csv(&p, &opts).unwrap();
    let pot = "tanh+linear".parse().unwrap();
    let memory = PlanModel::params()
        .potentiation("tanh+linear".parse().unwrap())
        .fit(&data)
        .unwrap();
    for chunk in [1, 7, 64, 10_000] {
        let (chunked, prep) = fit_csv_chunked(&p, &opts, &pot, chunk).unwrap();
        assert_eq!(prep.n_features(), 6);
        // Chunks are whole blocks of the products: the in-memory bits.
        assert_eq!(chunked.weights(), memory.weights(), "chunk {chunk}");
        assert_eq!(chunked.raw_weights(), memory.raw_weights(), "chunk {chunk}");
        let (s1, s2) = (
            chunked.input().scaler().unwrap(),
            memory.input().scaler().unwrap(),
        );
        for (a, b) in s1.std().iter().zip(s2.std()) {
            assert!((a - b).abs() < 1e-4 * b.max(1.0), "std {a} vs {b}");
        }
        assert_eq!(
            chunked.predict_indices(data.x()).unwrap(),
            memory.predict_indices(data.x()).unwrap()
        );
    }
    assert!(fit_csv_chunked(&p, &opts, &pot, 0).is_err());
}
