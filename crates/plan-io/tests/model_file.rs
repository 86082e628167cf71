//! Model files: round trips, and every way a file can be damaged.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};

use plan_activations::{Activation, Potentiation};
use plan_core::{
    Classes, Dataset, InputTransform, Label, Matrix, MlpModel, PlanModel, StandardScaler,
};
use plan_io::{FORMAT_VERSION, ModelFile, ModelFileError, SavedModel, TrainingMetadata};
use proptest::prelude::*;

fn tempdir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("plan-io-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn iris_file() -> ModelFile {
    let data = plan_fixtures::Fixture::Iris.load().unwrap();
    let model = PlanModel::params()
        .potentiation("tanh+sglu".parse().unwrap())
        .fit(&data)
        .unwrap();
    let mut f = ModelFile::new(SavedModel::Plan(model));
    f.metadata = TrainingMetadata {
        mode: Some("cumulative".into()),
        generations: 1,
        seed: Some(3),
        ..TrainingMetadata::default()
    };
    f
}

fn plan_model() -> impl Strategy<Value = PlanModel> {
    (
        1usize..5,
        2usize..4,
        prop::collection::vec(prop::sample::select(Activation::ALL.to_vec()), 1..4),
        any::<bool>(),
        any::<bool>(),
    )
        .prop_flat_map(|(f, c, acts, scaled, text)| {
            (
                prop::collection::vec(-1.0f32..1.0, f * c),
                Just((f, c, acts, scaled, text)),
            )
        })
        .prop_map(|(w, (f, c, acts, scaled, text))| {
            let labels: Vec<Label> = (0..c)
                .map(|i| {
                    if text {
                        Label::Text(format!("class {i}"))
                    } else {
                        Label::Int(i as i64 * 10 - 5)
                    }
                })
                .collect();
            let scaler =
                scaled.then(|| StandardScaler::from_parts(vec![0.5; f], vec![2.0; f]).unwrap());
            let input = InputTransform::new(Potentiation::new(acts).unwrap(), scaler, false);
            PlanModel::from_weights(
                Matrix::new(c, f, w).unwrap(),
                input,
                Classes::new(labels).unwrap(),
            )
            .unwrap()
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn plan_models_round_trip(model in plan_model()) {
        let file = ModelFile::new(SavedModel::Plan(model));
        let back = ModelFile::from_bytes(&file.to_bytes().unwrap(), Path::new("m.plan")).unwrap();
        prop_assert_eq!(back, file);
    }

    #[test]
    fn random_bytes_never_panic_and_never_load(bytes in prop::collection::vec(any::<u8>(), 0..200), magic in any::<bool>()) {
        let mut bytes = bytes;
        if magic && bytes.len() >= 8 {
            bytes[..8].copy_from_slice(&plan_io::MAGIC);
        }
        prop_assert!(ModelFile::from_bytes(&bytes, Path::new("r")).is_err());
    }
}

#[test]
fn fitted_cumulative_models_keep_their_raw_sums() {
    let file = iris_file();
    let back = ModelFile::from_bytes(&file.to_bytes().unwrap(), Path::new("iris.plan")).unwrap();
    let SavedModel::Plan(m) = &back.model else {
        panic!("kind")
    };
    assert!(m.raw_weights().is_some());
    assert_eq!(m.feature_names().unwrap().len(), 4);
    assert_eq!(back, file);
}

#[test]
fn mlp_models_round_trip() {
    let classes = Classes::new(vec!["a".into(), "b".into()]).unwrap();
    let layers = vec![
        Matrix::new(3, 2, vec![0.1; 6]).unwrap(),
        Matrix::new(2, 3, vec![-0.2; 6]).unwrap(),
    ];
    let mlp = MlpModel::new(layers, vec![Activation::Gelu], None, classes).unwrap();
    let file = ModelFile::new(SavedModel::Mlp(mlp));
    assert_eq!(
        ModelFile::from_bytes(&file.to_bytes().unwrap(), Path::new("m")).unwrap(),
        file
    );
}

#[test]
fn a_file_truncated_at_any_byte_fails_to_load() {
    let bytes = iris_file().to_bytes().unwrap();
    for cut in 0..bytes.len() {
        let err = ModelFile::from_bytes(&bytes[..cut], Path::new("t")).unwrap_err();
        match (cut, &err) {
            (0, ModelFileError::Empty(_)) | (_, ModelFileError::Length { .. }) => {}
            _ => panic!("cut at {cut}: {err}"),
        }
    }
    let mut padded = bytes.clone();
    padded.push(0);
    assert!(matches!(
        ModelFile::from_bytes(&padded, Path::new("t")),
        Err(ModelFileError::Length { .. })
    ));
}

#[test]
fn any_single_flipped_bit_fails_to_load() {
    let bytes = iris_file().to_bytes().unwrap();
    for i in 0..bytes.len() {
        for bit in 0..8 {
            let mut b = bytes.clone();
            b[i] ^= 1 << bit;
            assert!(
                ModelFile::from_bytes(&b, Path::new("f")).is_err(),
                "flip of bit {bit} of byte {i} loaded"
            );
        }
    }
}

#[test]
fn foreign_newer_and_empty_files_say_which() {
    let p = Path::new("x.plan");
    assert!(matches!(
        ModelFile::from_bytes(b"", p),
        Err(ModelFileError::Empty(_))
    ));
    let err = ModelFile::from_bytes(b"PK\x03\x04 a zip file, not a model", p).unwrap_err();
    assert!(matches!(err, ModelFileError::NotAModel(_)), "{err}");
    assert!(err.to_string().contains("not a PLAN model file"));
    let mut newer = iris_file().to_bytes().unwrap();
    newer[8..10].copy_from_slice(&(FORMAT_VERSION + 1).to_le_bytes());
    let err = ModelFile::from_bytes(&newer, p).unwrap_err();
    assert!(
        matches!(
            err,
            ModelFileError::NewerVersion {
                found,
                supported: FORMAT_VERSION,
                ..
            } if found == FORMAT_VERSION + 1
        ),
        "{err}"
    );
    let mut flipped = iris_file().to_bytes().unwrap();
    let last = flipped.len() - 1;
    flipped[last] ^= 1;
    assert!(
        ModelFile::from_bytes(&flipped, p)
            .unwrap_err()
            .to_string()
            .contains("corrupted")
    );
}

#[test]
fn saving_is_atomic_and_replaces_the_old_file() {
    let dir = tempdir("atomic");
    let path = dir.join("model.plan");
    std::fs::write(&path, b"old contents").unwrap();
    let file = iris_file();
    file.save(&path).unwrap();
    assert_eq!(ModelFile::load(&path).unwrap(), file);
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(Result::ok)
        .filter(|e| e.file_name() != "model.plan")
        .collect();
    assert!(leftovers.is_empty(), "temporary files left: {leftovers:?}");
    // A save that cannot happen leaves the existing file as it was.
    let missing_dir = dir.join("no/such/dir/model.plan");
    assert!(matches!(
        file.save(&missing_dir),
        Err(ModelFileError::Io { .. })
    ));
    assert_eq!(ModelFile::load(&path).unwrap(), file);
    assert!(matches!(
        ModelFile::load(&dir.join("absent.plan")),
        Err(ModelFileError::Io { .. })
    ));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn inconsistent_bodies_are_rejected_even_with_a_valid_checksum() {
    // A file whose preprocessing does not match the model: written by a bug,
    // checksummed correctly, and still refused.
    let data = Dataset::new(Matrix::new(2, 1, vec![0.0, 1.0]).unwrap(), [0, 1]).unwrap();
    let model = PlanModel::params().fit(&data).unwrap();
    let (_, prep) = {
        let dir = tempdir("prep");
        let p = dir.join("d.csv");
        std::fs::write(&p, "a,b,y\n1,2,0\n2,1,1\n").unwrap();
        let r =
            plan_io::read_csv(&p, &plan_io::CsvOptions::target_name("y").build().unwrap()).unwrap();
        std::fs::remove_dir_all(&dir).unwrap();
        r
    };
    let mut file = ModelFile::new(SavedModel::Plan(model));
    file.preprocessing = Some(prep);
    let err = ModelFile::from_bytes(&file.to_bytes().unwrap(), Path::new("p")).unwrap_err();
    assert!(matches!(err, ModelFileError::Invalid { .. }), "{err}");
}

#[test]
fn training_metadata_records_the_run() {
    let record = |generation| ene_fitness::GenerationRecord {
        generation,
        best_fitness: 0.9,
        mean_fitness: 0.5,
        accuracy: 0.95,
        loss: 0.2,
        potentiation_len: 2,
        elapsed_seconds: 0.1,
    };
    let history = [record(0), record(1), record(2)];
    let meta = TrainingMetadata::of_run("weights-fit-start", 11, &history);
    assert_eq!(meta.mode.as_deref(), Some("weights-fit-start"));
    assert_eq!((meta.generations, meta.seed), (3, Some(11)));
    assert_eq!(meta.final_record.as_ref(), history.last());
    assert_eq!(meta.crate_version, env!("CARGO_PKG_VERSION"));
    let empty = TrainingMetadata::of_run("mlp", 0, &[]);
    assert_eq!((empty.generations, empty.final_record), (0, None));
    let data = plan_fixtures::Fixture::Iris.load().unwrap();
    let mut file = ModelFile::new(SavedModel::Plan(PlanModel::params().fit(&data).unwrap()));
    file.metadata = meta;
    assert_eq!(
        ModelFile::from_bytes(&file.to_bytes().unwrap(), Path::new("t")).unwrap(),
        file
    );
}
