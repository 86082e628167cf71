//! `plan reverse`.

use plan_core::{Classifier, Label};

use crate::cli::ReverseArgs;
use crate::error::{CliError, outln};

pub(super) fn run(a: &ReverseArgs) -> Result<(), CliError> {
    let file = plan_io::ModelFile::load(&a.model)?;
    let model = super::plan_model(&file, &a.model)?;
    let label = Label::parse(&a.class);
    let x = model.reverse_class(&label).map_err(|e| {
        let known: Vec<String> = model
            .classes()
            .labels()
            .iter()
            .map(ToString::to_string)
            .collect();
        CliError(format!(
            "--class {}: {e} (classes: {})",
            a.class,
            known.join(", ")
        ))
    })?;
    let names: Vec<String> = model
        .feature_names()
        .map(<[String]>::to_vec)
        .unwrap_or_else(|| (0..x.len()).map(|i| format!("f{i}")).collect());
    outln!("estimated input of class {label} (data units):")?;
    let width = names.iter().map(String::len).max().unwrap_or(0);
    for (n, v) in names.iter().zip(x) {
        outln!("  {n:<width$}  {v:>10.4}")?;
    }
    Ok(())
}
