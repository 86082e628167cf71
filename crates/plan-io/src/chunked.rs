//! Fitting PLAN on CSV files larger than memory.

use std::path::Path;

use plan_activations::Potentiation;
use plan_core::{Dataset, InputTransform, PlanModel};

use crate::columns::Preprocessing;
use crate::csv_data::{CsvOptions, scan};
use crate::error::CsvError;

/// Fits a cumulative PLAN model on a CSV file in two streaming passes with
/// memory bounded by `chunk_rows`: the first types the columns and gathers
/// imputation values, the scaler's mean and variance (Welford) and the
/// classes; the second adds each chunk's `Yᵀ·A(X)` to the raw sums. (A file
/// with text columns is read once more in between, to count categories
/// for the scaler.) `chunk_rows` is rounded up to whole blocks of the
/// products ([`InputTransform::block_rows`], 256 rows at 64 features), so
/// the sums are added in the order of the in-memory fit: the result is the
/// in-memory fit of the same rows, bit for bit (tested; `cargo xtask
/// load-held` checks it on 10⁷ rows).
///
/// ```
/// # let dir = std::env::temp_dir().join(format!("plan-io-doc-{}", std::process::id()));
/// # std::fs::create_dir_all(&dir)?;
/// # let path = dir.join("big.csv");
/// # std::fs::write(&path, "a,b,y\n1,2,x\n2,1,z\n1.5,2.5,x\n2.5,0.5,z\n")?;
/// use plan_io::{fit_csv_chunked, CsvOptions};
/// let (model, prep) = fit_csv_chunked(&path, &CsvOptions::target_name("y").build()?, &"linear".parse()?, 2)?;
/// assert_eq!(model.n_classes(), 2);
/// assert_eq!(prep.feature_names(), ["a", "b"]);
/// # std::fs::remove_dir_all(&dir)?;
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn fit_csv_chunked(
    path: &Path,
    options: &CsvOptions,
    potentiation: &Potentiation,
    chunk_rows: usize,
) -> Result<(PlanModel, Preprocessing), CsvError> {
    if chunk_rows == 0 {
        return Err(CsvError::Options("chunk_rows must be at least 1".into()));
    }
    let scan = scan(path, options)?;
    let input = InputTransform::new(potentiation.clone(), Some(scan.scaler()?), false);
    let n_features = scan.preprocessing().n_features();
    let mut model = PlanModel::empty(input, scan.classes().clone(), n_features)
        .map_err(CsvError::data(path))?;
    let block = InputTransform::block_rows(n_features);
    let chunk_rows = chunk_rows.div_ceil(block).saturating_mul(block);
    scan.for_each_chunk(chunk_rows, |x, t| {
        let chunk =
            Dataset::from_indices(x, t, scan.classes().clone()).map_err(CsvError::data(path))?;
        model.update(&chunk).map_err(CsvError::data(path))
    })?;
    let model = model
        .with_feature_names(scan.preprocessing().feature_names())
        .map_err(CsvError::data(path))?;
    Ok((model, scan.preprocessing().clone()))
}
