"""scikit-learn's default logistic regression and random forest on the
splits `cargo xtask bench-peers --baselines-only` passes, as JSON on stdout.

Usage: sklearn_baselines.py SPLITS.json

SPLITS.json lists {"name", "train": [[...]], "train_y", "test", "test_y",
"seeds"}: the raw (unscaled) rows of each split. Both models run on
standard-scaled inputs (the scaler fitted on the training rows), as the
paper's scripts run them; the forest once per seed (random_state = seed).
"""
import json
import sys

import numpy as np
from sklearn.ensemble import RandomForestClassifier
from sklearn.linear_model import LogisticRegression
from sklearn.preprocessing import StandardScaler


def main():
    cases = json.load(open(sys.argv[1]))
    out = []
    for case in cases:
        xtr, xte = np.array(case["train"]), np.array(case["test"])
        ytr, yte = np.array(case["train_y"]), np.array(case["test_y"])
        scaler = StandardScaler().fit(xtr)
        xtr, xte = scaler.transform(xtr), scaler.transform(xte)
        lr = LogisticRegression().fit(xtr, ytr).score(xte, yte)
        rf = [
            RandomForestClassifier(random_state=s).fit(xtr, ytr).score(xte, yte)
            for s in case["seeds"]
        ]
        out.append({"name": case["name"], "logistic_regression": lr, "random_forest": rf})
    json.dump(out, sys.stdout)


if __name__ == "__main__":
    main()
