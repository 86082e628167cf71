"""Bad input to every entry point is a Python exception carrying the Rust
message, never a crash."""

import numpy as np
import pytest
from sklearn.exceptions import NotFittedError

from plan_ene import PLANClassifier, PlanError, _plan_ene


def test_nan_in_fit_and_predict(iris):
    X, y = iris
    bad = X.copy()
    bad[3, 2] = np.nan
    with pytest.raises(ValueError, match="non-finite value NaN at row 3, column 2"):
        PLANClassifier(mode="cumulative").fit(bad, y)
    clf = PLANClassifier(mode="cumulative").fit(X, y)
    with pytest.raises(PlanError, match="non-finite value inf at row 1, column 0"):
        clf.predict(np.array([[1, 2, 3, 4], [np.inf, 0, 0, 0]], dtype=np.float32))


def test_wrong_shape_and_dtype(iris):
    X, y = iris
    clf = PLANClassifier(mode="cumulative").fit(X, y)
    with pytest.raises(ValueError, match="expecting 4 features"):
        clf.predict(X[:, :3])
    with pytest.raises(ValueError):
        clf.predict(np.array([["a", "b", "c", "d"]]))
    with pytest.raises(ValueError, match="Unknown label type"):
        PLANClassifier().fit(X, np.linspace(0, 1, len(y)))
    with pytest.raises(NotFittedError):
        PLANClassifier().predict(X)


def test_bad_training_options(iris):
    X, y = iris
    with pytest.raises(PlanError, match="unknown mode `fast`"):
        PLANClassifier(mode="fast").fit(X, y)
    with pytest.raises(PlanError, match="unknown activation|activation"):
        PLANClassifier(mode="cumulative", activations="linear+nope").fit(X, y)
    with pytest.raises(PlanError, match="population"):
        PLANClassifier(population=10).fit(X, y)
    with pytest.raises(PlanError, match="unknown evolver parameter"):
        PLANClassifier(evolver={"speed": 2}).fit(X, y)


def test_unknown_label_in_partial_fit(iris):
    X, y = iris
    clf = PLANClassifier(mode="cumulative").fit(X, y)
    with pytest.raises(PlanError, match="label `7` is not one of the model's classes"):
        clf.partial_fit(X[:2], [0, 7])
    with pytest.raises(ValueError, match="needs `classes`"):
        PLANClassifier(mode="cumulative").partial_fit(X, y)


def test_raw_module_rejects_other_layouts(iris):
    X, y = iris
    X32 = np.ascontiguousarray(X, dtype=np.float32)
    model = _plan_ene.Model.fit(X32, y.astype(np.int64), [0, 1, 2], {"mode": "cumulative"})
    with pytest.raises(TypeError):
        model.predict_proba(X)  # float64
    with pytest.raises(TypeError, match="C-contiguous"):
        model.predict_proba(np.asfortranarray(X32))
    with pytest.raises(PlanError, match="label index 5"):
        _plan_ene.Model.fit(X32, np.full(len(y), 5, np.int64), [0, 1, 2], {"mode": "cumulative"})
    with pytest.raises(PlanError, match="unknown training option"):
        _plan_ene.Model.fit(X32, y.astype(np.int64), [0, 1, 2], {"speed": 1})
    with pytest.raises(PlanError, match="only one class"):
        _plan_ene.Model.fit(X32, np.zeros(len(y), np.int64), [0, 1, 2], {"mode": "cumulative"})
    with pytest.raises(PlanError):
        _plan_ene.Model.from_bytes(b"PLANMODL" + bytes(40))
