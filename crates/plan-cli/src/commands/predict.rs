//! `plan predict`.

use std::io::Write;

use plan_activations::argmax;
use plan_core::Classifier;
use plan_io::{AtomicFile, read_features_chunked};

use crate::cli::PredictArgs;
use crate::error::CliError;

/// Rows read, predicted and written at a time: memory stays bounded
/// whatever the file's length.
const CHUNK_ROWS: usize = 8192;

pub(super) fn run(a: &PredictArgs) -> Result<(), CliError> {
    if let Some(out) = &a.out {
        crate::paths::refuse_overwrite(
            "--out",
            out,
            &[("--data", a.data.as_path()), ("--model", a.model.as_path())],
        )?;
    }
    let (file, prep) = super::load_with_preprocessing(&a.model)?;
    let out_error = |e: std::io::Error| match &a.out {
        Some(p) => CliError(format!("{}: {e}", p.display())),
        // A closed pipe is a quiet end (see `CliError::is_broken_pipe`).
        None => CliError::from(e),
    };
    match &a.out {
        // Into a file that appears only when complete: an interrupted or
        // failed run leaves the previous file (or none), never part of the
        // predictions.
        Some(p) => {
            let out = AtomicFile::create(p).map_err(out_error)?;
            write_predictions(out, a, &file, &prep)?
                .commit()
                .map_err(out_error)?;
        }
        None => {
            let out = std::io::BufWriter::new(std::io::stdout().lock());
            write_predictions(out, a, &file, &prep)?
                .flush()
                .map_err(out_error)?;
        }
    }
    Ok(())
}

/// The predictions of `file`'s model for `a.data`, chunk by chunk, as CSV
/// into `out`, which is returned for the caller to finish.
fn write_predictions<W: Write>(
    out: W,
    a: &PredictArgs,
    file: &plan_io::ModelFile,
    prep: &plan_io::Preprocessing,
) -> Result<W, CliError> {
    let classes = file.model.classes();
    let mut w = csv::Writer::from_writer(out);
    let mut header = vec!["predicted".to_owned()];
    header.extend(classes.labels().iter().map(|l| format!("p_{l}")));
    w.write_record(&header)?;
    read_features_chunked(&a.data, prep, CHUNK_ROWS, |x| {
        let proba = file.model.predict_proba(&x)?;
        for row in proba.iter_rows() {
            let mut record = vec![
                classes
                    .label(argmax(row))
                    .map(ToString::to_string)
                    .unwrap_or_default(),
            ];
            record.extend(row.iter().map(|p| format!("{p:.6}")));
            w.write_record(&record)?;
        }
        Ok::<(), CliError>(())
    })?;
    w.into_inner().map_err(|e| match e.into_error() {
        io if io.kind() == std::io::ErrorKind::BrokenPipe => CliError::from(io),
        io => CliError(format!("writing predictions: {io}")),
    })
}
