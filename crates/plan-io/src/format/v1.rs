//! Format version 1: the body of the model files written before text
//! models (version 2 is these parts and a text input).
//!
//! These types are the bytes' schema, field by field in the order bincode
//! writes them (docs/MODEL_FILES.md spells it out); they are not the
//! in-memory types, which may change freely. Changing anything here
//! changes the bytes, which `tests/golden_files.rs` catches: a change of
//! the schema is a new version (`v2.rs`) with a migration from this one.
//!
//! Reading converts into the in-memory types through their checking
//! constructors, so a body that decodes but makes no valid model (a scaler
//! of the wrong length, unsorted classes, raw sums that are not the
//! weights' source, an unknown activation) is an error, never a model.

use ene_fitness::GenerationRecord;
use plan_activations::{Activation, Potentiation};
use plan_core::{
    Classes, Classifier, CoreError, InputTransform, Label, Matrix as CoreMatrix, MlpModel,
    PlanModel, StandardScaler,
};
use serde::{Deserialize, Serialize};

use crate::columns::{ColumnEncoding, Preprocessing};
use crate::format::FormatError;
use crate::model_file::{ModelFile, SavedModel, TrainingMetadata};

/// The whole body.
#[derive(Debug, Serialize, Deserialize)]
pub(crate) struct File {
    pub(crate) model: Model,
    pub(crate) preprocessing: Option<Columns>,
    pub(crate) metadata: Metadata,
}

#[derive(Debug, Serialize, Deserialize)]
pub(crate) enum Model {
    Plan(Plan),
    Mlp(Mlp),
}

#[derive(Debug, Serialize, Deserialize)]
pub(crate) struct Plan {
    input: Input,
    weights: Matrix,
    raw: Option<Matrix>,
    classes: Labels,
    feature_names: Option<Vec<String>>,
}

#[derive(Debug, Serialize, Deserialize)]
struct Input {
    /// Activation names, as the reference spells them.
    potentiation: Vec<String>,
    scaler: Option<Scaler>,
    auto_normalize: bool,
}

#[derive(Debug, Serialize, Deserialize)]
struct Scaler {
    mean: Vec<f32>,
    std: Vec<f32>,
}

#[derive(Debug, Serialize, Deserialize)]
struct Matrix {
    rows: usize,
    cols: usize,
    data: Vec<f32>,
}

#[derive(Debug, Serialize, Deserialize)]
struct Labels {
    labels: Vec<LabelV1>,
}

#[derive(Debug, Serialize, Deserialize)]
enum LabelV1 {
    Int(i64),
    Text(String),
}

#[derive(Debug, Serialize, Deserialize)]
pub(crate) struct Mlp {
    layers: Vec<Matrix>,
    activations: Vec<String>,
    scaler: Option<Scaler>,
    classes: Labels,
}

#[derive(Debug, Serialize, Deserialize)]
pub(crate) struct Columns {
    columns: Vec<Column>,
    target: String,
    missing: Vec<String>,
}

#[derive(Debug, Serialize, Deserialize)]
enum Column {
    Numeric {
        name: String,
        fill: f32,
    },
    Categorical {
        name: String,
        categories: Vec<String>,
    },
}

#[derive(Debug, Serialize, Deserialize)]
pub(crate) struct Metadata {
    mode: Option<String>,
    generations: usize,
    seed: Option<u64>,
    final_record: Option<Record>,
    crate_version: String,
}

#[derive(Debug, Serialize, Deserialize)]
struct Record {
    generation: usize,
    best_fitness: f64,
    mean_fitness: f64,
    accuracy: f64,
    loss: f64,
    potentiation_len: usize,
    elapsed_seconds: f64,
}

// In-memory → version 1 (writing): every in-memory value has a place.

impl From<&ModelFile> for File {
    fn from(f: &ModelFile) -> Self {
        File {
            model: match &f.model {
                SavedModel::Plan(m) => Model::Plan(Plan {
                    input: Input {
                        potentiation: names(m.potentiation().activations()),
                        scaler: m.input().scaler().map(Scaler::from),
                        auto_normalize: m.input().auto_normalize(),
                    },
                    weights: m.weights().into(),
                    raw: m.raw_weights().map(Matrix::from),
                    classes: m.classes().into(),
                    feature_names: m.feature_names().map(<[String]>::to_vec),
                }),
                SavedModel::Mlp(m) => Model::Mlp(Mlp {
                    layers: m.layers().iter().map(Matrix::from).collect(),
                    activations: names(m.activations()),
                    scaler: m.scaler().map(Scaler::from),
                    classes: m.classes().into(),
                }),
            },
            preprocessing: f.preprocessing.as_ref().map(|p| Columns {
                columns: p
                    .columns()
                    .iter()
                    .map(|c| match c {
                        ColumnEncoding::Numeric { name, fill } => Column::Numeric {
                            name: name.clone(),
                            fill: *fill,
                        },
                        ColumnEncoding::Categorical { name, categories } => Column::Categorical {
                            name: name.clone(),
                            categories: categories.clone(),
                        },
                    })
                    .collect(),
                target: p.target().to_owned(),
                missing: p.missing().to_vec(),
            }),
            metadata: Metadata {
                mode: f.metadata.mode.clone(),
                generations: f.metadata.generations,
                seed: f.metadata.seed,
                final_record: f.metadata.final_record.as_ref().map(|r| Record {
                    generation: r.generation,
                    best_fitness: r.best_fitness,
                    mean_fitness: r.mean_fitness,
                    accuracy: r.accuracy,
                    loss: r.loss,
                    potentiation_len: r.potentiation_len,
                    elapsed_seconds: r.elapsed_seconds,
                }),
                crate_version: f.metadata.crate_version.clone(),
            },
        }
    }
}

fn names(activations: &[Activation]) -> Vec<String> {
    activations.iter().map(|a| a.name().to_owned()).collect()
}

impl From<&StandardScaler> for Scaler {
    fn from(s: &StandardScaler) -> Self {
        Scaler {
            mean: s.mean().to_vec(),
            std: s.std().to_vec(),
        }
    }
}

impl From<&CoreMatrix> for Matrix {
    fn from(m: &CoreMatrix) -> Self {
        Matrix {
            rows: m.rows(),
            cols: m.cols(),
            data: m.as_slice().to_vec(),
        }
    }
}

impl From<&Classes> for Labels {
    fn from(c: &Classes) -> Self {
        Labels {
            labels: c
                .labels()
                .iter()
                .map(|l| match l {
                    Label::Int(i) => LabelV1::Int(*i),
                    Label::Text(t) => LabelV1::Text(t.clone()),
                })
                .collect(),
        }
    }
}

// Version 1 → in-memory (reading): through the checking constructors.

impl TryFrom<File> for ModelFile {
    type Error = FormatError;

    fn try_from(f: File) -> Result<Self, FormatError> {
        let model = match f.model {
            Model::Plan(p) => SavedModel::Plan(p.try_into()?),
            Model::Mlp(m) => SavedModel::Mlp(m.try_into()?),
        };
        let preprocessing = f.preprocessing.map(Preprocessing::try_from).transpose()?;
        if let Some(p) = &preprocessing
            && p.n_features() != model_features(&model)
        {
            return Err(FormatError::Inconsistent(format!(
                "preprocessing makes {} features, the model takes {}",
                p.n_features(),
                model_features(&model)
            )));
        }
        let m = f.metadata;
        if let Some(r) = &m.final_record {
            r.check()?;
        }
        Ok(ModelFile {
            model,
            preprocessing,
            text: None,
            metadata: TrainingMetadata {
                mode: m.mode,
                generations: m.generations,
                seed: m.seed,
                final_record: m.final_record.map(|r| GenerationRecord {
                    generation: r.generation,
                    best_fitness: r.best_fitness,
                    mean_fitness: r.mean_fitness,
                    accuracy: r.accuracy,
                    loss: r.loss,
                    potentiation_len: r.potentiation_len,
                    elapsed_seconds: r.elapsed_seconds,
                }),
                crate_version: m.crate_version,
            },
        })
    }
}

impl Record {
    /// A record as training writes them: finite numbers, an accuracy in
    /// [0, 1], a loss and a time that are not negative.
    fn check(&self) -> Result<(), FormatError> {
        let finite = [
            self.best_fitness,
            self.mean_fitness,
            self.accuracy,
            self.loss,
            self.elapsed_seconds,
        ]
        .iter()
        .all(|v| v.is_finite());
        if finite
            && (0.0..=1.0).contains(&self.accuracy)
            && self.loss >= 0.0
            && self.elapsed_seconds >= 0.0
        {
            Ok(())
        } else {
            Err(FormatError::Inconsistent(format!(
                "the training record is not one training writes: {self:?}"
            )))
        }
    }
}

fn model_features(model: &SavedModel) -> usize {
    match model {
        SavedModel::Plan(m) => m.n_features(),
        SavedModel::Mlp(m) => m.n_features(),
    }
}

fn activations(names: Vec<String>) -> Result<Vec<Activation>, FormatError> {
    names
        .iter()
        .map(|n| n.parse::<Activation>())
        .collect::<Result<_, _>>()
        .map_err(|e| FormatError::Core(CoreError::from(e)))
}

impl TryFrom<Scaler> for StandardScaler {
    type Error = FormatError;
    fn try_from(s: Scaler) -> Result<Self, FormatError> {
        Ok(StandardScaler::from_parts(s.mean, s.std)?)
    }
}

impl TryFrom<Matrix> for CoreMatrix {
    type Error = FormatError;
    fn try_from(m: Matrix) -> Result<Self, FormatError> {
        Ok(CoreMatrix::new(m.rows, m.cols, m.data)?)
    }
}

impl TryFrom<Labels> for Classes {
    type Error = FormatError;
    fn try_from(l: Labels) -> Result<Self, FormatError> {
        let labels: Vec<Label> = l
            .labels
            .into_iter()
            .map(|l| match l {
                LabelV1::Int(i) => Label::Int(i),
                LabelV1::Text(t) => Label::Text(t),
            })
            .collect();
        let classes = Classes::new(labels.clone())?;
        // A class's index is its position: reordering them would give each
        // weight row another class, silently.
        if classes.labels() != labels {
            return Err(FormatError::Inconsistent(
                "class labels are not in sorted order".into(),
            ));
        }
        Ok(classes)
    }
}

impl TryFrom<Plan> for PlanModel {
    type Error = FormatError;
    fn try_from(p: Plan) -> Result<Self, FormatError> {
        let potentiation =
            Potentiation::new(activations(p.input.potentiation)?).map_err(CoreError::from)?;
        let scaler = p.input.scaler.map(StandardScaler::try_from).transpose()?;
        let input = InputTransform::new(potentiation, scaler, p.input.auto_normalize);
        let weights = CoreMatrix::try_from(p.weights)?;
        let raw = p.raw.map(CoreMatrix::try_from).transpose()?;
        let model = PlanModel::from_parts(weights, raw, input, p.classes.try_into()?)?;
        Ok(match p.feature_names {
            Some(names) => model.with_feature_names(names)?,
            None => model,
        })
    }
}

impl TryFrom<Mlp> for MlpModel {
    type Error = FormatError;
    fn try_from(m: Mlp) -> Result<Self, FormatError> {
        let layers = m
            .layers
            .into_iter()
            .map(CoreMatrix::try_from)
            .collect::<Result<Vec<_>, _>>()?;
        let scaler = m.scaler.map(StandardScaler::try_from).transpose()?;
        Ok(MlpModel::new(
            layers,
            activations(m.activations)?,
            scaler,
            m.classes.try_into()?,
        )?)
    }
}

impl TryFrom<Columns> for Preprocessing {
    type Error = FormatError;
    fn try_from(c: Columns) -> Result<Self, FormatError> {
        let columns = c
            .columns
            .into_iter()
            .map(|col| match col {
                Column::Numeric { name, fill } => ColumnEncoding::Numeric { name, fill },
                Column::Categorical { name, categories } => {
                    ColumnEncoding::Categorical { name, categories }
                }
            })
            .collect();
        Preprocessing::new(columns, c.target, c.missing).map_err(FormatError::Inconsistent)
    }
}

#[cfg(test)]
mod tests {
    //! Each part of a version-1 body, made invalid behind a valid checksum,
    //! gives a typed error and no model.
    #![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

    use std::path::Path;

    use plan_core::{Dataset, Matrix as CoreMatrix, MlpModel, PlanModel};

    use super::*;
    use crate::codec;
    use crate::error::ModelFileError;
    use crate::model_file::framed;

    fn plan_file() -> ModelFile {
        let x = CoreMatrix::from_rows(&[[0.0, 1.0], [0.1, 0.9], [1.0, 0.0], [0.9, 0.2]]).unwrap();
        let data = Dataset::new(x, ["b", "b", "a", "a"]).unwrap();
        let model = PlanModel::params()
            .potentiation("tanh+linear".parse().unwrap())
            .fit(
                &data
                    .with_feature_names(vec!["x".into(), "y".into()])
                    .unwrap(),
            )
            .unwrap();
        let mut file = ModelFile::new(SavedModel::Plan(model));
        file.preprocessing = Some(
            Preprocessing::new(
                vec![
                    ColumnEncoding::Numeric {
                        name: "x".into(),
                        fill: 0.5,
                    },
                    ColumnEncoding::Numeric {
                        name: "y".into(),
                        fill: 0.5,
                    },
                ],
                "label".into(),
                vec!["?".into()],
            )
            .unwrap(),
        );
        file
    }

    fn mlp_file() -> ModelFile {
        let layers = vec![
            CoreMatrix::new(3, 2, vec![0.1; 6]).unwrap(),
            CoreMatrix::new(2, 3, vec![0.2; 6]).unwrap(),
        ];
        let classes = Classes::new(vec!["a".into(), "b".into()]).unwrap();
        let model = MlpModel::new(layers, vec![Activation::Tanh], None, classes).unwrap();
        ModelFile::new(SavedModel::Mlp(model))
    }

    /// Loads `file` after `change` made its version-1 body invalid.
    fn load_changed(file: &ModelFile, change: impl FnOnce(&mut File)) -> ModelFileError {
        let mut body = File::from(file);
        change(&mut body);
        let bytes = framed(1, file.model.kind(), &codec::encode(&body).unwrap());
        match ModelFile::from_bytes(&bytes, Path::new("m.plan")) {
            Ok(_) => panic!("an invalid body loaded"),
            Err(e) => e,
        }
    }

    fn plan(f: &mut File) -> &mut Plan {
        match &mut f.model {
            Model::Plan(p) => p,
            Model::Mlp(_) => panic!("not a PLAN body"),
        }
    }

    fn mlp(f: &mut File) -> &mut Mlp {
        match &mut f.model {
            Model::Mlp(m) => m,
            Model::Plan(_) => panic!("not an MLP body"),
        }
    }

    fn is_model_error(e: &ModelFileError) -> bool {
        matches!(e, ModelFileError::Model { .. })
    }

    fn is_invalid(e: &ModelFileError, says: &str) -> bool {
        matches!(e, ModelFileError::Invalid { reason, .. } if reason.contains(says))
    }

    #[test]
    fn the_valid_bodies_load() {
        for file in [plan_file(), mlp_file()] {
            let bytes = framed(
                1,
                file.model.kind(),
                &codec::encode(&File::from(&file)).unwrap(),
            );
            assert_eq!(
                ModelFile::from_bytes(&bytes, Path::new("m.plan")).unwrap(),
                file
            );
        }
    }

    #[test]
    fn a_matrix_of_the_wrong_length_is_refused() {
        let e = load_changed(&plan_file(), |f| {
            plan(f).weights.data.pop();
        });
        assert!(is_model_error(&e), "{e}");
        let e = load_changed(&mlp_file(), |f| mlp(f).layers[0].rows = 4);
        assert!(is_model_error(&e), "{e}");
    }

    #[test]
    fn a_scaler_of_the_wrong_length_or_a_zero_deviation_is_refused() {
        let e = load_changed(&plan_file(), |f| {
            plan(f).input.scaler.as_mut().unwrap().std.pop();
        });
        assert!(is_model_error(&e), "{e}");
        let e = load_changed(&plan_file(), |f| {
            plan(f).input.scaler.as_mut().unwrap().std[0] = 0.0;
        });
        assert!(is_model_error(&e), "{e}");
        // Both of one length, but not the model's features.
        let e = load_changed(&plan_file(), |f| {
            let s = plan(f).input.scaler.as_mut().unwrap();
            s.mean.push(0.0);
            s.std.push(1.0);
        });
        assert!(is_model_error(&e), "{e}");
    }

    #[test]
    fn classes_must_be_distinct_and_in_order() {
        let e = load_changed(&plan_file(), |f| plan(f).classes.labels.reverse());
        assert!(is_invalid(&e, "sorted order"), "{e}");
        let e = load_changed(&plan_file(), |f| {
            plan(f).classes.labels = vec![LabelV1::Text("a".into()), LabelV1::Text("a".into())];
        });
        assert!(is_model_error(&e), "{e}");
        let e = load_changed(&mlp_file(), |f| {
            mlp(f).classes.labels.push(LabelV1::Text("c".into()));
        });
        assert!(is_model_error(&e), "{e}");
    }

    #[test]
    fn potentiations_must_be_named_and_non_empty() {
        let e = load_changed(&plan_file(), |f| plan(f).input.potentiation.clear());
        assert!(is_model_error(&e), "{e}");
        let e = load_changed(&plan_file(), |f| {
            plan(f).input.potentiation[0] = "tahn".into()
        });
        assert!(is_model_error(&e) && e.to_string().contains("tahn"), "{e}");
        let e = load_changed(&mlp_file(), |f| mlp(f).activations.clear());
        assert!(is_model_error(&e), "{e}");
    }

    #[test]
    fn weights_must_be_finite_and_the_raw_sums_their_source() {
        let e = load_changed(&plan_file(), |f| plan(f).weights.data[0] = f32::NAN);
        assert!(is_model_error(&e), "{e}");
        let e = load_changed(&plan_file(), |f| {
            plan(f).raw.as_mut().unwrap().data[0] += 1.0;
        });
        assert!(
            is_model_error(&e) && e.to_string().contains("raw sums"),
            "{e}"
        );
        let e = load_changed(&plan_file(), |f| {
            plan(f).feature_names.as_mut().unwrap().push("z".into());
        });
        assert!(is_model_error(&e), "{e}");
    }

    fn columns(f: &mut File) -> &mut Vec<Column> {
        &mut f.preprocessing.as_mut().unwrap().columns
    }

    #[test]
    fn preprocessing_must_be_consistent_and_fit_the_model() {
        let e = load_changed(&plan_file(), |f| {
            columns(f)[1] = Column::Numeric {
                name: "x".into(),
                fill: 0.0,
            };
        });
        assert!(is_invalid(&e, "appears twice"), "{e}");
        let e = load_changed(&plan_file(), |f| {
            columns(f)[0] = Column::Numeric {
                name: "x".into(),
                fill: f32::INFINITY,
            };
        });
        assert!(is_invalid(&e, "not finite"), "{e}");
        let e = load_changed(&plan_file(), |f| {
            columns(f)[0] = Column::Categorical {
                name: "x".into(),
                categories: vec!["z".into(), "a".into()],
            };
        });
        assert!(is_invalid(&e, "sorted"), "{e}");
        let e = load_changed(&plan_file(), |f| {
            f.preprocessing.as_mut().unwrap().target = "x".into();
        });
        assert!(is_invalid(&e, "also an input column"), "{e}");
        let e = load_changed(&plan_file(), |f| {
            columns(f).push(Column::Numeric {
                name: "w".into(),
                fill: 0.0,
            });
        });
        assert!(is_invalid(&e, "preprocessing makes 3 features"), "{e}");
    }

    #[test]
    fn a_training_record_of_impossible_numbers_is_refused() {
        let mut file = plan_file();
        file.metadata = TrainingMetadata::of_run(
            "cumulative",
            0,
            &[GenerationRecord {
                generation: 0,
                best_fitness: 1.0,
                mean_fitness: 1.0,
                accuracy: 0.5,
                loss: 0.1,
                potentiation_len: 1,
                elapsed_seconds: 0.0,
            }],
        );
        for change in [
            (|r: &mut Record| r.accuracy = f64::NAN) as fn(&mut Record),
            |r| r.accuracy = 1.5,
            |r| r.loss = -1.0,
            |r| r.best_fitness = f64::INFINITY,
        ] {
            let e = load_changed(&file, |f| change(f.metadata.final_record.as_mut().unwrap()));
            assert!(is_invalid(&e, "training record"), "{e}");
        }
    }

    #[test]
    fn a_body_of_the_other_kind_than_the_header_is_refused() {
        let file = plan_file();
        let bytes = framed(1, 1, &codec::encode(&File::from(&file)).unwrap());
        let e = ModelFile::from_bytes(&bytes, Path::new("m.plan")).unwrap_err();
        assert!(is_invalid(&e, "header says kind 1"), "{e}");
    }
}
