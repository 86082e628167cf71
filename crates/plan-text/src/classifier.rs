//! Documents to classes in one object: TF-IDF, an optional chi-squared
//! selection, and a PLAN model fitted on the sparse features.

use plan_core::{Classes, Classifier, Label, Matrix, PlanModel, PlanParams, SparseMatrix};

use crate::error::TextError;
use crate::select::Chi2Selection;
use crate::vectorizer::{TfidfParams, TfidfVectorizer};

/// A PLAN model over text: documents become TF-IDF rows (the
/// vectoriser's vocabulary and idf), optionally only the `k` features of
/// the largest chi-squared statistic, and PLAN scores them.
///
/// ```
/// use plan_core::PlanModel;
/// use plan_text::{TextClassifier, TfidfParams};
/// let docs = ["a late goal", "the goal of the match", "the budget vote", "voters and the budget"];
/// let labels = ["sport", "sport", "politics", "politics"];
/// let params = PlanModel::params().build()?;
/// let model = TextClassifier::fit(&docs, &labels, &TfidfParams::default(), None, &params)?;
/// assert_eq!(model.predict(&["what a goal", "a vote"])?, ["sport", "politics"].map(Into::into));
/// let (word, _) = model.strongest_terms(&"politics".into(), 1)?[0];
/// assert_eq!(word, "budget");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct TextClassifier {
    vectorizer: TfidfVectorizer,
    selection: Option<Chi2Selection>,
    model: PlanModel,
}

impl TextClassifier {
    /// Fits the vectoriser on `docs`, keeps the `select` best features by
    /// chi-squared if asked, and fits PLAN's cumulative rule with `plan`
    /// on the features of `docs` and their `labels`.
    pub fn fit<S, L>(
        docs: &[S],
        labels: &[L],
        tfidf: &TfidfParams,
        select: Option<usize>,
        plan: &PlanParams,
    ) -> Result<Self, TextError>
    where
        S: AsRef<str> + Sync,
        L: Clone + Into<Label>,
    {
        Self::fit_with(docs, labels, tfidf, select, |x, targets, classes| {
            Ok(plan.fit_sparse(x, targets, classes)?)
        })
    }

    /// [`TextClassifier::fit`] with the model made by `fit` from the
    /// features, each document's class index and the classes (say ENE's
    /// activation search, `ene_train::train_plan_sparse`).
    pub fn fit_with<S, L, E>(
        docs: &[S],
        labels: &[L],
        tfidf: &TfidfParams,
        select: Option<usize>,
        fit: impl FnOnce(&SparseMatrix, &[usize], Classes) -> Result<PlanModel, E>,
    ) -> Result<Self, E>
    where
        S: AsRef<str> + Sync,
        L: Clone + Into<Label>,
        E: From<TextError>,
    {
        if docs.len() != labels.len() {
            return Err(TextError::Core(plan_core::CoreError::ShapeMismatch {
                what: "labels per document",
                expected: docs.len(),
                found: labels.len(),
            })
            .into());
        }
        let (classes, targets) = Classes::encode(labels.iter().cloned().map(Into::into));
        let (vectorizer, x) = tfidf.fit_transform(docs)?;
        let (selection, x) = match select {
            Some(k) => {
                let s = Chi2Selection::fit(&x, &targets, classes.len(), k)?;
                let x = s.transform(&x)?;
                (Some(s), x)
            }
            None => (None, x),
        };
        let model = fit(&x, &targets, classes)?;
        Ok(Self::from_parts(vectorizer, selection, model)?)
    }

    /// A classifier from its parts (a saved one), checked: the selection
    /// picks from the vocabulary, the model reads the features they make,
    /// and its feature names, if it has them, are their terms (it gets
    /// them if not).
    pub fn from_parts(
        vectorizer: TfidfVectorizer,
        selection: Option<Chi2Selection>,
        model: PlanModel,
    ) -> Result<Self, TextError> {
        if let Some(s) = &selection
            && s.n_features() != vectorizer.vocabulary().len()
        {
            return Err(TextError::FeatureCount {
                expected: vectorizer.vocabulary().len(),
                found: s.n_features(),
            });
        }
        let names = feature_names(&vectorizer, selection.as_ref());
        if model.n_features() != names.len() {
            return Err(TextError::FeatureCount {
                expected: names.len(),
                found: model.n_features(),
            });
        }
        let model = match model.feature_names() {
            Some(given) if given != names.as_slice() => {
                return Err(TextError::InvalidOption {
                    name: "feature names",
                    reason: "the model's feature names are not the vectoriser's terms".into(),
                });
            }
            Some(_) => model,
            None => model.with_feature_names(names)?,
        };
        Ok(Self {
            vectorizer,
            selection,
            model,
        })
    }

    /// The features of `docs`, as the model reads them.
    pub fn features<S: AsRef<str> + Sync>(&self, docs: &[S]) -> Result<SparseMatrix, TextError> {
        let x = self.vectorizer.transform(docs)?;
        match &self.selection {
            Some(s) => s.transform(&x),
            None => Ok(x),
        }
    }

    /// Each document's class probabilities (documents × classes, in the
    /// order of [`TextClassifier::classes`]).
    pub fn predict_proba<S: AsRef<str> + Sync>(&self, docs: &[S]) -> Result<Matrix, TextError> {
        Ok(self.model.predict_proba_sparse(&self.features(docs)?)?)
    }

    /// Each document's class index (into [`TextClassifier::classes`]).
    pub fn predict_indices<S: AsRef<str> + Sync>(
        &self,
        docs: &[S],
    ) -> Result<Vec<usize>, TextError> {
        Ok(self.model.predict_indices_sparse(&self.features(docs)?)?)
    }

    /// Each document's class.
    pub fn predict<S: AsRef<str> + Sync>(&self, docs: &[S]) -> Result<Vec<Label>, TextError> {
        let classes = self.model.classes();
        Ok(self
            .predict_indices(docs)?
            .into_iter()
            .filter_map(|i| classes.label(i).cloned())
            .collect())
    }

    /// The `n` terms of the largest weight in `class`'s row, the largest
    /// first: the words that speak most for it.
    pub fn strongest_terms(&self, class: &Label, n: usize) -> Result<Vec<(&str, f32)>, TextError> {
        let row = self.model.classes().index_of(class)?;
        let weights = self
            .model
            .weights()
            .row(row)
            .ok_or(plan_core::CoreError::UnknownClass(class.clone()))?;
        let names = self.model.feature_names().unwrap_or_default();
        let mut order: Vec<usize> = (0..weights.len()).collect();
        order.sort_by(|&a, &b| weights[b].total_cmp(&weights[a]).then(a.cmp(&b)));
        Ok(order
            .into_iter()
            .take(n)
            .filter_map(|j| Some((names.get(j)?.as_str(), weights[j])))
            .collect())
    }

    /// The classes, in the model's order.
    pub fn classes(&self) -> &Classes {
        self.model.classes()
    }

    /// The fitted vectoriser.
    pub fn vectorizer(&self) -> &TfidfVectorizer {
        &self.vectorizer
    }

    /// The feature selection, if the fit made one.
    pub fn selection(&self) -> Option<&Chi2Selection> {
        self.selection.as_ref()
    }

    /// The PLAN model (its features named by their terms).
    pub fn model(&self) -> &PlanModel {
        &self.model
    }
}

/// The terms of the model's columns.
fn feature_names(vectorizer: &TfidfVectorizer, selection: Option<&Chi2Selection>) -> Vec<String> {
    let vocabulary = vectorizer.vocabulary();
    match selection {
        Some(s) => s.kept().iter().map(|&j| vocabulary[j].clone()).collect(),
        None => vocabulary.to_vec(),
    }
}
