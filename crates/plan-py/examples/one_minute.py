"""plan_ene in one minute: PLAN as a scikit-learn classifier, then ENE's
ask/tell loop on CartPole with the rollouts in Rust."""

import tempfile
from pathlib import Path

from sklearn.datasets import load_iris
from sklearn.model_selection import cross_val_score, train_test_split

from plan_ene import Evolver, PLANClassifier, rollout

# 1. A PLAN classifier: no hidden layer, no gradient (ENE picks the
#    activations and tunes the weights; the paper's default mode).
X, y = load_iris(return_X_y=True)
X_train, X_test, y_train, y_test = train_test_split(X, y, test_size=0.3, random_state=0, stratify=y)
clf = PLANClassifier(generations=50).fit(X_train, y_train)
print(f"iris: test accuracy {clf.score(X_test, y_test):.3f} with {clf.model_.potentiation}")
print("5-fold CV, one-pass fit:", cross_val_score(PLANClassifier(mode="cumulative"), X, y, cv=5).round(3))
path = Path(tempfile.mkdtemp()) / "iris.plan"
clf.save(path)  # the CLI's model file: `plan inspect iris.plan` reads it
assert (PLANClassifier.load(path).predict(X_test) == clf.predict(X_test)).all()

# 2. ENE's ask/tell on CartPole: PLAN policies (2 actions × 4 observations),
#    50 genomes, every generation's episodes played in Rust threads.
ev = Evolver.plan(outputs=2, inputs=4, population=50, seed=0)
for generation in range(30):
    returns = rollout(ev.ask(), "CartPole-v1", episodes=3, seed=0, generation=generation)
    ev.tell(returns)
    if returns.max() >= 500:
        break
print(f"CartPole: best return {returns.max():.0f} after {ev.generation} generations")
assert returns.max() >= 475
