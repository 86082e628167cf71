//! Reading labelled CSV files: a first pass that types every column and
//! gathers everything a fit needs to know up front (imputation values, the
//! scaler's mean and variance, the classes) in one streaming read, and a
//! second pass that encodes rows chunk by chunk.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use plan_core::{Classes, Dataset, Label, Matrix, StandardScaler};

use crate::columns::{ColumnEncoding, FieldError, Preprocessing, parse_feature};
use crate::error::CsvError;

/// The column holding the class labels.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Target {
    /// By header name.
    Name(String),
    /// By 0-based position.
    Index(usize),
}

/// How to read a CSV file, checked ([`CsvOptionsBuilder::build`]): where
/// the labels are, the column names if the file has no header, and the
/// strings that mean "missing".
#[derive(Debug, Clone)]
pub struct CsvOptions {
    target: Target,
    names: Option<Vec<String>>,
    missing: Vec<String>,
}

/// The unchecked builder of [`CsvOptions`]. Defaults: a header row,
/// missing values written as empty, `?`, `NA` or `NaN`.
///
/// ```
/// use plan_io::{CsvOptions, UCI_HEART_COLUMNS};
/// let heart = CsvOptions::target_name("num").column_names(&UCI_HEART_COLUMNS).build()?;
/// assert!(CsvOptions::target_name("y").column_names(&["a", "a", "y"]).build().is_err());
/// assert!(CsvOptions::target_index(3).column_names(&["a", "y"]).build().is_err());
/// assert!(CsvOptions::target_name("z").column_names(&["a", "y"]).build().is_err());
/// # Ok::<(), plan_io::CsvError>(())
/// ```
#[derive(Debug, Clone)]
pub struct CsvOptionsBuilder {
    options: CsvOptions,
}

impl CsvOptions {
    /// Labels in the column named `name`.
    pub fn target_name(name: impl Into<String>) -> CsvOptionsBuilder {
        Self::builder(Target::Name(name.into()))
    }

    /// Labels in the column at 0-based `index`.
    pub fn target_index(index: usize) -> CsvOptionsBuilder {
        Self::builder(Target::Index(index))
    }

    fn builder(target: Target) -> CsvOptionsBuilder {
        CsvOptionsBuilder {
            options: Self {
                target,
                names: None,
                missing: ["", "?", "NA", "NaN"].map(String::from).to_vec(),
            },
        }
    }
}

impl CsvOptionsBuilder {
    /// The file has no header; these are its column names (the UCI heart
    /// file, say: [`UCI_HEART_COLUMNS`]).
    pub fn column_names(mut self, names: &[&str]) -> Self {
        self.options.names = Some(names.iter().map(|s| (*s).to_owned()).collect());
        self
    }

    /// The strings that mean "missing" (compared after trimming spaces).
    pub fn missing_markers(mut self, markers: &[&str]) -> Self {
        self.options.missing = markers.iter().map(|s| (*s).to_owned()).collect();
        self
    }

    /// The checked options: given column names are at least two, each
    /// named once, and hold the target. (A file's own header is checked
    /// when it is read.)
    pub fn build(self) -> Result<CsvOptions, CsvError> {
        let o = self.options;
        let Some(names) = &o.names else {
            return Ok(o);
        };
        let bad = |why: String| Err(CsvError::Options(why));
        if names.len() < 2 {
            return bad(format!(
                "{} column names given; a feature and the target need two",
                names.len()
            ));
        }
        if let Some((first, second)) = first_repeat(names) {
            return bad(format!(
                "column name `{}` given twice (columns {} and {})",
                excerpt(&names[second]),
                first + 1,
                second + 1
            ));
        }
        match &o.target {
            Target::Name(n) if !names.contains(n) => bad(format!(
                "the target `{}` is not among the column names given",
                excerpt(n)
            )),
            Target::Index(i) if *i >= names.len() => bad(format!(
                "the target is column {i} (0-based) of {} column names given",
                names.len()
            )),
            _ => Ok(o),
        }
    }
}

/// Column names of the UCI heart disease `processed.cleveland.data` file,
/// which has no header; the target is `num` (0 = no disease, 1-4 = disease).
pub const UCI_HEART_COLUMNS: [&str; 14] = [
    "age", "sex", "cp", "trestbps", "chol", "fbs", "restecg", "thalach", "exang", "oldpeak",
    "slope", "ca", "thal", "num",
];

/// Per-column statistics of the first pass.
#[derive(Debug, Clone, Default)]
struct ColumnScan {
    numbers: u64,
    /// The first text value and its line, for the error of a mixed column.
    first_text: Option<(u64, String)>,
    categories: BTreeSet<String>,
    mean: f64,
    m2: f64,
}

impl ColumnScan {
    fn push_number(&mut self, v: f64) {
        // Welford's streaming mean and sum of squared deviations.
        self.numbers += 1;
        let d = v - self.mean;
        self.mean += d / self.numbers as f64;
        self.m2 += d * (v - self.mean);
    }
}

/// What the first pass learns about a file.
pub(crate) struct Scan {
    path: PathBuf,
    names: Vec<String>,
    target: usize,
    has_header: bool,
    preprocessing: Preprocessing,
    /// Per-feature scaler means and deviations; one-hot features are
    /// filled in by [`Scan::scaler`].
    mean: Vec<f32>,
    std: Vec<f32>,
    classes: Classes,
    rows: u64,
}

fn reader(path: &Path, has_header: bool) -> Result<csv::Reader<std::fs::File>, CsvError> {
    csv::ReaderBuilder::new()
        .has_headers(has_header)
        .flexible(true)
        .trim(csv::Trim::All)
        .from_path(path)
        .map_err(|e| CsvError::Io {
            path: path.to_owned(),
            message: e.to_string(),
        })
}

fn line_of(record: &csv::StringRecord) -> u64 {
    record.position().map_or(0, csv::Position::line)
}

fn csv_err(path: &Path, e: &csv::Error) -> CsvError {
    CsvError::Io {
        path: path.to_owned(),
        message: e.to_string(),
    }
}

/// The header names (or the given names) and the target's position.
fn header(path: &Path, options: &CsvOptions) -> Result<(Vec<String>, usize, bool), CsvError> {
    if std::fs::metadata(path)
        .map(|m| m.len())
        .map_err(|e| CsvError::Io {
            path: path.to_owned(),
            message: e.to_string(),
        })?
        == 0
    {
        return Err(CsvError::Empty(path.to_owned()));
    }
    let (names, has_header) = match &options.names {
        Some(n) => (n.clone(), false),
        None => {
            let mut r = reader(path, true)?;
            let h = r.headers().map_err(|e| csv_err(path, &e))?;
            (h.iter().map(str::to_owned).collect(), true)
        }
    };
    unique_names(path, &names)?;
    let target = match &options.target {
        Target::Name(n) => names.iter().position(|c| c == n),
        Target::Index(i) => (*i < names.len()).then_some(*i),
    };
    let target = target.ok_or_else(|| CsvError::MissingTarget {
        path: path.to_owned(),
        target: match &options.target {
            Target::Name(n) => format!("`{n}`"),
            Target::Index(i) => format!("at index {i}"),
        },
        columns: names.join(", "),
    })?;
    Ok((names, target, has_header))
}

/// The first pass: types, statistics and labels of every column.
pub(crate) fn scan(path: &Path, options: &CsvOptions) -> Result<Scan, CsvError> {
    let (names, target, has_header) = header(path, options)?;
    let is_missing = |f: &str| options.missing.iter().any(|m| m == f.trim());
    let mut columns = vec![ColumnScan::default(); names.len()];
    let mut labels = BTreeSet::new();
    let mut rows = 0u64;
    for record in reader(path, has_header)?.records() {
        let record = record.map_err(|e| csv_err(path, &e))?;
        let line = line_of(&record);
        if record.len() != names.len() {
            return Err(CsvError::Ragged {
                path: path.to_owned(),
                line,
                expected: names.len(),
                found: record.len(),
            });
        }
        for (i, (field, col)) in record.iter().zip(&mut columns).enumerate() {
            if i == target {
                if is_missing(field) {
                    return Err(CsvError::MissingLabel {
                        path: path.to_owned(),
                        line,
                        column: i + 1,
                        name: names.get(i).cloned().unwrap_or_default(),
                    });
                }
                labels.insert(Label::parse(field));
            } else if !is_missing(field) {
                match parse_feature(field) {
                    Ok(v) => col.push_number(f64::from(v)),
                    Err(FieldError::OutOfRange) => {
                        return Err(field_error(
                            path,
                            line,
                            i,
                            &names,
                            Some(field),
                            FieldError::OutOfRange,
                        ));
                    }
                    Err(_) => {
                        if col.first_text.is_none() {
                            col.first_text = Some((line, field.to_owned()));
                        }
                        col.categories.insert(field.to_owned());
                    }
                }
            }
        }
        rows += 1;
    }
    if rows == 0 {
        return Err(if has_header {
            CsvError::HeaderOnly(path.to_owned())
        } else {
            CsvError::Empty(path.to_owned())
        });
    }
    let classes = Classes::new(labels.into_iter().collect()).map_err(CsvError::data(path))?;
    if classes.len() < 2 {
        let only = classes.labels().first().cloned().unwrap_or(Label::Int(0));
        return Err(CsvError::Data {
            path: path.to_owned(),
            source: plan_core::CoreError::SingleClass(only),
        });
    }
    let (mut encodings, mut mean, mut std) = (Vec::new(), Vec::new(), Vec::new());
    let n = rows as f64;
    for (i, (name, col)) in names.iter().zip(columns).enumerate() {
        if i == target {
            continue;
        }
        match (col.numbers, col.first_text) {
            (0, None) => {
                return Err(CsvError::EmptyColumn {
                    path: path.to_owned(),
                    name: name.clone(),
                });
            }
            (0, Some(_)) => {
                // One-hot: a category's share p has mean p, variance p(1−p).
                let categories: Vec<String> = col.categories.into_iter().collect();
                for _ in &categories {
                    mean.push(0.0);
                    std.push(1.0);
                }
                encodings.push(ColumnEncoding::Categorical {
                    name: name.clone(),
                    categories,
                });
            }
            (_, Some((line, value))) => {
                return Err(field_error(
                    path,
                    line,
                    i,
                    &names,
                    Some(&value),
                    FieldError::NotANumber,
                ));
            }
            (_, None) => {
                // Missing values are imputed with the mean: they move neither
                // the mean nor the sum of squared deviations.
                mean.push(col.mean as f32);
                let sd = (col.m2 / n).sqrt() as f32;
                std.push(if sd > 0.0 && sd.is_finite() { sd } else { 1.0 });
                encodings.push(ColumnEncoding::Numeric {
                    name: name.clone(),
                    fill: col.mean as f32,
                });
            }
        }
    }
    let preprocessing = Preprocessing {
        columns: encodings,
        target: names[target].clone(),
        missing: options.missing.clone(),
    };
    Ok(Scan {
        path: path.to_owned(),
        names,
        target,
        has_header,
        preprocessing,
        mean,
        std,
        classes,
        rows,
    })
}

impl Scan {
    /// The standard scaler of the encoded features. One-hot features need a
    /// count per category (mean p, variance p(1−p)): with text columns this
    /// reads the file once more.
    pub(crate) fn scaler(&self) -> Result<StandardScaler, CsvError> {
        let (mut mean, mut std) = (self.mean.clone(), self.std.clone());
        let categorical = self
            .preprocessing
            .columns
            .iter()
            .any(|c| matches!(c, ColumnEncoding::Categorical { .. }));
        if categorical {
            let mut counts = vec![0u64; mean.len()];
            self.for_each_chunk(usize::MAX, |x, _| {
                for row in x.iter_rows() {
                    for (c, v) in counts.iter_mut().zip(row) {
                        *c += u64::from(*v == 1.0);
                    }
                }
                Ok(())
            })?;
            let mut k = 0;
            for col in &self.preprocessing.columns {
                if let ColumnEncoding::Categorical { categories, .. } = col {
                    for j in k..k + categories.len() {
                        let p = counts[j] as f64 / self.rows as f64;
                        mean[j] = p as f32;
                        let sd = (p * (1.0 - p)).sqrt() as f32;
                        std[j] = if sd > 0.0 { sd } else { 1.0 };
                    }
                }
                k += col.width();
            }
        }
        StandardScaler::from_parts(mean, std).map_err(CsvError::data(&self.path))
    }

    pub(crate) fn preprocessing(&self) -> &Preprocessing {
        &self.preprocessing
    }

    pub(crate) fn classes(&self) -> &Classes {
        &self.classes
    }

    /// The second pass: encodes the file `chunk_rows` rows at a time, and
    /// calls `f` with each chunk's features and class indices.
    pub(crate) fn for_each_chunk(
        &self,
        chunk_rows: usize,
        mut f: impl FnMut(Matrix, Vec<usize>) -> Result<(), CsvError>,
    ) -> Result<(), CsvError> {
        let width = self.preprocessing.n_features();
        let (mut x, mut t) = (Vec::new(), Vec::new());
        for record in reader(&self.path, self.has_header)?.records() {
            let record = record.map_err(|e| csv_err(&self.path, &e))?;
            let line = line_of(&record);
            let inputs = record
                .iter()
                .enumerate()
                .filter(|&(i, _)| i != self.target)
                .map(|(_, v)| v);
            self.preprocessing
                .encode(inputs, &mut x)
                .map_err(|(k, why)| {
                    field_error(
                        &self.path,
                        line,
                        self.input_column(k),
                        &self.names,
                        record.get(self.input_column(k)),
                        why,
                    )
                })?;
            let label = Label::parse(record.get(self.target).unwrap_or_default());
            t.push(
                self.classes
                    .index_of(&label)
                    .map_err(CsvError::data(&self.path))?,
            );
            if t.len() == chunk_rows {
                let rows = t.len();
                f(
                    matrix(&self.path, rows, width, std::mem::take(&mut x))?,
                    std::mem::take(&mut t),
                )?;
            }
        }
        if !t.is_empty() {
            f(matrix(&self.path, t.len(), width, x)?, t)?;
        }
        Ok(())
    }

    /// The file column of the k-th input column.
    fn input_column(&self, k: usize) -> usize {
        if k >= self.target { k + 1 } else { k }
    }
}

fn matrix(path: &Path, rows: usize, cols: usize, data: Vec<f32>) -> Result<Matrix, CsvError> {
    Matrix::new(rows, cols, data).map_err(CsvError::data(path))
}

/// At most [`EXCERPT`] characters of `text`, with `…` where it was cut:
/// an error line quotes a field, not a 10 MB one.
fn excerpt(text: &str) -> String {
    match text.char_indices().nth(EXCERPT) {
        Some((cut, _)) => format!("{}…", &text[..cut]),
        None => text.to_owned(),
    }
}

/// Characters of a field an error quotes.
const EXCERPT: usize = 60;

/// `Ok` when no two columns share a name: which of two `a` columns a model
/// reads would be a guess at predict time.
fn unique_names(path: &Path, names: &[String]) -> Result<(), CsvError> {
    match first_repeat(names) {
        Some((first, second)) => Err(CsvError::DuplicateColumn {
            path: path.to_owned(),
            name: excerpt(&names[second]),
            first: first + 1,
            second: second + 1,
        }),
        None => Ok(()),
    }
}

/// The 0-based positions `(first, second)` of the first name that repeats
/// an earlier one: the earlier one's, then its own.
fn first_repeat(names: &[String]) -> Option<(usize, usize)> {
    names.iter().enumerate().find_map(|(second, name)| {
        names[..second]
            .iter()
            .position(|n| n == name)
            .map(|first| (first, second))
    })
}

fn field_error(
    path: &Path,
    line: u64,
    column: usize,
    names: &[String],
    value: Option<&str>,
    why: FieldError,
) -> CsvError {
    let (name, value) = (
        excerpt(names.get(column).map_or("", String::as_str)),
        excerpt(value.unwrap_or_default()),
    );
    let (path, column) = (path.to_owned(), column + 1);
    match why {
        FieldError::NotANumber => CsvError::TextInNumeric {
            path,
            line,
            column,
            name,
            value,
        },
        FieldError::OutOfRange => CsvError::OutOfRange {
            path,
            line,
            column,
            name,
            value,
        },
        FieldError::UnseenCategory => CsvError::UnseenCategory {
            path,
            line,
            column,
            name,
            value,
        },
    }
}

/// Reads a labelled CSV file into a data set, with the preprocessing that
/// turned its columns into features (record it to predict on raw files).
///
/// Column types are inferred: a column whose every present value is a
/// number is numeric (missing values take the column's mean); a column
/// with no numbers is text and is one-hot encoded; a column that mixes
/// both is an error naming the first text value's line and column.
pub fn read_csv(path: &Path, options: &CsvOptions) -> Result<(Dataset, Preprocessing), CsvError> {
    let scan = scan(path, options)?;
    let mut all = None;
    scan.for_each_chunk(usize::MAX, |x, t| {
        all = Some((x, t));
        Ok(())
    })?;
    let (x, t) = all.ok_or_else(|| CsvError::HeaderOnly(path.to_owned()))?;
    let data = Dataset::from_indices(x, t, scan.classes().clone())
        .and_then(|d| d.with_feature_names(scan.preprocessing().feature_names()))
        .map_err(CsvError::data(path))?;
    Ok((data, scan.preprocessing().clone()))
}

/// Reads the input columns of a CSV file with a header, for prediction:
/// columns are matched to `preprocessing`'s by name (in any order), the
/// target column is ignored if present, and a file whose columns do not
/// match says which are missing or extra. A category never seen in
/// training is an error naming its line and column.
pub fn read_features(path: &Path, preprocessing: &Preprocessing) -> Result<Matrix, CsvError> {
    read_rows(path, preprocessing, false).map(|(x, _)| x)
}

/// [`read_features`], and the labels of the target column, which must be
/// present (for evaluating a model on a labelled file).
pub fn read_labelled(
    path: &Path,
    preprocessing: &Preprocessing,
) -> Result<(Matrix, Vec<Label>), CsvError> {
    read_rows(path, preprocessing, true)
}

/// [`read_features`] a chunk of at most `chunk_rows` rows at a time, each
/// handed to `each` as it is read, so that a file of any length is read in
/// bounded memory (`plan predict` streams this way). Errors are those of
/// [`read_features`], located the same way, or `each`'s.
///
/// ```
/// # let dir = std::env::temp_dir().join(format!("chunks-{}", std::process::id()));
/// # std::fs::create_dir_all(&dir)?;
/// # let (train, new) = (dir.join("train.csv"), dir.join("new.csv"));
/// std::fs::write(&train, "x,label\n1,a\n2,b\n3,a\n")?;
/// std::fs::write(&new, "x\n1\n2\n3\n4\n5\n")?;
/// let (_, prep) = plan_io::read_csv(&train, &plan_io::CsvOptions::target_name("label").build()?)?;
/// let mut sizes = Vec::new();
/// plan_io::read_features_chunked(&new, &prep, 2, |x| {
///     sizes.push(x.rows());
///     Ok::<(), plan_io::CsvError>(())
/// })?;
/// assert_eq!(sizes, [2, 2, 1]);
/// # std::fs::remove_dir_all(&dir)?;
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn read_features_chunked<E: From<CsvError>>(
    path: &Path,
    preprocessing: &Preprocessing,
    chunk_rows: usize,
    mut each: impl FnMut(Matrix) -> Result<(), E>,
) -> Result<(), E> {
    for_each_rows(path, preprocessing, false, chunk_rows, |x, _| each(x))
}

fn read_rows(
    path: &Path,
    preprocessing: &Preprocessing,
    labels: bool,
) -> Result<(Matrix, Vec<Label>), CsvError> {
    let mut all = None;
    for_each_rows(path, preprocessing, labels, usize::MAX, |x, y| {
        all = Some((x, y));
        Ok::<(), CsvError>(())
    })?;
    all.ok_or_else(|| CsvError::HeaderOnly(path.to_owned()))
}

/// The rows of a file encoded by `preprocessing`, `chunk_rows` at a time
/// (with their labels when `labels`), to `each`.
fn for_each_rows<E: From<CsvError>>(
    path: &Path,
    preprocessing: &Preprocessing,
    labels: bool,
    chunk_rows: usize,
    mut each: impl FnMut(Matrix, Vec<Label>) -> Result<(), E>,
) -> Result<(), E> {
    let chunk_rows = chunk_rows.max(1);
    let mut r = reader(path, true)?;
    let header: Vec<String> = r
        .headers()
        .map_err(|e| csv_err(path, &e))?
        .iter()
        .map(str::to_owned)
        .collect();
    unique_names(path, &header).map_err(E::from)?;
    let wanted: Vec<&str> = preprocessing
        .columns()
        .iter()
        .map(ColumnEncoding::name)
        .collect();
    let target = header.iter().position(|h| h == preprocessing.target());
    let mut missing: Vec<String> = wanted
        .iter()
        .filter(|w| !header.iter().any(|h| h == *w))
        .map(|w| (*w).to_owned())
        .collect();
    if labels && target.is_none() {
        missing.push(preprocessing.target().to_owned());
    }
    let extra: Vec<String> = header
        .iter()
        .filter(|h| h.as_str() != preprocessing.target() && !wanted.contains(&h.as_str()))
        .cloned()
        .collect();
    if !missing.is_empty() || !extra.is_empty() {
        return Err(CsvError::Columns {
            path: path.to_owned(),
            missing,
            extra,
        }
        .into());
    }
    let order: Vec<usize> = wanted
        .iter()
        .filter_map(|w| header.iter().position(|h| h == w))
        .collect();
    let f = preprocessing.n_features();
    let (mut x, mut y, mut rows, mut total) = (Vec::new(), Vec::new(), 0, 0u64);
    for record in r.records() {
        let record = record.map_err(|e| csv_err(path, &e))?;
        let line = line_of(&record);
        if record.len() != header.len() {
            return Err(CsvError::Ragged {
                path: path.to_owned(),
                line,
                expected: header.len(),
                found: record.len(),
            }
            .into());
        }
        preprocessing
            .encode(
                order.iter().map(|&i| record.get(i).unwrap_or_default()),
                &mut x,
            )
            .map_err(|(k, why)| {
                field_error(path, line, order[k], &header, record.get(order[k]), why)
            })?;
        if let (true, Some(t)) = (labels, target) {
            y.push(Label::parse(record.get(t).unwrap_or_default()));
        }
        rows += 1;
        total += 1;
        if rows == chunk_rows {
            each(
                matrix(path, rows, f, std::mem::take(&mut x))?,
                std::mem::take(&mut y),
            )?;
            rows = 0;
        }
    }
    if total == 0 {
        return Err(CsvError::HeaderOnly(path.to_owned()).into());
    }
    if rows > 0 {
        each(matrix(path, rows, f, x)?, y)?;
    }
    Ok(())
}
