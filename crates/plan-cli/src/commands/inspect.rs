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
    let text = file.text.as_ref();
    if a.json {
        let out = serde_json::json!({
            "kind": kind, "shape": shape, "activations": activations, "labels": labels,
            "features": features, "text": text.map(text_json), "metadata": {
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
    match (&text, features) {
        (Some(t), Some(f)) => {
            let shown = f.len().min(SHOWN_TERMS);
            let more = if f.len() > shown { ", …" } else { "" };
            outln!("text:         {}", text_summary(t))?;
            outln!(
                "features:     {} terms: {}{more}",
                f.len(),
                f[..shown].join(", ")
            )?;
        }
        (None, Some(f)) => outln!("features:     {}", f.join(", "))?,
        (_, None) => {}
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

/// The terms `inspect` lists of a text model (`--json` has them all).
const SHOWN_TERMS: usize = 20;

/// A text input in one line: where the documents came from and the
/// vectoriser's options.
fn text_summary(t: &plan_io::TextInput) -> String {
    let p = t.vectorizer.params();
    let (lo, hi) = p.ngrams();
    let source = match (&t.column, &t.target) {
        (Some(c), Some(l)) => format!("column {c:?}, labels {l:?}"),
        _ => "a folder of one sub-folder per class".to_owned(),
    };
    let selected = t
        .selection
        .as_ref()
        .map(|s| format!(", {} selected by chi²", s.kept().len()))
        .unwrap_or_default();
    let grams = if hi == 1 {
        "words".to_owned()
    } else {
        format!("runs of {lo} to {hi} words")
    };
    format!(
        "TF-IDF of {source}: {} terms ({grams}{}{}){selected}",
        t.vectorizer.vocabulary().len(),
        if p.is_lowercase() {
            ", lower-cased"
        } else {
            ""
        },
        if p.is_sublinear() {
            ", 1 + ln(count)"
        } else {
            ""
        },
    )
}

/// A text input as JSON: its summary and its parts.
fn text_json(t: &plan_io::TextInput) -> serde_json::Value {
    let p = t.vectorizer.params();
    let (lo, hi) = p.ngrams();
    serde_json::json!({
        "summary": text_summary(t),
        "column": t.column, "target": t.target, "terms": t.vectorizer.vocabulary().len(),
        "ngram_range": [lo, hi], "lowercase": p.is_lowercase(), "sublinear_tf": p.is_sublinear(),
        "selected": t.selection.as_ref().map(|s| s.kept().len()),
    })
}
