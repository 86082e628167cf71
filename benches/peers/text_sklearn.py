"""scikit-learn's side of `cargo xtask cross-check-text`.

Usage:
  text_sklearn.py dump CORPORA OUT CONFIGS_JSON
  text_sklearn.py pipeline CORPORA CORPUS MODEL
  text_sklearn.py cv SENTENCES_JSON FOLDS K

`dump` writes, for each configuration (a corpus, TfidfVectorizer options,
a k for SelectKBest(chi2)), OUT/<name>/: the vocabulary (one term a line),
the idf, the train and test TF-IDF matrices (CSR arrays, little-endian
binaries), the chi2 scores and the kept columns.

`pipeline` reads a corpus's train and test files, vectorises them with
TfidfVectorizer's defaults, fits MODEL (NearestCentroid, MultinomialNB,
LogisticRegression or LinearSVC) and predicts the test documents; it
prints the test accuracy, the seconds from files to predictions and the
process's peak resident memory as JSON. One process per model, so that
each peak is its own.

`cv` cross-validates the four models on a sentiment JSON file (the npm
package `sentiment`'s `[{text, class}]`), with the fold of each sentence
read from FOLDS (one a line), at every TF-IDF feature and at the K of the
largest chi2 (selected on each training fold); it prints the mean test
accuracies (`MODEL@all`, `MODEL@K`) and the seconds of each whole
cross-validation (`MODEL@all@seconds`, …) as JSON.
"""

import json
import pathlib
import resource
import sys
import time

import numpy as np
from sklearn.feature_extraction.text import TfidfVectorizer
from sklearn.feature_selection import SelectKBest, chi2
from sklearn.model_selection import PredefinedSplit, cross_val_score
from sklearn.pipeline import make_pipeline
from sklearn.linear_model import LogisticRegression
from sklearn.naive_bayes import MultinomialNB
from sklearn.neighbors import NearestCentroid
from sklearn.svm import LinearSVC


def read_tab(path):
    """An Orange .tab file of a class and a text column."""
    labels, texts = [], []
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f.read().split("\n")):
            if n < 3 or not line:
                continue
            label, text = line.split("\t", 1)
            labels.append(label)
            texts.append(text)
    return texts, labels


def write_csr(out, name, x):
    x = x.tocsr()
    x.sort_indices()
    x.indptr.astype("<i8").tofile(out / f"{name}.indptr")
    x.indices.astype("<i4").tofile(out / f"{name}.indices")
    x.data.astype("<f8").tofile(out / f"{name}.data")


MODELS = {
    "NearestCentroid": NearestCentroid,
    "MultinomialNB": MultinomialNB,
    "LogisticRegression": lambda: LogisticRegression(max_iter=1000),
    "LinearSVC": LinearSVC,
}


def dump(corpora, out_root, configs):
    for config in configs:
        out = out_root / config["name"]
        out.mkdir(parents=True, exist_ok=True)
        train_x, train_y = read_tab(corpora / f"{config['corpus']}-train.tab")
        test_x, _ = read_tab(corpora / f"{config['corpus']}-test.tab")
        options = dict(config["options"])
        if "ngram_range" in options:
            options["ngram_range"] = tuple(options["ngram_range"])
        vectorizer = TfidfVectorizer(**options)
        x_train = vectorizer.fit_transform(train_x)
        x_test = vectorizer.transform(test_x)
        vocabulary = vectorizer.get_feature_names_out()
        (out / "vocabulary.txt").write_text("".join(t + "\n" for t in vocabulary), encoding="utf-8")
        vectorizer.idf_.astype("<f8").tofile(out / "idf")
        write_csr(out, "train", x_train)
        write_csr(out, "test", x_test)
        scores, _ = chi2(x_train, train_y)
        scores.astype("<f8").tofile(out / "chi2")
        kept = SelectKBest(chi2, k=config["k"]).fit(x_train, train_y).get_support(indices=True)
        kept.astype("<i8").tofile(out / "kept")
        print(f"[scikit-learn] {config['name']}: {x_train.shape[1]} terms", flush=True)


def pipeline(corpora, corpus, model):
    start = time.perf_counter()
    train_x, train_y = read_tab(corpora / f"{corpus}-train.tab")
    test_x, test_y = read_tab(corpora / f"{corpus}-test.tab")
    vectorizer = TfidfVectorizer()
    fitted = MODELS[model]().fit(vectorizer.fit_transform(train_x), train_y)
    predicted = fitted.predict(vectorizer.transform(test_x))
    seconds = time.perf_counter() - start
    accuracy = float(np.mean(np.asarray(predicted) == np.asarray(test_y)))
    peak_kib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    print(json.dumps({"accuracy": accuracy, "seconds": seconds, "peak_kib": peak_kib}))


def cv(sentences, folds, k):
    entries = [e for e in json.loads(pathlib.Path(sentences).read_text(encoding="utf-8")) if e["class"] is not None]
    texts = [e["text"] for e in entries]
    labels = np.asarray([e["class"] for e in entries])
    split = PredefinedSplit(np.loadtxt(folds, dtype=np.int64))
    out = {}
    for name, make in MODELS.items():
        for features in ("all", k):
            steps = [TfidfVectorizer()] + ([] if features == "all" else [SelectKBest(chi2, k=features)]) + [make()]
            start = time.perf_counter()
            out[f"{name}@{features}"] = float(cross_val_score(make_pipeline(*steps), texts, labels, cv=split).mean())
            out[f"{name}@{features}@seconds"] = time.perf_counter() - start
    print(json.dumps(out))


def main():
    if sys.argv[1] == "cv":
        cv(sys.argv[2], sys.argv[3], int(sys.argv[4]))
    elif sys.argv[1] == "dump":
        dump(pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3]), json.loads(sys.argv[4]))
    else:
        pipeline(pathlib.Path(sys.argv[2]), sys.argv[3], sys.argv[4])


if __name__ == "__main__":
    main()
