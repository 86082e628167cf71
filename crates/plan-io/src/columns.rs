//! How raw CSV columns become features: numeric columns (missing values
//! imputed with the training mean) and text columns (one-hot encoded), as
//! recorded at training time and replayed at predict time.

/// The encoding of one input column.
#[derive(Debug, Clone, PartialEq)]
pub enum ColumnEncoding {
    /// A numeric column; missing values become `fill`, its training mean.
    Numeric {
        /// Column name.
        name: String,
        /// The value imputed for a missing entry.
        fill: f32,
    },
    /// A text column, one feature per category (`name=category`), in
    /// sorted order. A missing entry encodes as all zeros.
    Categorical {
        /// Column name.
        name: String,
        /// The categories seen in training.
        categories: Vec<String>,
    },
}

impl ColumnEncoding {
    /// The column's name.
    pub fn name(&self) -> &str {
        match self {
            ColumnEncoding::Numeric { name, .. } | ColumnEncoding::Categorical { name, .. } => name,
        }
    }

    /// Features this column becomes.
    pub fn width(&self) -> usize {
        match self {
            ColumnEncoding::Numeric { .. } => 1,
            ColumnEncoding::Categorical { categories, .. } => categories.len(),
        }
    }
}

/// Everything needed to turn a raw CSV row into model features: the
/// encodings of the input columns, the target column's name, and the
/// strings that mean "missing". Stored in model files.
#[derive(Debug, Clone, PartialEq)]
pub struct Preprocessing {
    pub(crate) columns: Vec<ColumnEncoding>,
    pub(crate) target: String,
    pub(crate) missing: Vec<String>,
}

/// Why a field could not be encoded (the caller adds file and line).
pub(crate) enum FieldError {
    NotANumber,
    /// A number beyond the range of `f32` (`1e39`, `1e400`).
    OutOfRange,
    UnseenCategory,
}

/// A numeric field as a feature: parsed as `f32` directly (the nearest
/// `f32` to the decimal), or why not. Both passes over a CSV file read
/// numbers so, so the imputation means and a streaming fit's scaler are
/// those of the very features the model sees. A number beyond the range of
/// `f32` is out of range, not text (`1e39`, `1e400`); `inf` and `nan` (no
/// digit) are text.
pub(crate) fn parse_feature(field: &str) -> Result<f32, FieldError> {
    let f = field.trim();
    match f.parse::<f32>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(not_finite(f)),
        Err(_) => Err(FieldError::NotANumber),
    }
}

/// A field that parsed to an infinity or NaN: out of range when it is
/// written with digits, text (`inf`, `nan`) otherwise.
fn not_finite(field: &str) -> FieldError {
    if field.bytes().any(|b| b.is_ascii_digit()) {
        FieldError::OutOfRange
    } else {
        FieldError::NotANumber
    }
}

impl Preprocessing {
    /// An encoding of the given columns, checked: at least one column,
    /// distinct names none of which is the target, finite fills, and each
    /// text column's categories distinct and sorted (they are looked up by
    /// binary search). The error says what is wrong.
    pub fn new(
        columns: Vec<ColumnEncoding>,
        target: String,
        missing: Vec<String>,
    ) -> Result<Self, String> {
        if columns.is_empty() {
            return Err("no input columns".into());
        }
        let mut names: Vec<&str> = columns.iter().map(ColumnEncoding::name).collect();
        names.sort_unstable();
        if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
            return Err(format!("column `{}` appears twice", w[0]));
        }
        if names.binary_search(&target.as_str()).is_ok() {
            return Err(format!("the target `{target}` is also an input column"));
        }
        for c in &columns {
            match c {
                ColumnEncoding::Numeric { name, fill } if !fill.is_finite() => {
                    return Err(format!("column `{name}`: fill value {fill} is not finite"));
                }
                ColumnEncoding::Categorical { name, categories }
                    if categories.is_empty() || !categories.windows(2).all(|w| w[0] < w[1]) =>
                {
                    return Err(format!(
                        "column `{name}`: categories must be distinct, sorted and at least one"
                    ));
                }
                _ => {}
            }
        }
        Ok(Self {
            columns,
            target,
            missing,
        })
    }

    /// An encoding of numeric columns only, for a model trained on arrays
    /// rather than a CSV file (the Python package's): column `names[j]` is
    /// feature j, and `target` names the label column a CSV may also hold.
    /// No entry counts as missing: the model never imputed, so an empty
    /// or `NA` field is an error, not a guess.
    ///
    /// ```
    /// use plan_io::Preprocessing;
    /// let p = Preprocessing::numeric(&["a".into(), "b".into()], "label")?;
    /// assert_eq!(p.feature_names(), ["a", "b"]);
    /// assert!(p.missing().is_empty());
    /// assert!(Preprocessing::numeric(&["a".into(), "a".into()], "label").is_err());
    /// # Ok::<(), String>(())
    /// ```
    pub fn numeric(names: &[String], target: &str) -> Result<Self, String> {
        let columns = names
            .iter()
            .map(|name| ColumnEncoding::Numeric {
                name: name.clone(),
                fill: 0.0,
            })
            .collect();
        Self::new(columns, target.to_owned(), Vec::new())
    }

    /// The strings that mean "missing".
    pub fn missing(&self) -> &[String] {
        &self.missing
    }

    /// The input columns' encodings, in feature order.
    pub fn columns(&self) -> &[ColumnEncoding] {
        &self.columns
    }

    /// The same encoding with the labels read from column `target` (e.g. a
    /// test file whose label column has another name).
    pub fn with_target(mut self, target: &str) -> Self {
        target.clone_into(&mut self.target);
        self
    }

    /// The target column's name.
    pub fn target(&self) -> &str {
        &self.target
    }

    /// Number of features the columns become.
    pub fn n_features(&self) -> usize {
        self.columns.iter().map(ColumnEncoding::width).sum()
    }

    /// Feature names: the column name for numeric columns,
    /// `column=category` for each category of a text column.
    pub fn feature_names(&self) -> Vec<String> {
        let mut names = Vec::with_capacity(self.n_features());
        for c in &self.columns {
            match c {
                ColumnEncoding::Numeric { name, .. } => names.push(name.clone()),
                ColumnEncoding::Categorical { name, categories } => {
                    names.extend(categories.iter().map(|cat| format!("{name}={cat}")));
                }
            }
        }
        names
    }

    pub(crate) fn is_missing(&self, field: &str) -> bool {
        let f = field.trim();
        self.missing.iter().any(|m| m == f)
    }

    /// Appends the features of one row's input fields (in column order) to
    /// `out`; on error, the index of the offending field and why.
    pub(crate) fn encode<'a>(
        &self,
        fields: impl Iterator<Item = &'a str>,
        out: &mut Vec<f32>,
    ) -> Result<(), (usize, FieldError)> {
        for (i, (column, field)) in self.columns.iter().zip(fields).enumerate() {
            let missing = self.is_missing(field);
            match column {
                ColumnEncoding::Numeric { fill, .. } => {
                    let v = if missing {
                        *fill
                    } else {
                        parse_feature(field).map_err(|e| (i, e))?
                    };
                    out.push(v);
                }
                ColumnEncoding::Categorical { categories, .. } => {
                    let at = out.len();
                    out.resize(at + categories.len(), 0.0);
                    if !missing {
                        let k = categories
                            .binary_search_by(|c| c.as_str().cmp(field.trim()))
                            .map_err(|_| (i, FieldError::UnseenCategory))?;
                        out[at + k] = 1.0;
                    }
                }
            }
        }
        Ok(())
    }
}
