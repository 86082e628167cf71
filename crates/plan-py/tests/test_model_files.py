"""Model files shared with the CLI, and agreement with the Rust crates."""

import csv
import subprocess

import numpy as np
import pytest

from plan_ene import PLANClassifier, PlanError

COLUMNS = ["sepal_length", "sepal_width", "petal_length", "petal_width"]


def write_csv(path, X, y=None, columns=COLUMNS):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns + (["species"] if y is not None else []))
        for i, row in enumerate(X):
            w.writerow([repr(float(v)) for v in row] + ([y[i]] if y is not None else []))


def read_probabilities(path, classes):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return np.array([[float(r[f"p_{c}"]) for c in classes] for r in rows])


@pytest.fixture()
def iris_text(iris):
    X, y = iris
    return X.astype(np.float32), np.array(["setosa", "versicolor", "virginica"])[y]


def test_python_model_loads_in_the_cli_with_the_same_probabilities(tmp_path, plan_cli, iris_text):
    X, y = iris_text
    clf = PLANClassifier(generations=10).fit(X, y)
    clf.save(tmp_path / "py.plan")
    inspect = subprocess.run([plan_cli, "inspect", str(tmp_path / "py.plan")], capture_output=True, text=True)
    assert inspect.returncode == 0, inspect.stderr
    assert clf.model_.potentiation in inspect.stdout
    # Unnamed array columns are x0, x1, … to the CLI, as to scikit-learn.
    write_csv(tmp_path / "x.csv", X, columns=["x0", "x1", "x2", "x3"])
    out = tmp_path / "pred.csv"
    run = subprocess.run(
        [plan_cli, "predict", "--model", str(tmp_path / "py.plan"), "--data", str(tmp_path / "x.csv"), "--out", str(out)],
        capture_output=True,
        text=True,
    )
    assert run.returncode == 0, run.stderr
    np.testing.assert_allclose(read_probabilities(out, clf.classes_), clf.predict_proba(X), atol=1e-6)


def test_cli_model_loads_in_python_with_the_same_probabilities(tmp_path, plan_cli, iris_text):
    X, y = iris_text
    write_csv(tmp_path / "train.csv", X, y)
    fit = subprocess.run(
        [plan_cli, "fit", "--data", str(tmp_path / "train.csv"), "--target", "species", "--out", str(tmp_path / "cli.plan"),
         "--mode", "cumulative", "--activations", "linear,tanh"],
        capture_output=True,
        text=True,
    )
    assert fit.returncode == 0, fit.stderr
    clf = PLANClassifier.load(tmp_path / "cli.plan")
    assert list(clf.classes_) == ["setosa", "versicolor", "virginica"]
    assert list(clf.feature_names_in_) == COLUMNS
    write_csv(tmp_path / "x.csv", X)
    out = tmp_path / "pred.csv"
    subprocess.run(
        [plan_cli, "predict", "--model", str(tmp_path / "cli.plan"), "--data", str(tmp_path / "x.csv"), "--out", str(out)],
        check=True,
        capture_output=True,
    )
    np.testing.assert_allclose(clf.predict_proba(X), read_probabilities(out, clf.classes_), atol=1e-6)
    # The same fit in Python: the same model.
    ours = PLANClassifier(mode="cumulative", activations="linear+tanh").fit(X, y)
    np.testing.assert_allclose(ours.model_.weights, clf.model_.weights, atol=1e-6)


def test_save_load_round_trip_and_damaged_files(tmp_path, iris_text):
    X, y = iris_text
    clf = PLANClassifier(generations=5).fit(X, y)
    path = tmp_path / "m.plan"
    clf.save(path)
    again = PLANClassifier.load(path)
    np.testing.assert_array_equal(again.predict_proba(X), clf.predict_proba(X))
    assert list(again.classes_) == list(clf.classes_)
    data = bytearray(path.read_bytes())
    data[len(data) // 2] ^= 0x01
    path.write_bytes(bytes(data))
    with pytest.raises(PlanError, match="checksum"):
        PLANClassifier.load(path)
    path.write_bytes(b"not a model")
    with pytest.raises(PlanError):
        PLANClassifier.load(path)
    with pytest.raises(PlanError, match="No such file|not found|os error"):
        PLANClassifier.load(tmp_path / "missing.plan")
