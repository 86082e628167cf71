//! The report's figures (ALGORITHM.md §7): what each digit class looks like,
//! decision boundaries on the 2-D sets, and a heart-disease training run.

use std::path::Path;

use ene_train::{Mode, Silent, TrainParams, train_plan};
use plan_core::{Dataset, PlanModel};
use plan_fixtures::Fixture;
use plan_plot::Panel;

use crate::toy_data;

/// Single activations drawn beside the evolved potentiation.
const SINGLE: [&str; 4] = ["linear", "tanh", "sin_plus", "p_squared"];

/// Draws the digits class images into `out`; returns the file name.
pub(crate) fn digits_classes(out: &Path) -> Result<String, String> {
    let data = Fixture::Digits.load().map_err(|e| e.to_string())?;
    let model = PlanModel::params().fit(&data).map_err(|e| e.to_string())?;
    let labels: Vec<String> = data
        .classes()
        .labels()
        .iter()
        .map(ToString::to_string)
        .collect();
    let name = "digits-classes.png";
    plan_plot::class_images(&model, &labels, 8, 8, &out.join(name)).map_err(|e| e.to_string())?;
    Ok(name.into())
}

/// Decision boundaries of PLAN with single activations and with an evolved
/// potentiation (activations mode), on every 2-D set; returns the file name.
pub(crate) fn decision_boundaries(out: &Path, generations: usize) -> Result<String, String> {
    let mut trained: Vec<(String, Dataset, PlanModel)> = Vec::new();
    for set in toy_data::SETS {
        let data = toy_data::make(set, 400, 7)?;
        for act in SINGLE {
            let pot = act
                .parse()
                .map_err(|e: plan_activations::ActivationError| e.to_string())?;
            let model = PlanModel::params()
                .potentiation(pot)
                .fit(&data)
                .map_err(|e| e.to_string())?;
            trained.push((format!("{set} · {act}"), data.clone(), model));
        }
        let params = TrainParams::plan()
            .mode(Mode::Activations)
            .generations(generations)
            .seed(7)
            .build()
            .map_err(|e| e.to_string())?;
        let model = train_plan(&data, &params, &mut Silent)
            .map_err(|e| e.to_string())?
            .model;
        trained.push((
            format!(
                "{set} · evolved: {}",
                short(&model.potentiation().to_string())
            ),
            data,
            model,
        ));
    }
    let panels: Vec<Panel<'_>> = trained
        .iter()
        .map(|(title, data, model)| Panel {
            title: title.clone(),
            model,
            data,
        })
        .collect();
    let name = "decision-boundaries.png";
    plan_plot::decision_boundaries(
        &panels,
        SINGLE.len() + 1,
        "PLAN decision regions: single activations, then an evolved potentiation (ENE, activations mode)",
        &out.join(name),
    )
    .map_err(|e| e.to_string())?;
    Ok(name.into())
}

/// A potentiation's name cut to fit a panel title.
fn short(s: &str) -> String {
    if s.chars().count() <= 24 {
        s.to_owned()
    } else {
        format!("{}…", s.chars().take(23).collect::<String>())
    }
}

/// The history of one heart-disease run (20 % split, the paper's setup).
pub(crate) fn heart_history(train: &Dataset, out: &Path) -> Result<String, String> {
    let params = TrainParams::plan()
        .mode(Mode::WeightsFitStart)
        .population(100)
        .generations(100)
        .seed(0)
        .build()
        .map_err(|e| e.to_string())?;
    let trained = train_plan(train, &params, &mut Silent).map_err(|e| e.to_string())?;
    let name = "heart-history.png";
    plan_plot::history(
        &trained.history,
        "Heart disease (20 % test split): PLAN + ENE weights-fit-start, pop 100, seed 0",
        &out.join(name),
    )
    .map_err(|e| e.to_string())?;
    Ok(name.into())
}
