//! The model file: a fixed header, a checksum, and a serde body.
//!
//! ```text
//! offset  size  field
//!      0     8  magic "PLANMODL"
//!      8     2  format version (u16 LE), currently 1
//!     10     1  model kind: 0 PLAN, 1 MLP
//!     11     1  reserved, 0
//!     12     8  body length (u64 LE)
//!     20     4  CRC-32 of bytes 0..20 and of the body
//!     24     …  body: the ModelFile in the schema of its version
//!                  (`format/v1.rs`), encoded by `codec` (bincode 2)
//! ```
//!
//! The checksum covers the header too, so a single flipped bit anywhere is
//! caught; the length catches truncation and padding.

use std::path::{Path, PathBuf};

use ene_fitness::GenerationRecord;
use plan_core::{Classes, Classifier, CoreError, Matrix, MlpModel, PlanModel};

use crate::atomic;
use crate::columns::Preprocessing;
use crate::error::ModelFileError;
use crate::format::{self, FormatError};

/// The first bytes of every model file.
pub const MAGIC: [u8; 8] = *b"PLANMODL";
/// The format version this library writes and the newest it reads.
pub const FORMAT_VERSION: u16 = 1;
const HEADER_LEN: usize = 24;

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
    /// Training metadata.
    pub metadata: TrainingMetadata,
}

impl ModelFile {
    /// A file of `model` with default metadata and no preprocessing.
    pub fn new(model: SavedModel) -> Self {
        Self {
            model,
            preprocessing: None,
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
        if bytes.is_empty() {
            return Err(ModelFileError::Empty(path));
        }
        let length = |expected: u64| ModelFileError::Length {
            path: path.clone(),
            expected,
            found: bytes.len() as u64,
        };
        let head = &bytes[..bytes.len().min(MAGIC.len())];
        if head != &MAGIC[..head.len()] {
            return Err(ModelFileError::NotAModel(path));
        }
        if bytes.len() < HEADER_LEN {
            return Err(length(HEADER_LEN as u64));
        }
        let u16_at = |i: usize| u16::from_le_bytes([bytes[i], bytes[i + 1]]);
        let version = u16_at(8);
        if version > FORMAT_VERSION {
            return Err(ModelFileError::NewerVersion {
                path,
                found: version,
                supported: FORMAT_VERSION,
            });
        }
        let mut len8 = [0u8; 8];
        len8.copy_from_slice(&bytes[12..20]);
        let body_len = u64::from_le_bytes(len8);
        let expected = (HEADER_LEN as u64).saturating_add(body_len);
        if bytes.len() as u64 != expected {
            return Err(length(expected));
        }
        let body = &bytes[HEADER_LEN..];
        let mut crc4 = [0u8; 4];
        crc4.copy_from_slice(&bytes[20..24]);
        let stored = u32::from_le_bytes(crc4);
        let found = checksum(&bytes[..20], body);
        if stored != found {
            return Err(ModelFileError::Checksum {
                path,
                expected: stored,
                found,
            });
        }
        let kind = bytes[10];
        if kind > 1 {
            return Err(ModelFileError::UnknownKind { path, kind });
        }
        let invalid = |reason: String| ModelFileError::Invalid {
            path: path.clone(),
            reason,
        };
        if version == 0 {
            return Err(invalid("format version 0 does not exist".into()));
        }
        let file = format::decode(version, body).map_err(|e| match e {
            FormatError::Decode(reason) | FormatError::Inconsistent(reason) => invalid(reason),
            FormatError::Core(source) => ModelFileError::Model {
                path: path.clone(),
                source,
            },
        })?;
        if file.model.kind() != kind {
            return Err(invalid(format!(
                "header says kind {kind}, body holds kind {}",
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

/// `body` behind a header of `version` and `kind`, with its checksum.
pub(crate) fn framed(version: u16, kind: u8, body: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(HEADER_LEN + body.len());
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&version.to_le_bytes());
    out.push(kind);
    out.push(0);
    out.extend_from_slice(&(body.len() as u64).to_le_bytes());
    let crc = checksum(&out, body);
    out.extend_from_slice(&crc.to_le_bytes());
    out.extend_from_slice(body);
    out
}

fn checksum(header: &[u8], body: &[u8]) -> u32 {
    let mut h = crc32fast::Hasher::new();
    h.update(&header[..20.min(header.len())]);
    h.update(body);
    h.finalize()
}
