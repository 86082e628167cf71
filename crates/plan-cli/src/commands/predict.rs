//! `plan predict`.

use std::io::Write;

use plan_activations::argmax;
use plan_core::Classifier;
use plan_io::{AtomicFile, ModelFile, Preprocessing, read_features_chunked};
use plan_text::{Corpus, TextClassifier};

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
    let file = plan_io::ModelFile::load(&a.model)?;
    let source = match super::text::classifier(&file)? {
        Some(clf) => Source::Text(Box::new(clf)),
        None => Source::Columns(super::preprocessing(&file, &a.model)?),
    };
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
            write_predictions(out, a, &file, &source)?
                .commit()
                .map_err(out_error)?;
        }
        None => {
            let out = std::io::BufWriter::new(std::io::stdout().lock());
            write_predictions(out, a, &file, &source)?
                .flush()
                .map_err(out_error)?;
        }
    }
    Ok(())
}

/// How the model reads `--data`.
enum Source {
    /// CSV columns, encoded as in training.
    Columns(Preprocessing),
    /// Documents: a CSV's text column, or every file of a folder.
    Text(Box<TextClassifier>),
}

/// The predictions of `file`'s model for `a.data`, chunk by chunk, as CSV
/// into `out`, which is returned for the caller to finish.
fn write_predictions<W: Write>(
    out: W,
    a: &PredictArgs,
    file: &ModelFile,
    source: &Source,
) -> Result<W, CliError> {
    let classes = file.model.classes();
    let mut w = csv::Writer::from_writer(out);
    let mut header = vec!["predicted".to_owned()];
    header.extend(classes.labels().iter().map(|l| format!("p_{l}")));
    match source {
        Source::Columns(prep) => {
            w.write_record(&header)?;
            read_features_chunked(&a.data, prep, CHUNK_ROWS, |x| {
                write_rows(&mut w, classes, &file.model.predict_proba(&x)?, None)
            })?;
        }
        Source::Text(clf) => {
            let (names, texts) = documents(a, file)?;
            if names.is_some() {
                header.insert(0, "file".into());
            }
            w.write_record(&header)?;
            for (start, chunk) in (0..).step_by(CHUNK_ROWS).zip(texts.chunks(CHUNK_ROWS)) {
                let names = names.as_ref().map(|n| &n[start..start + chunk.len()]);
                write_rows(&mut w, classes, &clf.predict_proba(chunk)?, names)?;
            }
        }
    }
    w.into_inner().map_err(|e| match e.into_error() {
        io if io.kind() == std::io::ErrorKind::BrokenPipe => CliError::from(io),
        io => CliError(format!("writing predictions: {io}")),
    })
}

/// The documents to predict: every file of a `--data` folder (with their
/// paths), or the text column of a CSV.
fn documents(
    a: &PredictArgs,
    file: &ModelFile,
) -> Result<(Option<Vec<String>>, Vec<String>), CliError> {
    if a.data.is_dir() {
        let (paths, texts) = Corpus::read_files(&a.data)?
            .into_iter()
            .unzip::<_, _, Vec<_>, _>();
        let names = paths
            .iter()
            .map(|p: &std::path::PathBuf| p.display().to_string());
        return Ok((Some(names.collect()), texts));
    }
    let column = file
        .text
        .as_ref()
        .and_then(|t| t.column.as_deref())
        .ok_or_else(|| {
            CliError(format!(
                "{}: this model was fitted on a folder of files; give it a folder to predict",
                a.model.display()
            ))
        })?;
    Ok((None, Corpus::read_csv(&a.data, column, None)?.texts))
}

/// One CSV record per row of `proba`: the predicted class and every
/// class's probability, after the row's name if there are names.
fn write_rows<W: Write>(
    w: &mut csv::Writer<W>,
    classes: &plan_core::Classes,
    proba: &plan_core::Matrix,
    names: Option<&[String]>,
) -> Result<(), CliError> {
    for (i, row) in proba.iter_rows().enumerate() {
        let mut record: Vec<String> = names.map(|n| n[i].clone()).into_iter().collect();
        record.push(
            classes
                .label(argmax(row))
                .map(ToString::to_string)
                .unwrap_or_default(),
        );
        record.extend(row.iter().map(|p| format!("{p:.6}")));
        w.write_record(&record)?;
    }
    Ok(())
}
