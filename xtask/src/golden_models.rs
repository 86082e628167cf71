//! `cargo xtask golden-model-files`: writes the model files that every
//! later build must load to the same predictions (`fixtures/model-files/`,
//! tested by `crates/plan-io/tests/golden_files.rs`).
//!
//! Run it once per format version, with the code that writes that
//! version: the files of older versions stay as they were written. It
//! trains, on a small CSV it writes first (numbers with missing values, a
//! text column, text labels) three models: an evolved PLAN model
//! (weights-fit-start: preprocessing, a scaler, an evolved potentiation, a
//! training history), a plain cumulative fit (which keeps its raw class
//! sums, two activations, feature names) and an MLP, and, from version 2,
//! a text model on `docs.csv` (TF-IDF of words and pairs, a chi-squared
//! selection); and it records each one's probabilities on the rows or
//! documents it was fitted on, as bits, in `v{N}-expected.json`.

use std::fmt::Write as _;
use std::path::Path;

use ene_train::{Mode, Silent, TrainParams, train_mlp, train_plan};
use plan_activations::Activation;
use plan_core::{Classifier, PlanModel};
use plan_io::{
    CsvOptions, FORMAT_VERSION, ModelFile, SavedModel, TextInput, TrainingMetadata, read_csv,
    read_features,
};
use plan_text::{Corpus, TextClassifier, TfidfParams};

/// The documents the text model is fitted on and predicts: 45 short
/// sentences of three topics, with words of every topic in some, as CSV
/// (`text`, `topic`).
fn docs_csv() -> String {
    let words = [
        ["goal", "match", "striker", "league", "keeper"],
        ["vote", "senate", "budget", "minister", "law"],
        ["rain", "wind", "storm", "snow", "cloud"],
    ];
    let mut s = String::from("text,topic\n");
    for i in 0..45usize {
        let topic = i % 3;
        let w = &words[topic];
        let other = &words[(topic + 1 + i % 2) % 3];
        let _ = writeln!(
            s,
            "\"The {} and the {}, {} {}\",{}",
            w[i % 5],
            w[(i * 3 + 1) % 5],
            other[(i * 7) % 5],
            w[(i * 2 + 3) % 5],
            ["sport", "politics", "weather"][topic]
        );
    }
    s
}

/// Fits the text model (TF-IDF of words and pairs, 12 terms selected by
/// chi², the potentiation tanh+linear) on `docs.csv`, saves it and records
/// its probabilities on the same documents into `expected["text"]`.
fn write_text_model(
    dir: &Path,
    expected: &mut serde_json::Map<String, serde_json::Value>,
) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| e.to_string();
    let csv = dir.join("docs.csv");
    std::fs::write(&csv, docs_csv()).map_err(|e| err(&e))?;
    let corpus = Corpus::read_csv(&csv, "text", Some("topic")).map_err(|e| err(&e))?;
    let tfidf = TfidfParams::default().ngram_range(1, 2);
    let plan = PlanModel::params()
        .potentiation("tanh+linear".parse().map_err(|e| err(&e))?)
        .build()
        .map_err(|e| err(&e))?;
    let clf = TextClassifier::fit(&corpus.texts, &corpus.labels, &tfidf, Some(12), &plan)
        .map_err(|e| err(&e))?;
    let mut file = ModelFile::new(SavedModel::Plan(clf.model().clone()));
    file.text = Some(TextInput::of(
        &clf,
        Some("text".into()),
        Some("topic".into()),
    ));
    file.metadata = TrainingMetadata::of_run(Mode::Cumulative.name(), 0, &[]);
    let path = dir.join(format!("v{FORMAT_VERSION}-text.plan"));
    file.save(&path).map_err(|e| err(&e))?;
    let proba = clf.predict_proba(&corpus.texts).map_err(|e| err(&e))?;
    let bits: Vec<u32> = proba.as_slice().iter().map(|p| p.to_bits()).collect();
    expected.insert("text".into(), serde_json::json!(bits));
    println!("[golden-model-files] wrote {}", path.display());
    Ok(())
}

/// The CSV both models are trained on and predict: 60 rows, three classes.
fn rows_csv() -> String {
    let mut s = String::from("size,weight,colour,kind\n");
    for i in 0..60u32 {
        let class = i % 3;
        let size = 1.0 + f64::from(class) * 1.5 + f64::from((i * 37) % 11) / 10.0;
        let weight = 10.0 - f64::from(class) * 2.0 + f64::from((i * 53) % 7) / 5.0;
        let colour = ["red", "green", "blue"][((i * 7 + class) % 3) as usize];
        let size = if i % 13 == 5 {
            "?".to_owned()
        } else {
            format!("{size:.2}")
        };
        let weight = if i % 17 == 8 {
            String::new()
        } else {
            format!("{weight:.2}")
        };
        let kind = ["alpha", "beta", "gamma"][class as usize];
        let _ = writeln!(s, "{size},{weight},{colour},{kind}");
    }
    s
}

pub(crate) fn write(dir: &Path) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| e.to_string();
    std::fs::create_dir_all(dir).map_err(|e| err(&e))?;
    let csv = dir.join("rows.csv");
    std::fs::write(&csv, rows_csv()).map_err(|e| err(&e))?;
    let (data, prep) = read_csv(
        &csv,
        &CsvOptions::target_name("kind")
            .build()
            .map_err(|e| err(&e))?,
    )
    .map_err(|e| err(&e))?;

    let plan = TrainParams::plan()
        .mode(Mode::WeightsFitStart)
        .generations(5)
        .seed(7)
        .build()
        .map_err(|e| err(&e))?;
    let trained = train_plan(&data, &plan, &mut Silent).map_err(|e| err(&e))?;
    let mut plan_file = ModelFile::new(SavedModel::Plan(trained.model));
    plan_file.preprocessing = Some(prep.clone());
    plan_file.metadata =
        TrainingMetadata::of_run(Mode::WeightsFitStart.name(), 7, &trained.history);

    let cumulative = TrainParams::plan()
        .mode(Mode::Cumulative)
        .potentiation("tanh+linear".parse().map_err(|e| err(&e))?)
        .build()
        .map_err(|e| err(&e))?;
    let trained = train_plan(&data, &cumulative, &mut Silent).map_err(|e| err(&e))?;
    let mut cumulative_file = ModelFile::new(SavedModel::Plan(trained.model));
    cumulative_file.preprocessing = plan_file.preprocessing.clone();
    cumulative_file.metadata =
        TrainingMetadata::of_run(Mode::Cumulative.name(), 0, &trained.history);

    let mlp = TrainParams::mlp()
        .hidden(vec![5])
        .hidden_activations(vec![Activation::Tanh])
        .population(10)
        .generations(5)
        .seed(3)
        .build()
        .map_err(|e| err(&e))?;
    let trained = train_mlp(&data, &mlp, &mut Silent).map_err(|e| err(&e))?;
    let mut mlp_file = ModelFile::new(SavedModel::Mlp(trained.model));
    mlp_file.preprocessing = Some(prep);
    mlp_file.metadata = TrainingMetadata::of_run("mlp", 3, &trained.history);

    let mut expected = serde_json::Map::new();
    write_text_model(dir, &mut expected)?;
    for (name, file) in [
        ("plan", &plan_file),
        ("cumulative", &cumulative_file),
        ("mlp", &mlp_file),
    ] {
        let path = dir.join(format!("v{FORMAT_VERSION}-{name}.plan"));
        file.save(&path).map_err(|e| err(&e))?;
        let prep = file.preprocessing.as_ref().ok_or("no preprocessing")?;
        let x = read_features(&csv, prep).map_err(|e| err(&e))?;
        let proba = file.model.predict_proba(&x).map_err(|e| err(&e))?;
        let bits: Vec<u32> = proba.as_slice().iter().map(|p| p.to_bits()).collect();
        expected.insert(name.into(), serde_json::json!(bits));
        println!("[golden-model-files] wrote {}", path.display());
    }
    let json = serde_json::to_string(&expected).map_err(|e| err(&e))?;
    let path = dir.join(format!("v{FORMAT_VERSION}-expected.json"));
    std::fs::write(&path, json + "\n").map_err(|e| err(&e))?;
    println!("[golden-model-files] wrote {}", path.display());
    Ok(())
}
