"""The lab's pipelines and their error estimates, all computed by the C++ core through locale_lab_py.

A pipeline turns a locale type's map sets (rooms or doors) into a trainer: a feature table and a
classifier (the thesis's way), or a distance matrix and a nearest-neighbour rule (aligned map matching).
Every pipeline gets the same estimates: resubstitution, holdout, leave-one-out, bootstrap E0 and E632,
each with the thesis's binomial interval.
"""

import collections

import numpy as np

import locale_lab_py as lf

# The thesis's rooms used the sonar and vision maps; its doors all three (section 5.1.3).
THESIS_SENSORS = {"room": ["sonar", "vision"], "door": ["sonar", "vision", "infrared"]}
THESIS_FEATURES = 5  # "we limit the feature space to the five best features"
MATCH_SENSORS = ["sonar", "vision"]  # the sonar map aligns, the vision map is compared at that alignment


def max_rotation_deg(full_circle):
    """The aligned matching's rotation search: all the way round, or the binding's +-20 degrees."""
    return 180.0 if full_circle else 20.0
HOLDOUT_FRACTION = 0.3
CLASSIFIER_NAMES = {"knn:3": "3-NN", "knn:1": "1-NN", "mmd:diagonal": "MMD (diagonal covariance)",
                    "bayes:shrinkage:0.2": "Gaussian Bayes, shrinkage covariance (a = 0.2)"}


class LocaleTable:
    """The map sets of one locale type, with class labels 0..classes-1 in sorted locale-id order. A locale
    with a single map set cannot be recognised under leave-one-out (nothing of it is left to train on):
    it is kept apart, in `seen_once` (id, name), out of training and testing."""

    def __init__(self, locale_type, sets):
        self.locale_type = locale_type
        of_type = [s for s in sets if s.locale_type == locale_type]
        counts = collections.Counter(s.locale_id for s in of_type)
        self.seen_once = sorted((s.locale_id, s.locale_name) for s in of_type if counts[s.locale_id] == 1)
        self.sets = [s for s in of_type if counts[s.locale_id] > 1]
        self.class_ids = sorted({s.locale_id for s in self.sets})
        self.class_names = [next(s.locale_name for s in self.sets if s.locale_id == c) for c in self.class_ids]
        self.y = [self.class_ids.index(s.locale_id) for s in self.sets]
        self.classes = len(self.class_ids)
        # The sensors every map set has: a laser-only dataset (locale_import's log_to_maps) has one map,
        # standing in for the sonar's (dataset.load_dataset), and no vision or IR map.
        self.sensors = set.intersection(*(set(s.maps) for s in self.sets)) if self.sets else set()
        self._tables = {}

    def __len__(self):
        return len(self.sets)

    def present(self, sensors):
        """Those of `sensors` every map set of the table has, in their order."""
        return [s for s in sensors if s in self.sensors]

    def features(self, sensors, log_scale=False, extras=False):
        """The Table 4.1 feature table (optionally log-scaled, with standard moments and Fourier descriptors)."""
        key = (tuple(sensors), log_scale, extras)
        if key not in self._tables:
            rows, names = [], None
            for s in self.sets:
                names, values, _ = lf.features(s.maps, sensors=sensors, log_scale=log_scale,
                                               standard_moments=extras, fourier_descriptors=8 if extras else 0)
                rows.append(values)
            self._tables[key] = (np.array(rows, dtype=float), list(names))
        return self._tables[key]


def estimates(trainer, y, classes, samples, seed):
    """Every estimator of section 5.2 for one trainer, each with its binomial interval."""
    n = len(y)
    loo = lf.leave_one_out(trainer, y, classes)
    resub = lf.resubstitution(trainer, y, classes)
    training, testing = lf.stratified_split(y, classes, HOLDOUT_FRACTION, seed)
    hold = lf.holdout(trainer, y, classes, training, testing)
    boot = lf.bootstrap(trainer, y, classes, samples)

    def interval(error, count):
        i = lf.binomial_interval(error, count)
        return [i["low"], i["high"]]

    return {
        "loo_error": loo["error"], "loo_misclassified": loo["misclassified"], "loo_ci": interval(loo["error"], n),
        "loo_predicted": loo["predicted"], "confusion": np.asarray(loo["confusion"]).tolist(),
        "resubstitution_error": resub["error"], "resubstitution_ci": interval(resub["error"], n),
        "holdout_error": hold["error"], "holdout_tested": hold["tested"],
        "holdout_ci": interval(hold["error"], hold["tested"]),
        "e0_error": boot["e0"], "e0_ci": interval(boot["e0"], n),
        "e632_error": boot["e632"], "e632_ci": interval(boot["e632"], n),
        "bootstrap_samples": len(samples),
    }


def thesis_pipeline(table, classifier, samples, seed, progress=None):
    """Normalised Table 4.1 features, Whitney's forward selection by leave-one-out error over all of them
    (the table of Tables 5.1 and 5.4), the first five kept, classified by `classifier`."""
    X, names = table.features(table.present(THESIS_SENSORS[table.locale_type]))
    steps = lf.forward_selection(X, table.y, table.classes, classifier, X.shape[1], True, progress)
    chosen = [s["feature"] for s in steps[:THESIS_FEATURES]]
    trainer = lf.feature_trainer(X, table.y, table.classes, classifier, chosen, True)
    result = estimates(trainer, table.y, table.classes, samples, seed)
    result.update(classifier=CLASSIFIER_NAMES.get(classifier, classifier), features=[names[f] for f in chosen],
                  selection=[dict(s, name=names[s["feature"]]) for s in steps], feature_indices=chosen)
    return result, trainer


def log_bayes_pipeline(table, samples, seed):
    """All log-scaled Table 4.1 features of the three maps, with standard moments and Fourier descriptors:
    no selection, the Gaussian Bayes classifier of equation 5.2 with shrinkage covariance."""
    X, names = table.features(table.present(["sonar", "vision", "infrared"]), log_scale=True, extras=True)
    spec = "bayes:shrinkage:0.2"
    trainer = lf.feature_trainer(X, table.y, table.classes, spec, [], True)
    result = estimates(trainer, table.y, table.classes, samples, seed)
    result.update(classifier=CLASSIFIER_NAMES[spec], features=names)
    return result, trainer


def match_distances(table, progress=None, sensed_overlap_only=False, full_circle=False):
    """Aligned map-matching distances between all map sets of the table (sonar aligns, vision compared);
    `sensed_overlap_only`: the aligning map compared over what both maps sensed only; `full_circle`: the
    rotation searched all the way round (+-180 degrees, not +-20), for frames whose direction is unknown."""
    return np.asarray(lf.match_distance_matrix([s.maps for s in table.sets], sensors=table.present(MATCH_SENSORS),
                                               max_rotation_deg=max_rotation_deg(full_circle),
                                               sensed_overlap_only=sensed_overlap_only, progress=progress))


def model_pipeline(table, samples, seed, sensed_overlap_only=False, full_circle=False):
    """The nearest locale model: each locale's training map sets fused in its frame, a map set given the
    locale whose model it matches best (the aligned matching of match_distances, the same options)."""
    trainer = lf.model_trainer([s.maps for s in table.sets], table.y, table.classes,
                               sensors=table.present(MATCH_SENSORS),
                               max_rotation_deg=max_rotation_deg(full_circle),
                               sensed_overlap_only=sensed_overlap_only)
    result = estimates(trainer, table.y, table.classes, samples, seed)
    result.update(classifier="nearest fused locale model (aligned matching)",
                  features=["aligned sonar map", "vision map at the sonar alignment"])
    return result, trainer


def distance_pipeline(D, table, samples, seed, classifier, features):
    trainer = lf.distance_trainer(D, table.y, table.classes, 1)
    result = estimates(trainer, table.y, table.classes, samples, seed)
    result.update(classifier=classifier, features=features)
    return result, trainer


def visit_partners(table, other, room_of_door):
    """For each map set of `table`, the index in `other` of the same visit's map set of the partner locale
    (a room's door, a door's room; run r with run r), or None when some map set has no partner."""
    door_of = {}
    for door, room in room_of_door.items():
        door_of.setdefault(room, door)
    where = {(s.locale_id, s.run): i for i, s in enumerate(other.sets)}
    partners = []
    for s in table.sets:
        partner = room_of_door.get(s.locale_id) if table.locale_type == "door" else door_of.get(s.locale_id)
        i = where.get((partner, s.run))
        if i is None:
            return None
        partners.append(i)
    return partners


def open_set(D, table, quantiles=(0.9, 0.95, 1.0), seed=1):
    """False-accept and false-reject rates of the nearest-neighbour distance threshold, whole locales held out."""
    out = []
    for q in quantiles:
        r = lf.held_out_locales(D, table.y, table.classes, q, HOLDOUT_FRACTION, seed)
        r["quantile"] = q
        out.append(r)
    return out


def agreement(room_table, room_predicted, door_table, door_predicted, room_of_door):
    """How often the room and door classifiers are right on the same visit (thesis section 5.3)."""
    partners = visit_partners(room_table, door_table, room_of_door)
    if partners is None:
        return None
    counts = {"both_right": 0, "one_wrong": 0, "both_wrong": 0}
    for i, j in enumerate(partners):
        wrong = (room_predicted[i] != room_table.y[i]) + (door_predicted[j] != door_table.y[j])
        counts[("both_right", "one_wrong", "both_wrong")[wrong]] += 1
    return counts
