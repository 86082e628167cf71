//! How raw CSV columns become features: numeric columns (missing values
//! imputed with the training mean) and text columns (one-hot encoded), as
//! recorded at training time and replayed at predict time.

use serde::{Deserialize, Serialize};

/// The encoding of one input column.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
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
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Preprocessing {
    pub(crate) columns: Vec<ColumnEncoding>,
    pub(crate) target: String,
    pub(crate) missing: Vec<String>,
}

/// Why a field could not be encoded (the caller adds file and line).
pub(crate) enum FieldError {
    NotANumber,
    UnseenCategory,
}

impl Preprocessing {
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
                        field
                            .trim()
                            .parse::<f32>()
                            .map_err(|_| (i, FieldError::NotANumber))?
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
