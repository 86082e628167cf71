//! The model files of every format version, written by the code of their
//! day (`cargo xtask golden-model-files`), load to the same predictions
//! bit for bit, and re-encode to the same bytes: a change of the on-disk
//! schema without a new format version fails here.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::{Path, PathBuf};

use plan_core::Classifier;
use plan_io::{FORMAT_VERSION, ModelFile, SavedModel, read_features};

/// The golden models of each version: evolved PLAN, cumulative PLAN, MLP;
/// from version 2 also `text`, a model of documents (`docs.csv`).
const NAMES: [&str; 3] = ["plan", "cumulative", "mlp"];

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/model-files")
}

#[test]
fn every_version_loads_to_the_same_predictions() {
    for version in 1..=FORMAT_VERSION {
        let expected: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(dir().join(format!("v{version}-expected.json"))).unwrap(),
        )
        .unwrap();
        for name in NAMES {
            let path = dir().join(format!("v{version}-{name}.plan"));
            let file = ModelFile::load(&path).unwrap_or_else(|e| panic!("{e}"));
            match (name, &file.model) {
                ("plan", SavedModel::Plan(m)) => assert!(m.input().scaler().is_some()),
                ("cumulative", SavedModel::Plan(m)) => {
                    assert!(m.raw_weights().is_some(), "a cumulative fit keeps raw sums");
                    assert!(m.feature_names().is_some());
                    assert_eq!(m.potentiation().len(), 2);
                }
                ("mlp", SavedModel::Mlp(m)) => assert_eq!(m.layers().len(), 2),
                _ => panic!("{name}: wrong kind"),
            }
            assert!(file.metadata.final_record.is_some(), "{name}: history kept");
            let prep = file.preprocessing.as_ref().expect("trained from a CSV");
            let x = read_features(&dir().join("rows.csv"), prep).unwrap();
            let proba = file.model.predict_proba(&x).unwrap();
            let bits: Vec<u32> = proba.as_slice().iter().map(|p| p.to_bits()).collect();
            assert_eq!(
                bits,
                want_bits(&expected, name),
                "v{version} {name}: predictions changed"
            );
        }
        if version >= 2 {
            assert_eq!(
                text_bits(version),
                want_bits(&expected, "text"),
                "v{version} text"
            );
        }
    }
}

fn want_bits(expected: &serde_json::Value, name: &str) -> Vec<u32> {
    serde_json::from_value(expected[name].clone()).unwrap()
}

/// The probability bits of version `version`'s text model on `docs.csv`.
fn text_bits(version: u16) -> Vec<u32> {
    let file = ModelFile::load(&dir().join(format!("v{version}-text.plan"))).unwrap();
    let text = file.text.as_ref().expect("a text input");
    assert_eq!(text.column.as_deref(), Some("text"));
    assert!(text.selection.is_some(), "a chi² selection");
    let SavedModel::Plan(model) = &file.model else {
        panic!("a text model is PLAN");
    };
    let corpus = plan_text::Corpus::read_csv(&dir().join("docs.csv"), "text", None).unwrap();
    let mut x = text.vectorizer.transform(&corpus.texts).unwrap();
    if let Some(s) = &text.selection {
        x = s.transform(&x).unwrap();
    }
    let proba = model.predict_proba_sparse(&x).unwrap();
    proba.as_slice().iter().map(|p| p.to_bits()).collect()
}

#[test]
fn the_newest_version_re_encodes_to_its_golden_bytes() {
    for name in NAMES.into_iter().chain(["text"]) {
        let path = dir().join(format!("v{FORMAT_VERSION}-{name}.plan"));
        let bytes = std::fs::read(&path).unwrap();
        let again = ModelFile::from_bytes(&bytes, &path)
            .unwrap()
            .to_bytes()
            .unwrap();
        assert!(
            again == bytes,
            "{name}: the schema of format {FORMAT_VERSION} changed; write a new version"
        );
    }
}
