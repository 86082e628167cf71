//! plan-text's tokenizer, vectoriser and selection: scikit-learn's
//! semantics on small cases (the expected tokens are Python 3.11's `re`
//! with scikit-learn's pattern, recorded), and their errors.
//! `cargo xtask cross-check-text` compares whole corpora with scikit-learn.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::io::Write;

use plan_core::SparseMatrix;
use plan_text::{Chi2Selection, Corpus, DocFrequency, TextError, TfidfParams, chi2, tokenize};

#[test]
fn tokens_are_python_s_word_runs_of_two_or_more() {
    // (text, re.findall(r"(?u)\b\w\w+\b", text.lower())), from Python 3.11.
    let cases: [(&str, &[&str]); 8] = [
        ("Café crème brûlée", &["café", "crème", "brûlée"]),
        // A combining accent is not a word character to Python.
        ("cafe\u{301}s", &["cafe"]),
        ("naïve_coder x2 ²³ ½½", &["naïve_coder", "x2", "²³", "½½"]),
        ("日本語のテキスト 東京", &["日本語のテキスト", "東京"]),
        ("Ⅻ ⅫⅫ", &["ⅻⅻ"]),
        // İ lower-cases to i and a combining dot, which splits the word.
        ("Straße İstanbul ΣΊΣΥΦΟΣ", &["straße", "stanbul", "σίσυφος"]),
        ("a-b c_d 1.5 x__y", &["c_d", "x__y"]),
        // Devanagari's vowel signs are marks: no two word characters meet.
        ("हिन्दी भाषा", &[]),
    ];
    for (text, expected) in cases {
        assert_eq!(tokenize(text, true, (1, 1)), expected, "{text:?}");
    }
    assert_eq!(tokenize("Big RED", false, (1, 1)), ["Big", "RED"]);
}

#[test]
fn idf_and_rows_follow_scikit_learn_s_formulas() {
    let docs = [
        "apple apple banana",
        "banana cherry",
        "cherry cherry cherry",
    ];
    let (v, x) = TfidfParams::default().fit_transform(&docs).unwrap();
    assert_eq!(v.vocabulary(), ["apple", "banana", "cherry"]);
    // ln((1 + 3) / (1 + df)) + 1.
    let idf = |df: f64| (4.0f64 / (1.0 + df)).ln() + 1.0;
    assert_eq!(v.idf(), [idf(1.0), idf(2.0), idf(2.0)]);
    let (cols, vals) = x.row(0).unwrap();
    assert_eq!(cols, [0, 1]);
    let (a, b) = (2.0 * idf(1.0), idf(2.0));
    let norm = (a * a + b * b).sqrt();
    assert!((f64::from(vals[0]) - a / norm).abs() < 1e-7);
    assert!((f64::from(vals[1]) - b / norm).abs() < 1e-7);
    // One term: unit length whatever its count.
    assert_eq!(x.row(2).unwrap(), (&[2u32][..], &[1.0f32][..]));
    // Sublinear counts: 1 + ln 2 for "apple".
    let (_, x) = TfidfParams::default()
        .sublinear_tf(true)
        .fit_transform(&docs)
        .unwrap();
    let (_, vals) = x.row(0).unwrap();
    let a = (1.0 + 2f64.ln()) * idf(1.0);
    assert!((f64::from(vals[0]) - a / (a * a + b * b).sqrt()).abs() < 1e-7);
    // Unknown words are ignored; a document of none is an empty row.
    let y = v.transform(&["durian", "apple durian"]).unwrap();
    assert_eq!(
        (y.row(0).unwrap().0.len(), y.row(1).unwrap()),
        (0, (&[0u32][..], &[1.0f32][..]))
    );
}

#[test]
fn document_frequency_bounds_and_max_features_prune_the_vocabulary() {
    let docs = ["aa bb cc", "aa bb", "aa dd dd dd", "aa ee"];
    let vocabulary = |params: TfidfParams| params.fit(&docs).unwrap().vocabulary().to_vec();
    assert_eq!(
        vocabulary(TfidfParams::default().min_df(DocFrequency::Count(2))),
        ["aa", "bb"]
    );
    // At most half the documents: "aa" (in all 4) goes.
    assert_eq!(
        vocabulary(TfidfParams::default().max_df(DocFrequency::Share(0.5))),
        ["bb", "cc", "dd", "ee"]
    );
    // The largest corpus counts: aa 4, dd 3, then bb 2 (cc and ee have 1).
    assert_eq!(
        vocabulary(TfidfParams::default().max_features(Some(3))),
        ["aa", "bb", "dd"]
    );
    // Ties at the cut go to the earlier term: cc before ee.
    assert_eq!(
        vocabulary(TfidfParams::default().max_features(Some(4))),
        ["aa", "bb", "cc", "dd"]
    );
    assert_eq!(
        vocabulary(
            TfidfParams::default()
                .ngram_range(1, 2)
                .min_df(DocFrequency::Count(2))
        ),
        ["aa", "aa bb", "bb"]
    );
}

#[test]
fn bad_options_and_empty_vocabularies_are_errors() {
    let docs = ["aa bb", "cc"];
    let err = |params: TfidfParams| params.fit(&docs).unwrap_err();
    assert!(matches!(
        err(TfidfParams::default().ngram_range(2, 1)),
        TextError::InvalidOption {
            name: "ngram_range",
            ..
        }
    ));
    assert!(matches!(
        err(TfidfParams::default().ngram_range(0, 1)),
        TextError::InvalidOption { .. }
    ));
    assert!(matches!(
        err(TfidfParams::default().max_df(DocFrequency::Share(1.5))),
        TextError::InvalidOption { name: "max_df", .. }
    ));
    assert!(matches!(
        err(TfidfParams::default().max_features(Some(0))),
        TextError::InvalidOption { .. }
    ));
    assert!(matches!(
        err(TfidfParams::default()
            .min_df(DocFrequency::Count(2))
            .max_df(DocFrequency::Count(1))),
        TextError::InvalidOption { name: "max_df", .. }
    ));
    assert!(matches!(
        err(TfidfParams::default().min_df(DocFrequency::Count(2))),
        TextError::EmptyVocabulary(_)
    ));
    let e = TfidfParams::default().fit(&["a b", "! ?"]).unwrap_err();
    assert!(e.to_string().contains("empty vocabulary"), "{e}");
}

#[test]
fn chi2_scores_and_selection_follow_scikit_learn() {
    // Columns: only in class 0; in both alike; only in class 1 (twice); nowhere.
    let x = SparseMatrix::from_csr(
        4,
        4,
        vec![0, 2, 3, 5, 6],
        vec![0, 1, 0, 1, 2, 2],
        vec![1.0, 1.0, 1.0, 1.0, 2.0, 2.0],
    )
    .unwrap();
    let scores = chi2(&x, &[0, 0, 1, 1], 2).unwrap();
    assert_eq!(scores[..3], [2.0, 0.0, 4.0]);
    assert!(scores[3].is_nan());
    assert_eq!(
        Chi2Selection::fit(&x, &[0, 0, 1, 1], 2, 2).unwrap().kept(),
        [0, 2]
    );
    // NaN counts as the lowest score, below the 0 of column 1.
    assert_eq!(
        Chi2Selection::fit(&x, &[0, 0, 1, 1], 2, 3).unwrap().kept(),
        [0, 1, 2]
    );
    // Equal scores: the later columns are kept, as scikit-learn's stable sort keeps them.
    let tied = SparseMatrix::from_csr(2, 3, vec![0, 3, 3], vec![0, 1, 2], vec![1.0; 3]).unwrap();
    assert_eq!(
        Chi2Selection::fit(&tied, &[0, 1], 2, 2).unwrap().kept(),
        [1, 2]
    );
    for k in [0, 5] {
        assert!(matches!(
            Chi2Selection::fit(&x, &[0, 0, 1, 1], 2, k),
            Err(TextError::InvalidOption { name: "k", .. })
        ));
    }
    let negative = SparseMatrix::from_csr(2, 1, vec![0, 1, 1], vec![0], vec![-1.0]).unwrap();
    assert!(matches!(
        chi2(&negative, &[0, 1], 2),
        Err(TextError::Negative { row: 0, col: 0, .. })
    ));
    assert!(chi2(&x, &[0, 1], 2).is_err());
    assert!(chi2(&x, &[0, 0, 1, 2], 2).is_err());
    let selection = Chi2Selection::fit(&x, &[0, 0, 1, 1], 2, 1).unwrap();
    assert!(matches!(
        selection.transform(&tied),
        Err(TextError::FeatureCount {
            expected: 4,
            found: 3
        })
    ));
}

#[test]
fn orange_tab_files_are_read_and_checked() {
    let dir = std::env::temp_dir().join(format!("plan-text-tab-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let write = |name: &str, content: &str| {
        let path = dir.join(name);
        std::fs::File::create(&path)
            .unwrap()
            .write_all(content.as_bytes())
            .unwrap();
        path
    };
    let good = write(
        "good.tab",
        "Category\tText\nd\tstring\nclass\t\nsport\tthe goal\npolitics\ta vote\n",
    );
    let corpus = Corpus::read_orange_tab(&good).unwrap();
    assert_eq!(corpus.labels, ["sport", "politics"]);
    assert_eq!(corpus.texts, ["the goal", "a vote"]);
    let no_tab = write(
        "no-tab.tab",
        "Category\tText\nd\tstring\nclass\t\nsport the goal\n",
    );
    let err = Corpus::read_orange_tab(&no_tab).unwrap_err().to_string();
    assert!(err.contains("line 4 has no tab"), "{err}");
    let header = write("header.tab", "Text\nstring\n\nthe goal\n");
    assert!(Corpus::read_orange_tab(&header).is_err());
    let empty = write("empty.tab", "Category\tText\nd\tstring\nclass\t\n");
    assert!(Corpus::read_orange_tab(&empty).is_err());
    assert!(Corpus::read_orange_tab(&dir.join("missing.tab")).is_err());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn sentiment_json_files_are_read_and_checked() {
    let dir = std::env::temp_dir().join(format!("plan-text-json-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let write = |name: &str, content: &str| {
        let path = dir.join(name);
        std::fs::write(&path, content).unwrap();
        path
    };
    let good = write(
        "good.json",
        r#"[{"text":"A fine film.","class":1},{"text":"Dull.","class":0},{"text":"","class":null}]"#,
    );
    let corpus = Corpus::read_sentiment_json(&good).unwrap();
    assert_eq!(corpus.labels, ["1", "0"]);
    assert_eq!(corpus.texts, ["A fine film.", "Dull."]);
    let unlabelled = write("unlabelled.json", r#"[{"text":"no class","class":null}]"#);
    let err = Corpus::read_sentiment_json(&unlabelled)
        .unwrap_err()
        .to_string();
    assert!(err.contains("entry 0 has text but no class"), "{err}");
    assert!(Corpus::read_sentiment_json(&write("object.json", r#"{"text":"x"}"#)).is_err());
    assert!(Corpus::read_sentiment_json(&write("empty.json", "[]")).is_err());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_text_classifier_selects_names_and_checks() {
    use plan_core::{Label, PlanModel};
    use plan_text::TextClassifier;
    let docs = [
        "goal goal match",
        "late goal",
        "budget vote",
        "vote of the senate",
    ];
    let labels = ["sport", "sport", "politics", "politics"];
    let plan = PlanModel::params().build().unwrap();
    let model =
        TextClassifier::fit(&docs, &labels, &TfidfParams::default(), Some(2), &plan).unwrap();
    // The two terms of the largest chi² are the model's only features, named.
    assert_eq!(model.model().n_features(), 2);
    assert_eq!(model.model().feature_names().unwrap(), ["goal", "vote"]);
    assert_eq!(
        model.predict(&["a goal", "the vote"]).unwrap(),
        [Label::from("sport"), Label::from("politics")]
    );
    let strongest = model.strongest_terms(&Label::from("sport"), 5).unwrap();
    assert_eq!(strongest.len(), 2);
    assert_eq!(strongest[0].0, "goal");
    assert!(model.strongest_terms(&Label::from("weather"), 1).is_err());
    assert!(
        TextClassifier::fit(&docs, &labels[..3], &TfidfParams::default(), None, &plan).is_err()
    );
    assert!(TextClassifier::fit(&docs, &labels, &TfidfParams::default(), Some(99), &plan).is_err());
}
