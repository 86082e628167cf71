//! Class labels as the user gave them, and their encoding as indices.

use std::fmt;

use serde::{Deserialize, Serialize};

use crate::error::CoreError;

/// A class label exactly as the user gave it: an integer or a text.
///
/// Integers sort before texts, and each kind sorts naturally, so the class
/// order of a model is stable and readable (`0, 1, 2` or `"benign",
/// "malignant"`).
// Externally tagged (not `untagged`): compact binary formats such as the
// model files' bincode cannot decode untagged enums.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Label {
    /// An integer label.
    Int(i64),
    /// A text label.
    Text(String),
}

impl Label {
    /// Reads a label from text: an integer when it parses as one (`"3"`,
    /// `"-1"`), the text itself otherwise.
    pub fn parse(s: &str) -> Label {
        let t = s.trim();
        t.parse::<i64>()
            .map(Label::Int)
            .unwrap_or_else(|_| Label::Text(t.to_owned()))
    }
}

impl fmt::Display for Label {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Label::Int(i) => write!(f, "{i}"),
            Label::Text(s) => f.write_str(s),
        }
    }
}

macro_rules! label_from_int {
    ($($t:ty),*) => {$(
        impl From<$t> for Label {
            fn from(v: $t) -> Self {
                Label::Int(i64::from(v))
            }
        }
    )*};
}
label_from_int!(i8, i16, i32, i64, u8, u16, u32);

impl From<&str> for Label {
    fn from(v: &str) -> Self {
        Label::Text(v.to_owned())
    }
}

impl From<String> for Label {
    fn from(v: String) -> Self {
        Label::Text(v)
    }
}

/// The sorted, distinct classes of a data set; a class's index is its
/// position here, and the row of the model's weight matrix it owns.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Classes {
    labels: Vec<Label>,
}

impl Classes {
    /// The distinct labels, sorted, and the index of every input label.
    pub fn encode(labels: impl IntoIterator<Item = Label>) -> (Classes, Vec<usize>) {
        let labels: Vec<Label> = labels.into_iter().collect();
        let mut distinct = labels.clone();
        distinct.sort();
        distinct.dedup();
        let classes = Classes { labels: distinct };
        let indices = labels
            .iter()
            .map(|l| classes.labels.binary_search(l).unwrap_or_default())
            .collect();
        (classes, indices)
    }

    /// Classes from distinct labels (sorted here); duplicates are an error.
    pub fn new(labels: Vec<Label>) -> Result<Classes, CoreError> {
        let mut sorted = labels.clone();
        sorted.sort();
        sorted.dedup();
        if sorted.len() != labels.len() {
            return Err(CoreError::InvalidParameter {
                name: "classes",
                reason: "class labels must be distinct".into(),
            });
        }
        Ok(Classes { labels: sorted })
    }

    /// Number of classes.
    pub fn len(&self) -> usize {
        self.labels.len()
    }

    /// Whether there are no classes.
    pub fn is_empty(&self) -> bool {
        self.labels.is_empty()
    }

    /// The labels, in index order.
    pub fn labels(&self) -> &[Label] {
        &self.labels
    }

    /// The label of class `index`.
    pub fn label(&self, index: usize) -> Option<&Label> {
        self.labels.get(index)
    }

    /// The index of `label`, or an error naming it.
    pub fn index_of(&self, label: &Label) -> Result<usize, CoreError> {
        self.labels
            .binary_search(label)
            .map_err(|_| CoreError::UnknownClass(label.clone()))
    }
}
