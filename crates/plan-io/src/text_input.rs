//! How a text model reads documents: where they came from, the fitted
//! TF-IDF vocabulary and idf, and the chi-squared selection, if any.

use plan_text::{Chi2Selection, TextClassifier, TfidfVectorizer};

/// A model's text input: `plan predict` and `plan evaluate` turn raw
/// documents into its features with these, as the fit did.
#[derive(Debug, Clone, PartialEq)]
pub struct TextInput {
    /// The CSV column the documents were read from (`None` for a folder of
    /// one sub-folder of files per class).
    pub column: Option<String>,
    /// The CSV column of the labels (`None` for a folder).
    pub target: Option<String>,
    /// The fitted vocabulary and idf.
    pub vectorizer: TfidfVectorizer,
    /// The kept features, when the fit selected some.
    pub selection: Option<Chi2Selection>,
}

impl TextInput {
    /// The text input of `classifier`, its documents read from `column`
    /// and labels from `target` of a CSV (both `None` for a folder).
    pub fn of(classifier: &TextClassifier, column: Option<String>, target: Option<String>) -> Self {
        Self {
            column,
            target,
            vectorizer: classifier.vectorizer().clone(),
            selection: classifier.selection().cloned(),
        }
    }

    /// The number of features it makes: the kept ones, or the vocabulary.
    pub fn n_features(&self) -> usize {
        self.selection
            .as_ref()
            .map_or(self.vectorizer.vocabulary().len(), |s| s.kept().len())
    }
}
