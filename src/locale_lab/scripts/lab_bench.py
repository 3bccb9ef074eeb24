#!/usr/bin/python3
"""Benchmark of the lab's heaviest procedure: forward selection over all 24 Table 4.1 features by
leave-one-out error, then E632 (B = 200) of the five features kept, on 100 door map sets, for 3-NN
and for MMD. Ours (the C++ core through the binding) against the same procedure written with
scikit-learn (StandardScaler + classifier in a Pipeline, cross_val_predict with LeaveOneOut, the same
bootstrap indices), in one run. Both must choose the same features: the check that it is one procedure.

Prints one JSON line per classifier: seconds for ours and for scikit-learn, and their ratio.
"""

import argparse
import json
import os
import sys
import time

import numpy as np
from sklearn.base import BaseEstimator, ClassifierMixin
from sklearn.model_selection import LeaveOneOut, cross_val_predict
from sklearn.neighbors import KNeighborsClassifier
from sklearn.pipeline import make_pipeline
from sklearn.preprocessing import StandardScaler

import locale_lab_py as lf
from locale_lab.dataset import read_feature_table

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_TABLE = os.path.join(HERE, "..", "test", "data", "features_eb_floor3.csv")


class MinimumMahalanobisDiagonal(BaseEstimator, ClassifierMixin):
    """Section 5.1.2's classifier as a scikit-learn estimator (scikit-learn has none)."""

    def fit(self, X, y):
        self.classes_ = np.unique(y)
        self.means_ = np.array([X[y == c].mean(axis=0) for c in self.classes_])
        var = np.array([X[y == c].var(axis=0, ddof=1) if (y == c).sum() > 1 else np.zeros(X.shape[1])
                        for c in self.classes_])
        self.var_ = np.maximum(var, 1e-9 * np.maximum(1.0, var.max(axis=1, keepdims=True)))
        return self

    def predict(self, X):
        d = (((X[:, None, :] - self.means_[None]) ** 2) / self.var_[None]).sum(axis=2)
        return self.classes_[np.argmin(d, axis=1)]


def ours(X, y, classes, spec, samples, keep):
    steps = lf.forward_selection(X, y.tolist(), classes, spec, X.shape[1])
    chosen = [s["feature"] for s in steps[:keep]]
    e632 = lf.bootstrap(lf.feature_trainer(X, y.tolist(), classes, spec, chosen), y.tolist(), classes, samples)["e632"]
    return chosen, e632


def scikit_learn(X, y, make, samples, keep):
    def loo_errors(columns):
        predicted = cross_val_predict(make_pipeline(StandardScaler(), make()), X[:, columns], y, cv=LeaveOneOut())
        return int((predicted != y).sum())

    chosen, remaining = [], list(range(X.shape[1]))
    while remaining:  # Whitney's forward selection, ties to the lowest feature index as ours
        errors = [loo_errors(chosen + [f]) for f in remaining]
        best = remaining[int(np.argmin(errors))]
        chosen.append(best)
        remaining.remove(best)
    chosen = chosen[:keep]
    wrong = tested = 0
    for s in samples:
        out = np.setdiff1d(np.arange(len(y)), s)
        model = make_pipeline(StandardScaler(), make()).fit(X[s][:, chosen], y[s])
        wrong += int((model.predict(X[out][:, chosen]) != y[out]).sum())
        tested += len(out)
    apparent = np.mean(make_pipeline(StandardScaler(), make()).fit(X[:, chosen], y).predict(X[:, chosen]) != y)
    return chosen, 0.368 * apparent + 0.632 * wrong / tested


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--features", default=DEFAULT_TABLE, help="a dataset_features CSV (default: the test fixture)")
    p.add_argument("--type", default="door", choices=("door", "room"))
    p.add_argument("--bootstrap", type=int, default=200)
    args = p.parse_args()
    X, y, _, _ = read_feature_table(args.features, args.type)
    classes = int(y.max()) + 1
    samples = lf.bootstrap_samples(len(y), args.bootstrap, 1)
    arrays = [np.asarray(s) for s in samples]
    for name, spec, make in (("3nn", "knn:3:lowest", lambda: KNeighborsClassifier(n_neighbors=3)),
                             ("mmd", "mmd:diagonal", MinimumMahalanobisDiagonal)):
        t0 = time.perf_counter()
        our_features, our_e632 = ours(X, y, classes, spec, samples, 5)
        t1 = time.perf_counter()
        their_features, their_e632 = scikit_learn(X, y, make, arrays, 5)
        t2 = time.perf_counter()
        print(json.dumps({"bench": "lab_forward_selection_e632_%s" % name, "ours": round(t1 - t0, 4),
                          "peer": round(t2 - t1, 3), "unit": "s", "ratio": round((t2 - t1) / (t1 - t0), 1),
                          "peer_name": "scikit-learn (Pipeline, cross_val_predict, LeaveOneOut)",
                          "patterns": len(y), "features": X.shape[1], "bootstrap": args.bootstrap,
                          "same_features": our_features == their_features,
                          "e632_ours": round(our_e632, 4), "e632_peer": round(their_e632, 4)}), flush=True)
        if our_features != their_features:
            print("lab_bench: the two procedures chose different features: %s and %s" % (our_features, their_features),
                  file=sys.stderr)


if __name__ == "__main__":
    main()
