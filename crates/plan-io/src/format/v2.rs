//! Format version 2: version 1's parts and a text input (the TF-IDF
//! vocabulary and idf, and the chi-squared selection, of a model fitted on
//! documents). A version-1 body is a version-2 body without a text input.
//!
//! As for version 1, these types are the bytes' schema, not the in-memory
//! types; `tests/golden_files.rs` catches a change of them.

use plan_text::{Chi2Selection, DocFrequency, TfidfParams, TfidfVectorizer};
use serde::{Deserialize, Serialize};

use super::v1;
use crate::format::FormatError;
use crate::model_file::{ModelFile, SavedModel};
use crate::text_input::TextInput;

/// The whole body.
#[derive(Debug, Serialize, Deserialize)]
pub(crate) struct File {
    model: v1::Model,
    preprocessing: Option<v1::Columns>,
    text: Option<Text>,
    metadata: v1::Metadata,
}

#[derive(Debug, Serialize, Deserialize)]
struct Text {
    column: Option<String>,
    target: Option<String>,
    options: TextOptions,
    vocabulary: Vec<String>,
    idf: Vec<f64>,
    /// The selection's kept columns (it selects from the vocabulary).
    kept: Option<Vec<usize>>,
}

#[derive(Debug, Serialize, Deserialize)]
struct TextOptions {
    lowercase: bool,
    ngram_min: usize,
    ngram_max: usize,
    min_df: Bound,
    max_df: Bound,
    max_features: Option<usize>,
    sublinear_tf: bool,
}

#[derive(Debug, Serialize, Deserialize)]
enum Bound {
    Count(usize),
    Share(f64),
}

impl From<&ModelFile> for File {
    fn from(f: &ModelFile) -> Self {
        let v1::File {
            model,
            preprocessing,
            metadata,
        } = v1::File::from(f);
        File {
            model,
            preprocessing,
            text: f.text.as_ref().map(Text::from),
            metadata,
        }
    }
}

impl From<&TextInput> for Text {
    fn from(t: &TextInput) -> Self {
        let p = t.vectorizer.params();
        let (ngram_min, ngram_max) = p.ngrams();
        Text {
            column: t.column.clone(),
            target: t.target.clone(),
            options: TextOptions {
                lowercase: p.is_lowercase(),
                ngram_min,
                ngram_max,
                min_df: p.min_df_bound().into(),
                max_df: p.max_df_bound().into(),
                max_features: p.feature_limit(),
                sublinear_tf: p.is_sublinear(),
            },
            vocabulary: t.vectorizer.vocabulary().to_vec(),
            idf: t.vectorizer.idf().to_vec(),
            kept: t.selection.as_ref().map(|s| s.kept().to_vec()),
        }
    }
}

impl From<DocFrequency> for Bound {
    fn from(d: DocFrequency) -> Self {
        match d {
            DocFrequency::Count(n) => Bound::Count(n),
            DocFrequency::Share(s) => Bound::Share(s),
        }
    }
}

impl From<Bound> for DocFrequency {
    fn from(b: Bound) -> Self {
        match b {
            Bound::Count(n) => DocFrequency::Count(n),
            Bound::Share(s) => DocFrequency::Share(s),
        }
    }
}

impl TryFrom<File> for ModelFile {
    type Error = FormatError;

    fn try_from(f: File) -> Result<Self, FormatError> {
        let mut file = ModelFile::try_from(v1::File {
            model: f.model,
            preprocessing: f.preprocessing,
            metadata: f.metadata,
        })?;
        if let Some(text) = f.text {
            let text = TextInput::try_from(text)?;
            let inconsistent = |reason: String| Err(FormatError::Inconsistent(reason));
            match &file.model {
                SavedModel::Mlp(_) => return inconsistent("a text input for an MLP".into()),
                SavedModel::Plan(m) if m.n_features() != text.n_features() => {
                    return inconsistent(format!(
                        "the text input makes {} features, the model takes {}",
                        text.n_features(),
                        m.n_features()
                    ));
                }
                SavedModel::Plan(_) => {}
            }
            if file.preprocessing.is_some() {
                return inconsistent("both CSV columns and a text input".into());
            }
            file.text = Some(text);
        }
        Ok(file)
    }
}

impl TryFrom<Text> for TextInput {
    type Error = FormatError;

    fn try_from(t: Text) -> Result<Self, FormatError> {
        let bad = |e: plan_text::TextError| FormatError::Inconsistent(e.to_string());
        let o = t.options;
        let params = TfidfParams::default()
            .lowercase(o.lowercase)
            .ngram_range(o.ngram_min, o.ngram_max)
            .min_df(o.min_df.into())
            .max_df(o.max_df.into())
            .max_features(o.max_features)
            .sublinear_tf(o.sublinear_tf);
        let n_terms = t.vocabulary.len();
        let vectorizer = TfidfVectorizer::from_parts(params, t.vocabulary, t.idf).map_err(bad)?;
        let selection = t
            .kept
            .map(|kept| Chi2Selection::from_parts(n_terms, kept))
            .transpose()
            .map_err(bad)?;
        Ok(TextInput {
            column: t.column,
            target: t.target,
            vectorizer,
            selection,
        })
    }
}

#[cfg(test)]
mod tests {
    //! A text input that does not fit its model or is itself invalid,
    //! behind a valid checksum, gives a typed error and no model.
    #![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

    use std::path::Path;

    use plan_core::{Classes, Matrix as CoreMatrix, MlpModel, PlanModel};
    use plan_text::TextClassifier;

    use super::*;
    use crate::codec;
    use crate::error::ModelFileError;
    use crate::model_file::framed;

    fn text_file() -> ModelFile {
        let docs = [
            "a late goal",
            "the goal of the match",
            "the budget vote",
            "budget voters",
        ];
        let labels = ["sport", "sport", "politics", "politics"];
        let params = PlanModel::params().build().unwrap();
        let clf =
            TextClassifier::fit(&docs, &labels, &TfidfParams::default(), Some(4), &params).unwrap();
        let mut file = ModelFile::new(SavedModel::Plan(clf.model().clone()));
        file.text = Some(TextInput::of(
            &clf,
            Some("text".into()),
            Some("topic".into()),
        ));
        file
    }

    fn load(body: &File, kind: u8) -> Result<ModelFile, ModelFileError> {
        let bytes = framed(2, kind, &codec::encode(body).unwrap());
        ModelFile::from_bytes(&bytes, Path::new("m.plan"))
    }

    fn invalid(file: &ModelFile, change: impl FnOnce(&mut File)) -> String {
        let mut body = File::from(file);
        change(&mut body);
        match load(&body, file.model.kind()) {
            Ok(_) => panic!("an invalid text input loaded"),
            Err(ModelFileError::Invalid { reason, .. }) => reason,
            Err(e) => panic!("not Invalid: {e}"),
        }
    }

    fn text(f: &mut File) -> &mut Text {
        f.text.as_mut().expect("a text input")
    }

    #[test]
    fn a_text_model_round_trips() {
        let file = text_file();
        assert_eq!(load(&File::from(&file), 0).unwrap(), file);
    }

    #[test]
    fn a_text_input_that_does_not_fit_is_refused() {
        let file = text_file();
        let r = invalid(&file, |f| text(f).kept = Some(vec![0, 1, 2]));
        assert!(r.contains("makes 3 features, the model takes 4"), "{r}");
        let r = invalid(&file, |f| text(f).kept = Some(vec![2, 1, 3, 4]));
        assert!(r.contains("strictly increasing"), "{r}");
        let r = invalid(&file, |f| text(f).vocabulary.swap(0, 1));
        assert!(r.contains("not distinct and sorted"), "{r}");
        let r = invalid(&file, |f| text(f).idf[0] = 0.5);
        assert!(r.contains("at least 1"), "{r}");
        let r = invalid(&file, |f| {
            text(f).idf.pop();
        });
        assert!(r.contains("idf values"), "{r}");
        let r = invalid(&file, |f| text(f).options.ngram_min = 0);
        assert!(r.contains("ngram_range"), "{r}");
        let mut both = file.clone();
        let numeric = |name: &str| crate::columns::ColumnEncoding::Numeric {
            name: name.into(),
            fill: 0.0,
        };
        both.preprocessing = Some(
            crate::columns::Preprocessing::new(
                ["a", "b", "c", "d"].map(numeric).to_vec(),
                "topic".into(),
                Vec::new(),
            )
            .unwrap(),
        );
        let r = invalid(&both, |_| {});
        assert!(r.contains("both CSV columns and a text input"), "{r}");
    }

    #[test]
    fn an_mlp_has_no_text_input() {
        let layers = vec![CoreMatrix::new(2, 4, vec![0.1; 8]).unwrap()];
        let classes = Classes::new(vec!["a".into(), "b".into()]).unwrap();
        let mlp = MlpModel::new(layers, Vec::new(), None, classes).unwrap();
        let mut file = text_file();
        file.model = SavedModel::Mlp(mlp);
        let r = invalid(&file, |_| {});
        assert!(r.contains("a text input for an MLP"), "{r}");
    }
}
