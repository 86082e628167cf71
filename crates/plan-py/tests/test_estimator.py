"""PLANClassifier against scikit-learn's contract."""

import inspect
import pickle

import numpy as np
import pandas as pd
import pytest
from sklearn.model_selection import GridSearchCV
from sklearn.pipeline import make_pipeline
from sklearn.preprocessing import MinMaxScaler
from sklearn.utils.estimator_checks import check_estimator

from plan_ene import PLANClassifier, _plan_ene

# check_array_api_input skips itself unless SCIPY_ARRAY_API=1: PLAN reads
# numpy arrays only (the Rust side), so no other array API is claimed.
EXPECTED_SKIPS = {"check_array_api_input"}


def test_check_estimator_passes_every_check_that_runs():
    results = check_estimator(PLANClassifier(), on_fail=None)
    failed = [(r["check_name"], str(r["exception"])[:500]) for r in results if r["status"] == "failed"]
    skipped = {r["check_name"] for r in results if r["status"] == "skipped"}
    assert not failed, failed
    assert skipped <= EXPECTED_SKIPS, skipped
    assert len(results) > 40


def test_check_estimator_in_cumulative_mode_with_partial_fit():
    results = check_estimator(PLANClassifier(mode="cumulative"), on_fail=None)
    names = {r["check_name"] for r in results}
    failed = [(r["check_name"], str(r["exception"])[:500]) for r in results if r["status"] == "failed"]
    assert not failed, failed
    assert "check_estimators_partial_fit_n_features" in names


def test_constructor_defaults_are_the_rust_defaults():
    rust = _plan_ene.train_defaults()
    params = inspect.signature(PLANClassifier).parameters
    for name, value in rust.items():
        assert params[name].default == value, (name, params[name].default, value)
    assert set(params) == set(rust) | {"evolver"}


def test_pipeline_and_grid_search_over_activations(iris):
    X, y = iris
    pipe = make_pipeline(MinMaxScaler(), PLANClassifier(mode="cumulative"))
    assert pipe.fit(X, y).score(X, y) > 0.7
    grid = GridSearchCV(
        PLANClassifier(mode="cumulative"),
        {"activations": ["linear", "linear+tanh", ("sigmoid", "tanh")]},
        cv=3,
    )
    grid.fit(X, y)
    assert grid.best_params_["activations"] in ["linear", "linear+tanh", ("sigmoid", "tanh")]
    assert grid.best_score_ > 0.6


def test_pandas_frames_give_feature_names(iris):
    X, y = iris
    frame = pd.DataFrame(X, columns=["sepal_length", "sepal_width", "petal_length", "petal_width"])
    labels = pd.Series(np.array(["setosa", "versicolor", "virginica"])[y])
    clf = PLANClassifier(mode="cumulative").fit(frame, labels)
    assert list(clf.feature_names_in_) == list(frame.columns)
    assert clf.model_.feature_names == list(frame.columns)
    assert list(clf.classes_) == ["setosa", "versicolor", "virginica"]
    assert set(clf.predict(frame)) <= set(clf.classes_)
    with pytest.warns(UserWarning, match="feature names"):
        clf.predict(X)


def test_every_mode_trains(iris):
    X, y = iris
    for mode in ["cumulative", "activations", "weights", "weights-fit-start"]:
        clf = PLANClassifier(mode=mode, generations=10).fit(X, y)
        assert clf.score(X, y) > 0.5, mode
        assert len(clf.model_.history) == (0 if mode == "cumulative" else 10), mode


def test_same_seed_same_model_other_seed_other_model(iris):
    X, y = iris
    a = PLANClassifier(mode="weights", generations=20, random_state=3).fit(X, y)
    b = PLANClassifier(mode="weights", generations=20, random_state=3).fit(X, y)
    c = PLANClassifier(mode="weights", generations=20, random_state=4).fit(X, y)
    assert np.array_equal(a.model_.weights, b.model_.weights)
    assert not np.array_equal(a.model_.weights, c.model_.weights)


def test_partial_fit_is_the_exact_update(iris):
    X, y = iris
    rng = np.random.default_rng(0)
    order = rng.permutation(len(y))
    X, y = X[order], y[order]
    whole = PLANClassifier(mode="cumulative", activations="linear+tanh", standardize=False).fit(X, y)
    parts = PLANClassifier(mode="cumulative", activations="linear+tanh", standardize=False)
    parts.fit(X[:100], y[:100]).partial_fit(X[100:], y[100:])
    np.testing.assert_allclose(parts.model_.weights, whole.model_.weights, rtol=1e-6, atol=1e-7)
    np.testing.assert_allclose(parts.predict_proba(X), whole.predict_proba(X), atol=1e-6)
    # From nothing, batch by batch (classes on the first call).
    stream = PLANClassifier(mode="cumulative", activations="linear+tanh", standardize=False)
    for start in range(0, 150, 50):
        stream.partial_fit(X[start : start + 50], y[start : start + 50], classes=[0, 1, 2])
    np.testing.assert_allclose(stream.model_.weights, whole.model_.weights, rtol=1e-6, atol=1e-7)


def test_partial_fit_exists_only_in_cumulative_mode(iris):
    assert not hasattr(PLANClassifier(), "partial_fit")
    assert hasattr(PLANClassifier(mode="cumulative"), "partial_fit")


def test_pickle_round_trip(iris):
    X, y = iris
    clf = PLANClassifier(generations=5).fit(X, y)
    again = pickle.loads(pickle.dumps(clf))
    np.testing.assert_array_equal(again.predict_proba(X), clf.predict_proba(X))
    model = pickle.loads(pickle.dumps(clf.model_))
    np.testing.assert_array_equal(model.weights, clf.model_.weights)
    assert model.potentiation == clf.model_.potentiation
    assert again.get_params() == clf.get_params()


def test_the_readme_shows_the_one_minute_example_as_it_is():
    from pathlib import Path

    here = Path(__file__).resolve().parent.parent
    example = (here / "examples" / "one_minute.py").read_text()
    assert f"```python\n{example}```" in (here / "README.md").read_text()
