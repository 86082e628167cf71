//! `plan evaluate`.

use ene_fitness::{ConfusionMatrix, Scored, accuracy, categorical_crossentropy};
use plan_core::Classifier;
use plan_io::read_labelled;

use crate::cli::EvaluateArgs;
use crate::error::{CliError, out, outln};

pub(super) fn run(a: &EvaluateArgs) -> Result<(), CliError> {
    let file = plan_io::ModelFile::load(&a.model)?;
    let (targets, proba) = match (super::text::classifier(&file)?, &file.text) {
        (Some(clf), Some(text)) => {
            let target = a.target.as_deref().or(text.target.as_deref());
            let corpus = super::text::read_labelled(&a.data, text.column.as_deref(), target)?;
            (
                super::text::targets(&clf, &corpus.labels, &a.data)?,
                clf.predict_proba(&corpus.texts)?,
            )
        }
        _ => {
            let mut prep = super::preprocessing(&file, &a.model)?;
            if let Some(t) = &a.target {
                prep = prep.with_target(t);
            }
            let (x, labels) = read_labelled(&a.data, &prep)?;
            let targets = labels
                .iter()
                .map(|l| file.model.classes().index_of(l))
                .collect::<Result<Vec<_>, _>>()
                .map_err(|e| CliError(format!("{}: {e}", a.data.display())))?;
            (targets, file.model.predict_proba(&x)?)
        }
    };
    let classes = file.model.classes();
    let scored = Scored::new(&targets, proba.as_slice(), classes.len())?;
    let (acc, loss) = (accuracy(&scored), categorical_crossentropy(&scored));
    let cm = ConfusionMatrix::from_scores(&scored);
    let reports = cm.per_class();
    let names: Vec<String> = classes.labels().iter().map(ToString::to_string).collect();
    if a.json {
        let per_class: Vec<_> = names
            .iter()
            .zip(&reports)
            .map(|(n, r)| serde_json::json!({"class": n, "precision": r.precision, "recall": r.recall, "f1": r.f1, "support": r.support}))
            .collect();
        let confusion: Vec<Vec<usize>> = cm.rows().map(<[usize]>::to_vec).collect();
        let out = serde_json::json!({
            "accuracy": acc, "loss": loss, "n": targets.len(), "classes": names,
            "confusion": confusion, "per_class": per_class,
        });
        outln!("{}", serde_json::to_string(&out)?)?;
        return Ok(());
    }
    outln!(
        "accuracy {acc:.4}  cross-entropy {loss:.4}  ({} samples)\n",
        targets.len()
    )?;
    let width = names.iter().map(String::len).max().unwrap_or(5).max(5);
    outln!("{:>width$}  precision  recall     f1  support", "class")?;
    for (n, r) in names.iter().zip(&reports) {
        outln!(
            "{n:>width$}  {:>9.4}  {:>6.4}  {:>5.4}  {:>7}",
            r.precision,
            r.recall,
            r.f1,
            r.support
        )?;
    }
    outln!("\nconfusion (rows: true class, columns: predicted)")?;
    out!("{:>width$}", "")?;
    for n in &names {
        out!("  {n:>width$}")?;
    }
    outln!()?;
    for (n, row) in names.iter().zip(cm.rows()) {
        out!("{n:>width$}")?;
        for c in row {
            out!("  {c:>width$}")?;
        }
        outln!()?;
    }
    Ok(())
}
