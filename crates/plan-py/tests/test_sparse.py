"""scipy.sparse input: the cumulative fit in O(non-zeros), equal to the
dense fit of the same values; ENE's modes on it; and scikit-learn's text
pipeline."""

import numpy as np
import pytest
import scipy.sparse as sp
from sklearn.feature_extraction.text import TfidfVectorizer
from sklearn.pipeline import make_pipeline
from sklearn.utils.estimator_checks import check_estimator

from plan_ene import PLANClassifier

DOCS = [
    "the striker scored a late goal",
    "a goal in the final minute of the match",
    "the keeper saved a penalty",
    "the senate passed the budget vote",
    "voters backed the budget in the election",
    "the minister lost the vote",
]
LABELS = ["sport", "sport", "sport", "politics", "politics", "politics"]


@pytest.fixture
def mostly_zeros():
    rng = np.random.default_rng(3)
    X = rng.normal(size=(60, 12)).astype(np.float32)
    X[rng.random(X.shape) < 0.7] = 0.0
    y = rng.integers(0, 3, size=60)
    return X, y


@pytest.mark.parametrize("standardize", [True, False])
@pytest.mark.parametrize("activations", ["linear", "linear+tanh", ("sigmoid", "sin_plus")])
def test_a_sparse_fit_equals_the_dense_fit(mostly_zeros, standardize, activations):
    X, y = mostly_zeros
    options = dict(mode="cumulative", standardize=standardize, activations=activations)
    dense = PLANClassifier(**options).fit(X, y)
    for layout in (sp.csr_matrix, sp.csc_matrix, sp.coo_array):
        sparse = PLANClassifier(**options).fit(layout(X), y)
        np.testing.assert_allclose(sparse.model_.weights, dense.model_.weights, rtol=1e-4, atol=1e-6)
        # Either model scores either layout alike.
        np.testing.assert_allclose(sparse.predict_proba(layout(X)), dense.predict_proba(X), rtol=1e-4, atol=1e-6)
        np.testing.assert_allclose(dense.decision_function(layout(X)), dense.decision_function(X), rtol=1e-4, atol=1e-5)
        np.testing.assert_array_equal(sparse.predict(layout(X)), dense.predict(X))


def test_partial_fit_takes_sparse_chunks(mostly_zeros):
    X, y = mostly_zeros
    whole = PLANClassifier(mode="cumulative", standardize=False).fit(sp.csr_matrix(X), y)
    chunked = PLANClassifier(mode="cumulative", standardize=False)
    chunked.partial_fit(sp.csr_matrix(X[:25]), y[:25], classes=np.unique(y))
    chunked.partial_fit(sp.csr_matrix(X[25:]), y[25:])
    np.testing.assert_allclose(chunked.model_.weights, whole.model_.weights, rtol=1e-5, atol=1e-6)


def test_tfidf_pipeline():
    pipe = make_pipeline(TfidfVectorizer(), PLANClassifier(mode="cumulative"))
    pipe.fit(DOCS, LABELS)
    assert list(pipe.predict(["what a goal", "a budget vote"])) == ["sport", "politics"]
    # The same model as a fit of the densified features.
    X = TfidfVectorizer().fit_transform(DOCS)
    dense = PLANClassifier(mode="cumulative").fit(X.toarray(), LABELS)
    np.testing.assert_allclose(pipe[-1].model_.weights, dense.model_.weights, rtol=1e-4, atol=1e-6)


@pytest.mark.parametrize("mode", ["activations", "weights", "weights-fit-start"])
def test_ene_fits_sparse_input_as_it_fits_the_same_values_dense(mostly_zeros, mode):
    X, y = mostly_zeros
    options = dict(mode=mode, generations=3, random_state=1)
    clf = PLANClassifier(**options).fit(sp.csr_matrix(X), y)
    dense = PLANClassifier(**options).fit(X, y)
    fitness = lambda m: [h["best_fitness"] for h in m.model_.history]
    # Generation 0 is the same genomes, scored by a sparse product instead
    # of a dense one; the activation search, which refits its weights,
    # stays the same run to rounding (the weight modes may part once
    # rounding flips a choice).
    np.testing.assert_allclose(fitness(clf)[0], fitness(dense)[0], rtol=1e-7)
    if mode == "activations":
        np.testing.assert_allclose(fitness(clf), fitness(dense), rtol=1e-7)
        np.testing.assert_allclose(clf.model_.weights, dense.model_.weights, rtol=1e-4, atol=1e-6)
    # CSC is the same matrix: the same run; the model predicts dense and
    # sparse rows alike.
    again = PLANClassifier(**options).fit(sp.csc_matrix(X), y)
    np.testing.assert_array_equal(again.model_.weights, clf.model_.weights)
    np.testing.assert_allclose(clf.predict_proba(X), clf.predict_proba(sp.csr_matrix(X)), rtol=1e-4, atol=1e-6)
    assert PLANClassifier(mode=mode).__sklearn_tags__().input_tags.sparse


def test_a_model_from_a_sparse_fit_saves_and_loads(tmp_path, mostly_zeros):
    X, y = mostly_zeros
    clf = PLANClassifier(mode="cumulative").fit(sp.csr_matrix(X), y)
    clf.save(tmp_path / "m.plan")
    back = PLANClassifier.load(tmp_path / "m.plan")
    np.testing.assert_array_equal(back.predict_proba(sp.csr_matrix(X)), clf.predict_proba(sp.csr_matrix(X)))


@pytest.mark.parametrize("mode", ["cumulative", "activations"])
def test_scikit_learn_s_sparse_checks_run_and_pass(mode):
    results = check_estimator(PLANClassifier(mode=mode, generations=2), on_fail=None)
    by_name = {}
    for r in results:
        by_name.setdefault(r["check_name"], []).append(r["status"])
    for check in ("check_estimator_sparse_array", "check_estimator_sparse_matrix", "check_estimator_sparse_tag"):
        assert by_name.get(check) and set(by_name[check]) == {"passed"}, (check, by_name.get(check))
