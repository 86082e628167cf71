//! The on-disk schema of model bodies, one module per format version,
//! separate from the in-memory types and converted with checks both ways.
//!
//! Writing always uses the newest version, [`FORMAT_VERSION`]; reading
//! takes every version from 1 up to it, each through its own schema (version 1
//! is version 2 without a text input). The header
//! around the body is `model_file.rs`'s.
//!
//! [`FORMAT_VERSION`]: crate::FORMAT_VERSION

pub(crate) mod v1;
pub(crate) mod v2;

use plan_core::CoreError;

use crate::codec;
use crate::model_file::ModelFile;

/// Why a body that passed the checksum still gives no model.
#[derive(Debug)]
pub(crate) enum FormatError {
    /// The bytes do not decode as the version's schema.
    Decode(String),
    /// A part is refused by its model-level constructor.
    Core(CoreError),
    /// The parts decode and are each valid, but do not fit together.
    Inconsistent(String),
}

impl From<CoreError> for FormatError {
    fn from(e: CoreError) -> Self {
        FormatError::Core(e)
    }
}

/// The body of `file` in the newest version.
pub(crate) fn encode(file: &ModelFile) -> Result<Vec<u8>, String> {
    codec::encode(&v2::File::from(file))
}

/// The model of a body of format `version` (1 up to the newest; the
/// caller has checked the range).
pub(crate) fn decode(version: u16, body: &[u8]) -> Result<ModelFile, FormatError> {
    match version {
        1 => {
            let file: v1::File = codec::decode(body).map_err(FormatError::Decode)?;
            ModelFile::try_from(file)
        }
        2 => {
            let file: v2::File = codec::decode(body).map_err(FormatError::Decode)?;
            ModelFile::try_from(file)
        }
        other => Err(FormatError::Decode(format!(
            "no schema for format version {other}"
        ))),
    }
}
