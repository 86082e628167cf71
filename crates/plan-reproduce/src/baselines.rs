//! The paper's baselines, from smartcore, set up as scikit-learn's defaults
//! (what the paper ran): logistic regression and a random forest, on
//! standard-scaled features (as the paper's script scales them).

use plan_core::{Dataset, Matrix, StandardScaler};
use smartcore::ensemble::random_forest_classifier::{
    RandomForestClassifier, RandomForestClassifierParameters,
};
use smartcore::linalg::basic::matrix::DenseMatrix;
use smartcore::linear::logistic_regression::{LogisticRegression, LogisticRegressionParameters};

use crate::error::ReproduceError;

/// scikit-learn's default inverse regularisation strength.
const SKLEARN_C: f64 = 1.0;

fn dense(x: &Matrix, scaler: &StandardScaler) -> Result<DenseMatrix<f64>, String> {
    let scaled = scaler.transform(x).map_err(|e| e.to_string())?;
    let values = scaled.as_slice().iter().map(|&v| f64::from(v)).collect();
    DenseMatrix::new(x.rows(), x.cols(), values, false).map_err(|e| e.to_string())
}

fn labels(d: &Dataset) -> Vec<i32> {
    d.targets().iter().map(|&t| t as i32).collect()
}

fn accuracy(predicted: &[i32], test: &Dataset) -> f64 {
    let hits = predicted
        .iter()
        .zip(test.targets())
        .filter(|(p, t)| **p as usize == **t)
        .count();
    hits as f64 / test.n_samples() as f64
}

/// Test accuracy of scikit-learn's default logistic regression: L2 with
/// C = 1, softmax over the classes, by L-BFGS. scikit-learn minimises
/// `C·Σ loss + ½‖w‖²` and smartcore `Σ loss + ½·alpha·‖w‖²` (neither
/// penalises the intercept), so alpha = 1/C gives the same minimiser.
/// (smartcore's own default, alpha = 0, is unregularised.)
pub fn logistic_regression(train: &Dataset, test: &Dataset) -> Result<f64, ReproduceError> {
    logistic(train, test).map_err(|reason| ReproduceError::Run {
        what: "logistic regression".into(),
        reason,
    })
}

fn logistic(train: &Dataset, test: &Dataset) -> Result<f64, String> {
    let scaler = StandardScaler::fit(train.x()).map_err(|e| e.to_string())?;
    let (xtr, xte) = (dense(train.x(), &scaler)?, dense(test.x(), &scaler)?);
    let model = LogisticRegression::fit(
        &xtr,
        &labels(train),
        LogisticRegressionParameters::default().with_alpha(1.0 / SKLEARN_C),
    )
    .map_err(|e| e.to_string())?;
    let predicted: Vec<i32> = model.predict(&xte).map_err(|e| e.to_string())?;
    Ok(accuracy(&predicted, test))
}

/// Test accuracy of a seeded random forest of 100 trees.
pub fn random_forest(train: &Dataset, test: &Dataset, seed: u64) -> Result<f64, ReproduceError> {
    forest(train, test, seed).map_err(|reason| ReproduceError::Run {
        what: "random forest".into(),
        reason,
    })
}

fn forest(train: &Dataset, test: &Dataset, seed: u64) -> Result<f64, String> {
    let scaler = StandardScaler::fit(train.x()).map_err(|e| e.to_string())?;
    let (xtr, xte) = (dense(train.x(), &scaler)?, dense(test.x(), &scaler)?);
    let params = RandomForestClassifierParameters::default()
        .with_n_trees(100)
        .with_seed(seed);
    let model =
        RandomForestClassifier::fit(&xtr, &labels(train), params).map_err(|e| e.to_string())?;
    let predicted: Vec<i32> = model.predict(&xte).map_err(|e| e.to_string())?;
    Ok(accuracy(&predicted, test))
}
