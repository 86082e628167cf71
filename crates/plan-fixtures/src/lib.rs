//! # plan-fixtures
//!
//! The classic data sets of the paper's experiments, shipped in the
//! repository's `fixtures/datasets/` (taken unchanged from the scikit-learn
//! 1.5.2 wheel on PyPI, `sklearn/datasets/data/`; see
//! `fixtures/README.md` for sources and licences), and a loader that turns
//! them into checked [`plan_core::Dataset`]s with feature names and class
//! labels. Tests, benchmarks and `cargo xtask` share it.
//!
//! ```
//! use plan_fixtures::Fixture;
//! let iris = Fixture::Iris.load()?;
//! assert_eq!((iris.n_samples(), iris.n_features(), iris.n_classes()), (150, 4, 3));
//! assert_eq!(iris.classes().labels()[0].to_string(), "setosa");
//! # Ok::<(), plan_fixtures::FixtureError>(())
//! ```

mod data_dir;
mod error;
mod golden;
mod names;
mod threads;

use std::path::{Path, PathBuf};

use plan_core::{Classes, Dataset, Label, Matrix};

pub use data_dir::data_dir;
pub use error::FixtureError;
pub use golden::{golden_file, golden_json, golden_path, json_floats};
pub use threads::on_threads;

/// One of the shipped data sets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Fixture {
    /// Fisher's iris: 150 × 4, 3 classes.
    Iris,
    /// UCI wine recognition: 178 × 13, 3 classes.
    Wine,
    /// Breast cancer Wisconsin (diagnostic): 569 × 30, 2 classes.
    BreastCancer,
    /// Optical recognition of handwritten digits: 1797 × 64 (8×8 images
    /// with values 0-16), 10 classes.
    Digits,
}

impl Fixture {
    /// Every fixture.
    pub const ALL: [Fixture; 4] = [
        Fixture::Iris,
        Fixture::Wine,
        Fixture::BreastCancer,
        Fixture::Digits,
    ];

    /// Short name, as used in reports.
    pub fn name(self) -> &'static str {
        match self {
            Fixture::Iris => "iris",
            Fixture::Wine => "wine",
            Fixture::BreastCancer => "breast_cancer",
            Fixture::Digits => "digits",
        }
    }

    /// Where the file lives in the repository.
    pub fn path(self) -> PathBuf {
        let file = match self {
            Fixture::Iris => "iris.csv",
            Fixture::Wine => "wine_data.csv",
            Fixture::BreastCancer => "breast_cancer.csv",
            Fixture::Digits => "digits.csv",
        };
        datasets_dir().join(file)
    }

    /// Loads the data set.
    pub fn load(self) -> Result<Dataset, FixtureError> {
        let names: Vec<String> = match self {
            Fixture::Iris => names::IRIS.map(String::from).to_vec(),
            Fixture::Wine => names::WINE.map(String::from).to_vec(),
            Fixture::BreastCancer => names::BREAST_CANCER.map(String::from).to_vec(),
            Fixture::Digits => names::digits(),
        };
        load_sklearn_csv(&self.path(), self != Fixture::Digits, names)
    }
}

/// The repository's `fixtures/datasets/`, which holds the shipped data sets
/// and `heart-splits/`.
pub fn datasets_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/datasets")
}

/// The reference's exact splits of the UCI Cleveland heart-disease data
/// (mean-filled, target binarised, split with seed 42, the training part
/// balanced), shipped in `fixtures/datasets/heart-splits/`: the data of the
/// paper's heart-disease table.
///
/// ```
/// use plan_fixtures::HeartSplit;
/// let (train, test) = HeartSplit::Test20.load()?;
/// assert_eq!((train.n_samples(), test.n_samples(), train.n_features()), (216, 60, 13));
/// # Ok::<(), plan_fixtures::FixtureError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum HeartSplit {
    /// 20 % of the rows for testing.
    Test20,
    /// 90 % of the rows for testing.
    Test90,
}

impl HeartSplit {
    /// Both splits.
    pub const ALL: [HeartSplit; 2] = [HeartSplit::Test20, HeartSplit::Test90];

    /// The test fraction as the file names spell it: `0.2` or `0.9`.
    pub fn name(self) -> &'static str {
        match self {
            HeartSplit::Test20 => "0.2",
            HeartSplit::Test90 => "0.9",
        }
    }

    /// The shipped (train, test) pair.
    pub fn load(self) -> Result<(Dataset, Dataset), FixtureError> {
        self.load_from(&datasets_dir())
    }

    /// The (train, test) pair from `dir/heart-splits/heart-{name}-{train,test}.csv`.
    pub fn load_from(self, dir: &Path) -> Result<(Dataset, Dataset), FixtureError> {
        let part = |p: &str| {
            let path = dir.join(format!("heart-splits/heart-{}-{p}.csv", self.name()));
            load_labelled_csv(&path, "target")
        };
        Ok((part("train")?, part("test")?))
    }
}

/// Reads a CSV with a header row whose column `target` holds the class
/// labels, every other column a feature named by the header: the layout
/// of the reference's heart-disease splits ([`HeartSplit`]).
/// It is `plan_io::read_csv`, the reader of the `plan` command, keeping the
/// data set only.
pub fn load_labelled_csv(path: &Path, target: &str) -> Result<Dataset, FixtureError> {
    let (data, _) = plan_io::read_csv(path, &plan_io::CsvOptions::target_name(target).build()?)?;
    Ok(data)
}

/// Reads scikit-learn's bundled CSV layout: numeric feature columns, the
/// class index in the last column, and (when `has_header`) a first line
/// `n_samples,n_features,class_name_0,class_name_1,…` whose names become
/// the class labels. Without a header the labels are the class indices.
pub fn load_sklearn_csv(
    path: &Path,
    has_header: bool,
    feature_names: Vec<String>,
) -> Result<Dataset, FixtureError> {
    let parse_err = |line: u64, message: String| FixtureError::Parse {
        path: path.to_owned(),
        line,
        message,
    };
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_path(path)
        .map_err(|e| FixtureError::Io {
            path: path.to_owned(),
            source: std::io::Error::other(e),
        })?;
    let mut records = reader.records();
    let mut class_names: Option<Vec<String>> = None;
    if has_header {
        let header = records
            .next()
            .ok_or_else(|| parse_err(1, "empty file".into()))?
            .map_err(|e| parse_err(1, e.to_string()))?;
        class_names = Some(header.iter().skip(2).map(str::to_owned).collect());
    }
    let n_features = feature_names.len();
    let mut values = Vec::new();
    let mut targets = Vec::new();
    for record in records {
        let record =
            record.map_err(|e| parse_err(e.position().map_or(0, |p| p.line()), e.to_string()))?;
        let line = record.position().map_or(0, |p| p.line());
        if record.len() != n_features + 1 {
            return Err(parse_err(
                line,
                format!(
                    "expected {} columns, found {}",
                    n_features + 1,
                    record.len()
                ),
            ));
        }
        for (col, field) in record.iter().enumerate() {
            let v: f32 = field.trim().parse().map_err(|_| {
                parse_err(
                    line,
                    format!("column {}: `{field}` is not a number", col + 1),
                )
            })?;
            if col == n_features {
                if v < 0.0 || v.fract() != 0.0 {
                    return Err(parse_err(
                        line,
                        format!("class index `{field}` is not a whole number"),
                    ));
                }
                targets.push(v as usize);
            } else {
                values.push(v);
            }
        }
    }
    let n_classes = targets.iter().max().map_or(0, |m| m + 1);
    let labels: Vec<Label> = match class_names {
        Some(names) if names.len() >= n_classes => names.into_iter().map(Label::Text).collect(),
        _ => (0..n_classes as i64).map(Label::Int).collect(),
    };
    let data_err = |source| FixtureError::Data {
        path: path.to_owned(),
        source,
    };
    // Classes sort their labels; map file indices to sorted positions.
    let classes = Classes::new(labels.clone()).map_err(data_err)?;
    let remap: Vec<usize> = labels
        .iter()
        .map(|l| classes.index_of(l))
        .collect::<Result<_, _>>()
        .map_err(data_err)?;
    let targets = targets.into_iter().map(|t| remap[t]).collect();
    let x = Matrix::new(values.len() / n_features.max(1), n_features, values).map_err(data_err)?;
    Dataset::from_indices(x, targets, classes)
        .and_then(|d| d.with_feature_names(feature_names))
        .map_err(data_err)
}
