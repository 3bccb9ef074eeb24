"""The lab's numbers against independent implementations on the same feature table: scikit-learn's
k-NN with leave-one-out, a plain NumPy minimum Mahalanobis distance, and NumPy E0/E632 on the same
bootstrap indices. The table is the simulated building's Table 4.1 features (test/data, 200 map sets)."""

import os
import unittest

import numpy as np
from sklearn.metrics import confusion_matrix
from sklearn.model_selection import LeaveOneOut, cross_val_predict
from sklearn.neighbors import KNeighborsClassifier
from sklearn.pipeline import make_pipeline
from sklearn.preprocessing import StandardScaler

import locale_lab_py as lf
from locale_lab.dataset import read_feature_table

TABLE = os.path.join(os.path.dirname(__file__), "data", "features_eb_floor3.csv")


def load_table(locale_type):
    X, y, _, ids = read_feature_table(TABLE, locale_type)
    return X, y, len(ids)


def zscore(train, test):
    mean, std = train.mean(axis=0), train.std(axis=0, ddof=1)
    std = np.where(std > 0, std, 1.0)
    return (train - mean) / std, (test - mean) / std


def numpy_mmd_fit(X, y, classes, full):
    """Minimum Mahalanobis distance, written plainly: class means and (diagonal or full) covariances,
    the same tiny floor as ours so that a constant feature stays invertible."""
    model = []
    for c in range(classes):
        Xc = X[y == c]
        if len(Xc) == 0:
            model.append(None)
            continue
        mean = Xc.mean(axis=0)
        S = np.atleast_2d(np.cov(Xc, rowvar=False, ddof=1)) if len(Xc) > 1 else np.zeros((X.shape[1],) * 2)
        floor = 1e-9 * max(1.0, S.diagonal().max())
        S = S + floor * np.eye(len(mean)) if full else np.diag(np.maximum(S.diagonal(), floor))
        model.append((mean, np.linalg.inv(S)))
    return model


def numpy_mmd_predict(model, x):
    d = [np.inf if m is None else (x - m[0]) @ m[1] @ (x - m[0]) for m in model]
    return int(np.argmin(d))


class KnnAgainstScikitLearn(unittest.TestCase):
    def check(self, locale_type, k, features):
        X, y, classes = load_table(locale_type)
        X = X[:, features]
        theirs = cross_val_predict(make_pipeline(StandardScaler(), KNeighborsClassifier(n_neighbors=k)), X, y,
                                   cv=LeaveOneOut())
        ours = lf.leave_one_out(lf.feature_trainer(X, y.tolist(), classes, "knn:%d:lowest" % k), y.tolist(), classes)
        np.testing.assert_array_equal(ours["predicted"], theirs)
        np.testing.assert_array_equal(np.asarray(ours["confusion"]), confusion_matrix(y, theirs, labels=range(classes)))
        self.assertEqual(ours["misclassified"], int((theirs != y).sum()))
        return X, y, classes, theirs

    def test_three_nn_leave_one_out_equals_scikit_learn(self):
        for locale_type in ("room", "door"):
            for features in ([0, 1, 8, 9, 5], list(range(16)), list(range(24))):
                self.check(locale_type, 3, features)

    def test_one_and_five_nn(self):
        for k in (1, 5):
            self.check("door", k, list(range(24)))

    def test_our_tie_rule_differs_only_on_tied_votes(self):
        X, y, classes, theirs = self.check("room", 3, list(range(16)))
        ours = lf.leave_one_out(lf.feature_trainer(X, y.tolist(), classes, "knn:3"), y.tolist(), classes)["predicted"]
        for i in np.nonzero(np.array(ours) != theirs)[0]:
            train = np.delete(np.arange(len(y)), i)
            Z, z = zscore(X[train], X[i:i + 1])
            nearest = y[train][np.argsort(((Z - z) ** 2).sum(axis=1), kind="stable")[:3]]
            self.assertEqual(len(set(nearest)), 3, "pattern %d: a difference without a three-way tie" % i)
            self.assertEqual(ours[i], nearest[0], "ours takes the nearest of the tied classes")


class MmdAgainstNumPy(unittest.TestCase):
    def test_leave_one_out_diagonal_and_full(self):
        for locale_type, features in (("room", [0, 1, 2, 8, 9]), ("door", [0, 1, 16, 17, 3])):
            X, y, classes = load_table(locale_type)
            X = X[:, features]
            for spec, full in (("mmd:diagonal", False), ("mmd:full", True)):
                expected = []
                for i in range(len(y)):
                    train = np.delete(np.arange(len(y)), i)
                    Z, z = zscore(X[train], X[i])
                    expected.append(numpy_mmd_predict(numpy_mmd_fit(Z, y[train], classes, full), z))
                ours = lf.leave_one_out(lf.feature_trainer(X, y.tolist(), classes, spec), y.tolist(), classes)
                np.testing.assert_array_equal(ours["predicted"], expected, err_msg=spec + " " + locale_type)


class BootstrapAgainstNumPy(unittest.TestCase):
    def reference(self, X, y, classes, samples, fit, predict):
        wrong = tested = 0
        for s in samples:
            s = np.asarray(s)
            out = np.setdiff1d(np.arange(len(y)), s)
            Z, Zout = zscore(X[s], X[out])
            model = fit(Z, y[s])
            wrong += sum(predict(model, Zout[j]) != y[out[j]] for j in range(len(out)))
            tested += len(out)
        Z, _ = zscore(X, X)
        model = fit(Z, y)
        apparent = np.mean([predict(model, Z[i]) != y[i] for i in range(len(y))])
        e0 = wrong / tested
        return e0, apparent, 0.368 * apparent + 0.632 * e0

    def test_e0_and_e632_on_the_same_bootstrap_indices(self):
        X, y, classes = load_table("door")
        X = X[:, [0, 1, 16, 17, 3]]
        samples = lf.bootstrap_samples(len(y), 200, 1)
        self.assertEqual(samples, lf.bootstrap_samples(len(y), 200, 1), "seeded")
        knn = (lambda Z, t: KNeighborsClassifier(n_neighbors=3).fit(Z, t), lambda m, z: m.predict(z[None, :])[0])
        mmd = (lambda Z, t: numpy_mmd_fit(Z, t, classes, False), numpy_mmd_predict)
        for spec, (fit, predict) in (("knn:3:lowest", knn), ("mmd:diagonal", mmd)):
            e0, apparent, e632 = self.reference(X, y, classes, samples, fit, predict)
            ours = lf.bootstrap(lf.feature_trainer(X, y.tolist(), classes, spec), y.tolist(), classes, samples)
            self.assertAlmostEqual(ours["e0"], e0, places=12, msg=spec)
            self.assertAlmostEqual(ours["apparent"], apparent, places=12, msg=spec)
            self.assertAlmostEqual(ours["e632"], e632, places=12, msg=spec)


class BindingErrors(unittest.TestCase):
    def test_bad_input_is_named(self):
        X, y, classes = load_table("room")
        with self.assertRaisesRegex(ValueError, "classifier 'knn:x'"):
            lf.feature_trainer(X, y.tolist(), classes, "knn:x")
        with self.assertRaisesRegex(ValueError, "label 10"):
            lf.feature_trainer(X, (y + 1).tolist(), classes, "knn:3")
        with self.assertRaisesRegex(ValueError, "tie_rule"):
            lf.distance_trainer(np.zeros((len(y), len(y))), y.tolist(), classes, 1, "random")


if __name__ == "__main__":
    unittest.main()
