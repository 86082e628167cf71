//! `plan predict`.

use std::io::Write;

use plan_activations::argmax;
use plan_core::Classifier;
use plan_io::read_features;

use crate::cli::PredictArgs;
use crate::error::CliError;

pub(super) fn run(a: &PredictArgs) -> Result<(), CliError> {
    let (file, prep) = super::load_with_preprocessing(&a.model)?;
    let x = read_features(&a.data, &prep)?;
    let proba = file.model.predict_proba(&x)?;
    let classes = file.model.classes();
    let mut out: Box<dyn Write> = match &a.out {
        Some(p) => Box::new(
            std::fs::File::create(p).map_err(|e| CliError(format!("{}: {e}", p.display())))?,
        ),
        None => Box::new(std::io::stdout().lock()),
    };
    let mut w = csv::Writer::from_writer(&mut out);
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
    Ok(())
}
