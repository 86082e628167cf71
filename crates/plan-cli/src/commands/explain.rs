//! `plan explain`.

use plan_io::summary;

use crate::cli::ExplainArgs;
use crate::error::{CliError, outln};

pub(super) fn run(a: &ExplainArgs) -> Result<(), CliError> {
    if let Some(png) = &a.png {
        crate::paths::refuse_overwrite("--png", png, &[("--model", a.model.as_path())])?;
    }
    let file = plan_io::ModelFile::load(&a.model)?;
    if let Some(clf) = super::text::classifier(&file)? {
        return explain_text(a, &clf);
    }
    let model = super::plan_model(&file, &a.model)?;
    let s = summary(model, a.top);
    outln!(
        "potentiation: {}  ({} classes × {} features)",
        s.potentiation,
        s.n_classes,
        s.n_features
    )?;
    for (label, top) in s.labels.iter().zip(&s.top_features) {
        outln!("\nclass {label}: strongest features")?;
        for fw in top {
            outln!("  {:>+8.4}  {}", fw.weight, fw.feature)?;
        }
    }
    if let Some(png) = &a.png {
        match &a.image {
            Some(shape) => {
                let (w, h) = parse_shape(shape)?;
                if w * h != s.n_features {
                    return Err(CliError(format!(
                        "--image {shape}: {w}×{h} = {} pixels, the model has {} features",
                        w * h,
                        s.n_features
                    )));
                }
                plan_plot::class_images(model, &s.labels, w, h, png)?;
            }
            None => {
                let cells = if a.annotate {
                    plan_plot::Cells::Values
                } else {
                    plan_plot::Cells::Plain
                };
                plan_plot::heatmap(model, &s.labels, &s.features, cells, png)?
            }
        }
        outln!("\nwrote {}", png.display())?;
    }
    Ok(())
}

/// Each class's strongest words: the terms of the largest weights in its
/// row, the ones whose presence speaks most for it.
fn explain_text(a: &ExplainArgs, clf: &plan_text::TextClassifier) -> Result<(), CliError> {
    if a.image.is_some() || a.annotate {
        return Err(CliError(
            "--image and --annotate draw features; a text model's picture is its words (--png alone)"
                .into(),
        ));
    }
    let model = clf.model();
    outln!(
        "PLAN on text: potentiation {}  ({} classes × {} terms)",
        model.potentiation(),
        model.n_classes(),
        model.n_features()
    )?;
    let mut panels = Vec::new();
    for label in clf.classes().labels() {
        let words = clf.strongest_terms(label, a.top)?;
        outln!("\nclass {label}: strongest words")?;
        for (word, weight) in &words {
            outln!("  {weight:>+8.4}  {word}")?;
        }
        panels.push(plan_plot::WordPanel {
            class: label.to_string(),
            words: words.iter().map(|(w, v)| ((*w).to_owned(), *v)).collect(),
        });
    }
    if let Some(png) = &a.png {
        plan_plot::word_bars("the strongest words of each class", &panels, png)?;
        outln!("\nwrote {}", png.display())?;
    }
    Ok(())
}

fn parse_shape(s: &str) -> Result<(usize, usize), CliError> {
    let bad = || CliError(format!("--image {s}: expected WIDTHxHEIGHT, e.g. 8x8"));
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let (w, h): (usize, usize) = (
        w.trim().parse().map_err(|_| bad())?,
        h.trim().parse().map_err(|_| bad())?,
    );
    if w == 0 || h == 0 {
        return Err(bad());
    }
    Ok((w, h))
}
