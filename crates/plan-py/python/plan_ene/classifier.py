"""PLAN as a scikit-learn classifier, over the Rust model."""

from __future__ import annotations

import numbers

import numpy as np
import scipy.sparse as sp
from sklearn.base import BaseEstimator, ClassifierMixin
from sklearn.utils.metaestimators import available_if
from sklearn.utils.multiclass import check_classification_targets
from sklearn.utils.validation import check_is_fitted, validate_data

from plan_ene import _plan_ene
from plan_ene._arrays import c_array

__all__ = ["PLANClassifier"]

# The training options, keyed as the Rust side reads them (every option of
# ene_train::TrainParams; a test checks the constructor's defaults).
_OPTIONS = tuple(_plan_ene.train_defaults())


def _key(label):
    """A class label as the Rust model stores it: an int, else its text."""
    if isinstance(label, (numbers.Integral, np.integer)) and not isinstance(label, (bool, np.bool_)):
        return int(label)
    return str(label)


def _encode(y):
    """The distinct labels of y (in np.unique's order), their Rust keys, and
    each sample's index among them."""
    values, inverse = np.unique(np.asarray(y), return_inverse=True)
    return values, [_key(v) for v in values], inverse.astype(np.int64, copy=False).reshape(-1)


def _check_targets(y):
    """scikit-learn's check that y is a classification target; integer
    labels of one column always are, so only other kinds pay for it."""
    if np.asarray(y).dtype.kind not in "iub":
        check_classification_targets(y)


def _in_place(X):
    """Whether X is what the Rust side reads in place: a non-empty 2-D
    float32 numpy array in C order (then no conversion or copy is made)."""
    return (
        type(X) is np.ndarray
        and X.ndim == 2
        and X.dtype == np.float32
        and X.flags.c_contiguous
        and X.flags.aligned
        and X.shape[0] > 0
        and X.shape[1] > 0
    )


def _int_labels(y):
    """Whether y is a 1-D numpy array of integers that int64 holds exactly
    (the Rust side encodes those itself)."""
    return (
        type(y) is np.ndarray
        and y.ndim == 1
        and (y.dtype.kind == "i" or (y.dtype.kind == "u" and y.dtype.itemsize < 8))
    )


def _float32(X):
    """X as float32 in C order: read in place by Rust when it already is."""
    return c_array(X, np.float32)


def _csr(X):
    """A validated scipy.sparse CSR matrix as the Rust side reads it: its
    arrays (row offsets int64, columns int32, values float32) in canonical
    form (each row's columns sorted, no repeats) and its shape."""
    if not X.has_canonical_format:
        X = X.copy()
        X.sum_duplicates()
    return (
        np.ascontiguousarray(X.indptr, dtype=np.int64),
        np.ascontiguousarray(X.indices, dtype=np.int32),
        np.ascontiguousarray(X.data, dtype=np.float32),
        X.shape,
    )


_NO_Y = object()


def _samples(estimator, X, y=_NO_Y, reset=True):
    """X (and y, when given, even as None) validated as scikit-learn does,
    then as Rust reads them: a float32 C-order array, or a sparse matrix's
    CSR arrays."""
    if y is _NO_Y:
        X = validate_data(estimator, X, accept_sparse="csr", dtype=np.float32, order="C", ensure_all_finite=False, reset=reset)
    else:
        X, y = validate_data(
            estimator, X, y, accept_sparse="csr", dtype=np.float32, order="C", ensure_all_finite=False, reset=reset, y_numeric=False
        )
        _check_targets(y)
    X = _csr(X) if sp.issparse(X) else _float32(X)
    return X if y is _NO_Y else (X, y)


class PLANClassifier(ClassifierMixin, BaseEstimator):
    """PLAN, the Potentiation Learning Artificial Neural Network: no hidden
    layer, no gradient. Each (standardised) sample passes through a sum of
    activations, keeps its dimension, and is added to its class's weight row;
    ENE (eugenic neuroevolution) can evolve the activations and weights.

    Every parameter is an option of the Rust ``ene_train::TrainParams`` with
    its Rust default.

    Parameters
    ----------
    mode : {"weights-fit-start", "cumulative", "activations", "weights"}
        How PLAN and ENE combine: the paper's default evolves weights and
        activations from a fit start; ``"cumulative"`` is the one-pass fit
        with ``activations`` (no evolution; the only mode with
        ``partial_fit``).
    activations : str or sequence of str, default "linear"
        The potentiation of the cumulative mode, e.g. ``"linear+tanh"`` or
        ``("linear", "tanh")``.
    population, generations : int, default 26, 100
        ENE's genomes per generation and generation limit.
    batch_fraction : float or None
        Score each generation on this stratified fraction of the data.
    acc_impact, loss_impact : float, default 0.9, 0.1
        WALS weights of accuracy and loss in the fitness.
    target_accuracy, target_loss : float or None
        Stop when the best genome reaches them.
    early_stop : bool, default False
        Stop when the best accuracy stops improving.
    random_state : int, default 0
        Seed of every random draw (the Rust ``seed``).
    standardize : bool, default True
        Fit a standard scaler and store it in the model.
    validation_fraction : float or None
        Score fitness on this held-out stratified fraction.
    length_penalty : float, default 0.0
        Fitness penalty per activation of a potentiation.
    evolver : dict or None
        ENE's operator parameters (``plan_ene._plan_ene.EVOLVER_KEYS``),
        e.g. ``{"strategy": "less-selective"}``; None for the paper's.

    Attributes
    ----------
    classes_ : ndarray of shape (n_classes,)
    n_features_in_ : int
    feature_names_in_ : ndarray of str, when X had column names
    model_ : plan_ene._plan_ene.Model (weights, potentiation, history)
    """

    def __init__(
        self,
        mode="weights-fit-start",
        activations="linear",
        population=26,
        generations=100,
        batch_fraction=None,
        acc_impact=0.9,
        loss_impact=0.1,
        target_accuracy=None,
        target_loss=None,
        early_stop=False,
        random_state=0,
        standardize=True,
        validation_fraction=None,
        length_penalty=0.0,
        evolver=None,
    ):
        self.mode = mode
        self.activations = activations
        self.population = population
        self.generations = generations
        self.batch_fraction = batch_fraction
        self.acc_impact = acc_impact
        self.loss_impact = loss_impact
        self.target_accuracy = target_accuracy
        self.target_loss = target_loss
        self.early_stop = early_stop
        self.random_state = random_state
        self.standardize = standardize
        self.validation_fraction = validation_fraction
        self.length_penalty = length_penalty
        self.evolver = evolver

    def _options(self):
        options = {name: getattr(self, name) for name in _OPTIONS}
        if not isinstance(options["activations"], str):
            options["activations"] = list(options["activations"])
        return options

    def _feature_names(self):
        names = getattr(self, "feature_names_in_", None)
        return None if names is None else [str(n) for n in names]

    def _adopt(self, model, values):
        """Takes a fitted Rust model; classes_ in its column order."""
        by_key = {_key(v): v for v in values}
        self.model_ = model
        self.classes_ = np.asarray([by_key.get(k, k) for k in model.classes], dtype=np.asarray(values).dtype)
        self._codes = self.classes_.dtype == np.int64 and np.array_equal(self.classes_, np.arange(len(self.classes_)))
        return self

    def fit(self, X, y):
        """Fits on X (n_samples, n_features) and labels y. X may be a
        scipy.sparse matrix, in any mode: it is fitted in O(non-zeros)
        without densifying it (the scaler's centring becomes a per-class
        bias), and ENE scores each genome by a sparse product."""
        if _in_place(X) and _int_labels(y) and len(y) == len(X):
            # What Rust reads as it is: no validation pass in Python.
            self.n_features_in_ = X.shape[1]
            self.__dict__.pop("feature_names_in_", None)
        else:
            X, y = _samples(self, X, y)
        options, names = self._options(), self._feature_names()
        if _int_labels(y):
            model = _plan_ene.Model.fit(X, c_array(y, np.int64), None, options, self.evolver, names)
            return self._adopt(model, np.asarray(model.classes, dtype=y.dtype))
        values, keys, inverse = _encode(y)
        model = _plan_ene.Model.fit(X, inverse, keys, options, self.evolver, names)
        return self._adopt(model, values)

    def _cumulative(self):
        return self.mode == "cumulative"

    @available_if(_cumulative)
    def partial_fit(self, X, y, classes=None):
        """The exact update: ``fit(A)`` then ``partial_fit(B)`` is
        ``fit(A ∪ B)`` with the scaler of the first call (with
        ``standardize=False``, exactly the fit of the union). The first call
        needs ``classes``, every label the model will see."""
        first = not hasattr(self, "model_")
        X, y = _samples(self, X, y, reset=first)
        if first:
            if classes is None:
                raise ValueError("the first call of partial_fit needs `classes`, every label the model will see")
            values = np.unique(np.asarray(classes))
            model = _plan_ene.Model.empty(
                X, [_key(v) for v in values], self.activations, self.standardize, self._feature_names()
            )
            self._adopt(model, values)
        elif classes is not None and not np.array_equal(np.unique(np.asarray(classes)), np.sort(self.classes_)):
            raise ValueError(f"`classes` {list(classes)} differ from the model's {list(self.classes_)}")
        _, keys, inverse = _encode(y)
        self.model_ = self.model_.partial_fit(X, inverse, keys)
        return self

    def _checked(self, X):
        check_is_fitted(self, "model_")
        if _in_place(X) and X.shape[1] == self.n_features_in_ and not hasattr(self, "feature_names_in_"):
            return X
        return _samples(self, X, reset=False)

    def predict_proba(self, X):
        """Class probabilities, columns in ``classes_`` order."""
        X = self._checked(X)
        return self.model_.predict_proba(X)

    def predict_log_proba(self, X):
        """The logarithm of :meth:`predict_proba`."""
        with np.errstate(divide="ignore"):
            return np.log(self.predict_proba(X))

    def decision_function(self, X):
        """Class scores ``A(x) · Wᵀ`` (before the softmax); for two
        classes, the second's score minus the first's."""
        X = self._checked(X)
        scores = self.model_.logits(X)
        return scores[:, 1] - scores[:, 0] if scores.shape[1] == 2 else scores

    def predict(self, X):
        """The most probable class of each sample (the first on ties)."""
        X = self._checked(X)
        indices = self.model_.predict_indices(X)
        # Class codes 0..k-1 (int64) are their own indices: no lookup.
        return indices if self._codes else self.classes_.take(indices)

    def save(self, path):
        """Writes the model file (checksummed, written atomically): the
        CLI's format, so ``plan inspect`` and ``plan predict`` read it."""
        check_is_fitted(self, "model_")
        self.model_.save(str(path))

    @classmethod
    def load(cls, path):
        """A fitted classifier from a model file written here or by the CLI
        (``plan fit``); a damaged file raises :class:`PlanError`."""
        model = _plan_ene.Model.load(str(path))
        clf = cls(mode=model.mode or "cumulative", activations=model.potentiation)
        clf.n_features_in_ = model.n_features
        if model.feature_names is not None:
            clf.feature_names_in_ = np.asarray(model.feature_names, dtype=object)
        return clf._adopt(model, np.asarray(model.classes))

    def __getstate__(self):
        state = self.__dict__.copy()
        if "model_" in state:
            state["model_"] = state["model_"].to_bytes()
        return state

    def __setstate__(self, state):
        if "model_" in state:
            state["model_"] = _plan_ene.Model.from_bytes(state["model_"])
        self.__dict__.update(state)

    def __sklearn_tags__(self):
        tags = super().__sklearn_tags__()
        tags.input_tags.allow_nan = False
        tags.input_tags.sparse = True
        return tags
