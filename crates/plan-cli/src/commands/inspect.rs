//! `plan inspect`.

use plan_core::Classifier;
use plan_io::{ModelFile, SavedModel};

use crate::cli::InspectArgs;
use crate::error::{CliError, outln};

pub(super) fn run(a: &InspectArgs) -> Result<(), CliError> {
    let file = ModelFile::load(&a.model)?;
    let super::Description {
        kind,
        shape,
        activations,
    } = super::Description::of(&file.model);
    let features = match &file.model {
        SavedModel::Plan(m) => m.feature_names().map(<[String]>::to_vec),
        SavedModel::Mlp(_) => None,
    };
    let features = features.or_else(|| {
        file.preprocessing
            .as_ref()
            .map(plan_io::Preprocessing::feature_names)
    });
    let labels: Vec<String> = file
        .model
        .classes()
        .labels()
        .iter()
        .map(ToString::to_string)
        .collect();
    let meta = &file.metadata;
    if a.json {
        let out = serde_json::json!({
            "kind": kind, "shape": shape, "activations": activations, "labels": labels,
            "features": features, "metadata": {
                "mode": meta.mode, "generations": meta.generations, "seed": meta.seed,
                "final": meta.final_record, "crate_version": meta.crate_version,
            },
        });
        outln!("{}", serde_json::to_string_pretty(&out)?)?;
        return Ok(());
    }
    outln!("kind:         {kind}")?;
    outln!(
        "shape:        {}",
        shape
            .iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>()
            .join(" × ")
    )?;
    outln!("activations:  {activations}")?;
    outln!("labels:       {}", labels.join(", "))?;
    if let Some(f) = features {
        outln!("features:     {}", f.join(", "))?;
    }
    outln!(
        "trained:      mode {}, {} generations, seed {}",
        meta.mode.as_deref().unwrap_or("unknown"),
        meta.generations,
        meta.seed.map_or("none".into(), |s| s.to_string())
    )?;
    if let Some(r) = &meta.final_record {
        outln!(
            "final:        accuracy {:.4}, loss {:.4}, fitness {:.4}",
            r.accuracy,
            r.loss,
            r.best_fitness
        )?;
    }
    outln!("written by:   plan-io {}", meta.crate_version)?;
    Ok(())
}
