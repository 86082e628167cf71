//! The model file: the project's frame (`frame.rs`: magic `PLANMODL`,
//! version, kind 0 PLAN or 1 MLP, length, CRC-32) around a body, the
//! ModelFile in the schema of its version (`format/v1.rs`, `format/v2.rs`).

use std::path::{Path, PathBuf};

use ene_fitness::GenerationRecord;
use plan_core::{Classes, Classifier, CoreError, Matrix, MlpModel, PlanModel};

use crate::atomic;
use crate::columns::Preprocessing;
use crate::error::ModelFileError;
use crate::format::{self, FormatError};
use crate::frame::{FrameError, frame, unframe};
use crate::text_input::TextInput;

/// The first bytes of every model file.
pub const MAGIC: [u8; 8] = *b"PLANMODL";
/// The format version this library writes and the newest it reads.
pub const FORMAT_VERSION: u16 = 2;

/// A trained model of either kind.
#[derive(Debug, Clone, PartialEq)]
pub enum SavedModel {
    /// A PLAN model (weights, raw sums, potentiation, scaler, labels).
    Plan(PlanModel),
    /// An MLP.
    Mlp(MlpModel),
}

/// A saved model predicts like the model it holds, so callers need not
/// match on its kind.
impl Classifier for SavedModel {
    fn predict_proba(&self, x: &Matrix) -> Result<Matrix, CoreError> {
        match self {
            SavedModel::Plan(m) => m.predict_proba(x),
            SavedModel::Mlp(m) => m.predict_proba(x),
        }
    }

    fn classes(&self) -> &Classes {
        match self {
            SavedModel::Plan(m) => m.classes(),
            SavedModel::Mlp(m) => m.classes(),
        }
    }
}

impl SavedModel {
    pub(crate) fn kind(&self) -> u8 {
        match self {
            SavedModel::Plan(_) => 0,
            SavedModel::Mlp(_) => 1,
        }
    }
}

/// How the model was trained.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainingMetadata {
    /// Training mode (`cumulative`, `activations`, …), when known.
    pub mode: Option<String>,
    /// Generations run.
    pub generations: usize,
    /// The training seed, when there was one.
    pub seed: Option<u64>,
    /// The last generation's record.
    pub final_record: Option<GenerationRecord>,
    /// Version of the library that wrote the file.
    pub crate_version: String,
}

impl Default for TrainingMetadata {
    fn default() -> Self {
        Self {
            mode: None,
            generations: 0,
            seed: None,
            final_record: None,
            crate_version: env!("CARGO_PKG_VERSION").into(),
        }
    }
}

impl TrainingMetadata {
    /// The metadata of a training run: how it was trained (`mode`, say
    /// `weights-fit-start`, or `mlp`), its seed and its history.
    pub fn of_run(mode: &str, seed: u64, history: &[GenerationRecord]) -> Self {
        Self {
            mode: Some(mode.into()),
            generations: history.len(),
            seed: Some(seed),
            final_record: history.last().cloned(),
            ..Self::default()
        }
    }
}

/// Everything a model file holds: the model, how raw CSV columns become
/// its features (when it was trained from a CSV), and how it was trained.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelFile {
    /// The model.
    pub model: SavedModel,
    /// Column encodings and imputation values, for predicting on raw CSV.
    pub preprocessing: Option<Preprocessing>,
    /// The TF-IDF vocabulary and selection of a model fitted on documents,
    /// for predicting on raw text (never with `preprocessing`).
    pub text: Option<TextInput>,
    /// Training metadata.
    pub metadata: TrainingMetadata,
}

impl ModelFile {
    /// A file of `model` with default metadata and no preprocessing.
    pub fn new(model: SavedModel) -> Self {
        Self {
            model,
            preprocessing: None,
            text: None,
            metadata: TrainingMetadata::default(),
        }
    }

    /// The file's bytes: header, checksum, body.
    pub fn to_bytes(&self) -> Result<Vec<u8>, ModelFileError> {
        let body = format::encode(self).map_err(ModelFileError::Encode)?;
        Ok(framed(FORMAT_VERSION, self.model.kind(), &body))
    }

    /// Reads a file's bytes; `path` names the file in errors.
    pub fn from_bytes(bytes: &[u8], path: &Path) -> Result<Self, ModelFileError> {
        let path = path.to_owned();
        let invalid = |reason: String| ModelFileError::Invalid {
            path: path.clone(),
            reason,
        };
        let f = unframe(bytes, MAGIC, FORMAT_VERSION).map_err(|e| match e {
            FrameError::Empty => ModelFileError::Empty(path.clone()),
            FrameError::WrongMagic => ModelFileError::NotAModel(path.clone()),
            FrameError::NewerVersion { found, supported } => ModelFileError::NewerVersion {
                path: path.clone(),
                found,
                supported,
            },
            FrameError::Length { expected, found } => ModelFileError::Length {
                path: path.clone(),
                expected,
                found,
            },
            FrameError::Checksum { expected, found } => ModelFileError::Checksum {
                path: path.clone(),
                expected,
                found,
            },
            FrameError::VersionZero => invalid(e.to_string()),
        })?;
        if f.kind > 1 {
            return Err(ModelFileError::UnknownKind { path, kind: f.kind });
        }
        let file = format::decode(f.version, f.body).map_err(|e| match e {
            FormatError::Decode(reason) | FormatError::Inconsistent(reason) => invalid(reason),
            FormatError::Core(source) => ModelFileError::Model {
                path: path.clone(),
                source,
            },
        })?;
        if file.model.kind() != f.kind {
            return Err(invalid(format!(
                "header says kind {}, body holds kind {}",
                f.kind,
                file.model.kind()
            )));
        }
        Ok(file)
    }

    /// Saves atomically: a crash during the write leaves the previous file
    /// (if any) intact, never a partial one.
    pub fn save(&self, path: &Path) -> Result<(), ModelFileError> {
        let bytes = self.to_bytes()?;
        atomic::write(path, &bytes).map_err(|source| ModelFileError::Io {
            path: path.to_owned(),
            source,
        })
    }

    /// Loads and checks a model file.
    pub fn load(path: &Path) -> Result<Self, ModelFileError> {
        let bytes = std::fs::read(path).map_err(|source| ModelFileError::Io {
            path: PathBuf::from(path),
            source,
        })?;
        Self::from_bytes(&bytes, path)
    }
}

/// `body` behind a model file's header of `version` and `kind`.
pub(crate) fn framed(version: u16, kind: u8, body: &[u8]) -> Vec<u8> {
    frame(MAGIC, version, kind, body)
}
