//! Words of a document, as scikit-learn's default analyzer finds them.

use std::borrow::Cow;
use std::sync::LazyLock;

use regex::Regex;

/// scikit-learn's default `token_pattern`, `(?u)\b\w\w+\b`: runs of two or
/// more word characters. Python's `\w` is a letter (categories L*), a
/// number (N*) or `_`; Rust's `\w` also takes combining marks, so the class
/// is spelled out. A maximal run of two or more is exactly what the
/// pattern's word boundaries match.
static WORD: LazyLock<Regex> = LazyLock::new(|| {
    #[allow(clippy::expect_used)] // A constant pattern; tested.
    Regex::new(r"[\p{L}\p{N}_]{2,}").expect("the token pattern compiles")
});

/// One document's terms, held without a string per term: its words as
/// spans of the (lower-cased) text, then its word n-grams (`n` ≥ 2) as
/// spans of one buffer of them.
pub(crate) struct Tokens<'a> {
    text: Cow<'a, str>,
    words: Vec<(usize, usize)>,
    grams: String,
    gram_spans: Vec<(usize, usize)>,
    with_words: bool,
}

impl<'a> Tokens<'a> {
    /// The terms of `text` (lower-cased first when `lowercase`) for the
    /// n-gram range `(min_n, max_n)`.
    pub(crate) fn new(text: &'a str, lowercase: bool, (min_n, max_n): (usize, usize)) -> Self {
        let text = if lowercase {
            Cow::Owned(text.to_lowercase())
        } else {
            Cow::Borrowed(text)
        };
        let words = if text.is_ascii() {
            ascii_words(text.as_bytes())
        } else {
            WORD.find_iter(&text)
                .map(|m| (m.start(), m.end()))
                .collect()
        };
        let (mut grams, mut gram_spans) = (String::new(), Vec::new());
        for n in min_n.max(2)..=max_n.min(words.len()) {
            for window in words.windows(n) {
                let start = grams.len();
                for (i, &(a, b)) in window.iter().enumerate() {
                    if i > 0 {
                        grams.push(' ');
                    }
                    grams.push_str(&text[a..b]);
                }
                gram_spans.push((start, grams.len()));
            }
        }
        Self {
            text,
            words,
            grams,
            gram_spans,
            with_words: min_n <= 1,
        }
    }

    /// The terms in scikit-learn's order: words, then pairs, triples….
    pub(crate) fn terms(&self) -> impl Iterator<Item = &str> {
        let words = if self.with_words {
            &self.words[..]
        } else {
            &[]
        };
        words
            .iter()
            .map(|&(a, b)| &self.text[a..b])
            .chain(self.gram_spans.iter().map(|&(a, b)| &self.grams[a..b]))
    }
}

/// The spans of [`WORD`]'s matches in ASCII text, where a word character
/// is `[A-Za-z0-9_]`: the same spans, without the automaton's cost per
/// match (most corpora are ASCII, and a TF-IDF fit is mostly this scan).
fn ascii_words(text: &[u8]) -> Vec<(usize, usize)> {
    let is_word = |b: u8| b.is_ascii_alphanumeric() || b == b'_';
    let mut words = Vec::new();
    let mut i = 0;
    while i < text.len() {
        if is_word(text[i]) {
            let start = i;
            while i < text.len() && is_word(text[i]) {
                i += 1;
            }
            if i - start >= 2 {
                words.push((start, i));
            }
        } else {
            i += 1;
        }
    }
    words
}

/// The words of `text` (lower-cased first when `lowercase`), in order, then
/// its word n-grams for `n` in `ngrams` (`(1, 1)`: words only), each n-gram
/// its words joined by one space, as scikit-learn's word analyzer makes
/// them.
///
/// ```
/// use plan_text::tokenize;
/// assert_eq!(tokenize("Don't PANIC: 42 is a number.", true, (1, 1)), ["don", "panic", "42", "is", "number"]);
/// assert_eq!(tokenize("big red dog", true, (1, 2)), ["big", "red", "dog", "big red", "red dog"]);
/// assert_eq!(tokenize("big red dog", true, (2, 3)), ["big red", "red dog", "big red dog"]);
/// ```
pub fn tokenize(text: &str, lowercase: bool, ngrams: (usize, usize)) -> Vec<String> {
    Tokens::new(text, lowercase, ngrams)
        .terms()
        .map(str::to_owned)
        .collect()
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(512))]

        /// The ASCII scan finds the pattern's matches.
        #[test]
        fn the_ascii_scan_equals_the_pattern(text in "[a-zA-Z0-9_ .,'!\\-\n\t]{0,60}") {
            let by_pattern: Vec<(usize, usize)> =
                WORD.find_iter(&text).map(|m| (m.start(), m.end())).collect();
            prop_assert_eq!(ascii_words(text.as_bytes()), by_pattern);
        }
    }
}
