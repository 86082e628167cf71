//! # plan-io
//!
//! Model files that never lose or corrupt anything, CSV data sets as users
//! really have them, and exports.
//!
//! - [`ModelFile`]: a PLAN or MLP model with everything needed to predict on
//!   raw data (weights and raw sums, potentiation, scaler, labels as given,
//!   feature names, the CSV [`Preprocessing`] or, for a model of documents,
//!   the [`TextInput`]: TF-IDF vocabulary, idf and selection) and its
//!   [`TrainingMetadata`].
//!   The file is magic bytes, a format version, the model kind, a length
//!   and a CRC-32 over header and body, then the body in the schema of its
//!   version (`format/v1.rs`, `format/v2.rs`, their own types, converted through the models'
//!   checking constructors; bincode 2, kept behind one module). Every
//!   version ever written loads (golden files in `fixtures/model-files/`).
//!   [`ModelFile::save`] is atomic (temporary file and rename, also for
//!   [`write_atomic`] and [`AtomicFile`]); [`ModelFile::load`] of an
//!   empty, truncated, bit-flipped, foreign, newer-version or inconsistent
//!   file returns a typed [`ModelFileError`] that says which, and never a
//!   model.
//! - [`read_csv`]: a header row (or [`CsvOptionsBuilder::column_names`] for
//!   headerless files such as the UCI heart file), the target column by
//!   name or index, numeric columns with missing values (empty, `?`, `NA`,
//!   `NaN`) imputed by the training mean, text columns one-hot encoded,
//!   labels numeric or text; [`read_features`] (or, a chunk at a time,
//!   [`read_features_chunked`]) replays the encoding at predict time. Every
//!   error names the file, line and column.
//! - [`fit_csv_chunked`]: the cumulative fit of a file larger than memory,
//!   in two streaming passes with bounded memory, to the bits of the
//!   in-memory fit.
//! - [`export_npy`] / [`import_npy`]: weights as numpy `.npy` (C×F float32,
//!   the reference's layout) both ways; [`summary_json`]: shape,
//!   potentiation, labels, feature names and each class's top features.
//!
//! `docs/MODEL_FILES.md` gives the byte layout of the file and the list of
//! guarantees and error cases.
//!
//! ```
//! use plan_core::{Classifier, PlanModel};
//! use plan_io::{ModelFile, SavedModel};
//!
//! let data = plan_fixtures::Fixture::Iris.load()?;
//! let model = PlanModel::params().potentiation("tanh+linear".parse()?).fit(&data)?;
//! let dir = std::env::temp_dir().join(format!("plan-io-example-{}", std::process::id()));
//! std::fs::create_dir_all(&dir)?;
//! let path = dir.join("iris.plan");
//! ModelFile::new(SavedModel::Plan(model.clone())).save(&path)?;
//!
//! let loaded = ModelFile::load(&path)?;
//! assert_eq!(loaded.model, SavedModel::Plan(model));
//! // A damaged file is an error, never a wrong model.
//! let mut bytes = std::fs::read(&path)?;
//! bytes[40] ^= 0x10;
//! assert!(ModelFile::from_bytes(&bytes, &path).is_err());
//! # std::fs::remove_dir_all(&dir)?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod atomic;
mod chunked;
mod codec;
mod columns;
mod csv_data;
mod error;
mod format;
pub mod frame;
mod model_file;
mod npy;
mod summary;
mod text_input;

pub use atomic::{AtomicFile, AtomicPath, write as write_atomic};
pub use chunked::fit_csv_chunked;
pub use columns::{ColumnEncoding, Preprocessing};
pub use csv_data::{
    CsvOptions, CsvOptionsBuilder, Target, UCI_HEART_COLUMNS, read_csv, read_features,
    read_features_chunked, read_labelled,
};
pub use error::{CsvError, ModelFileError};
pub use model_file::{FORMAT_VERSION, MAGIC, ModelFile, SavedModel, TrainingMetadata};
pub use npy::{export_npy, import_npy, npy_bytes, npy_from_bytes, read_npy};
pub use summary::{FeatureWeight, Summary, summary, summary_json};
pub use text_input::TextInput;
