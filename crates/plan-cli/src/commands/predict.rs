//! `plan predict`.

use std::io::Write;

use plan_activations::argmax;
use plan_core::Classifier;
use plan_io::read_features;

use crate::cli::PredictArgs;
use crate::error::CliError;

pub(super) fn run(a: &PredictArgs) -> Result<(), CliError> {
    if let Some(out) = &a.out {
        crate::paths::refuse_overwrite(
            "--out",
            out,
            &[("--data", a.data.as_path()), ("--model", a.model.as_path())],
        )?;
    }
    let (file, prep) = super::load_with_preprocessing(&a.model)?;
    let x = read_features(&a.data, &prep)?;
    let proba = file.model.predict_proba(&x)?;
    let classes = file.model.classes();
    // Into memory, then written atomically: an interrupted run leaves the
    // previous file (or none), never half of the predictions.
    let mut buffer = Vec::new();
    let mut w = csv::Writer::from_writer(&mut buffer);
    let mut header = vec!["predicted".to_owned()];
    header.extend(classes.labels().iter().map(|l| format!("p_{l}")));
    w.write_record(&header)?;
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
    w.flush()?;
    drop(w);
    match &a.out {
        Some(p) => plan_io::write_atomic(p, &buffer)
            .map_err(|e| CliError(format!("{}: {e}", p.display())))?,
        None => std::io::stdout().lock().write_all(&buffer)?,
    }
    Ok(())
}
