// The classification lab in Python (part of locale_lab_py): locale_classify's classifiers,
// estimators and selection, and locale_features' map matching. The same C++ code, not a second copy.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <opencv2/core/eigen.hpp>
#include <stdexcept>

#include "locale_classify/evaluation.h"
#include "locale_features/locale_model.h"
#include "locale_features/map_matching.h"
#include "python_grids.h"

namespace py = pybind11;
using namespace locale_classify;

namespace
{
/// An opaque trainer: estimators take it without a round trip through Python per prediction.
struct PyTrainer
{
  Trainer train;
};

TieRule tieRuleOf(const std::string& name)
{
  if (name == "nearest")
    return TieRule::kNearest;
  if (name == "lowest")
    return TieRule::kLowestClass;
  throw std::invalid_argument("tie_rule must be 'nearest' or 'lowest', got '" + name + "'");
}

py::dict toDict(const ErrorEstimate& e)
{
  py::dict out;
  out["error"] = e.error;
  out["misclassified"] = e.misclassified;
  out["tested"] = e.tested;
  out["confusion"] = Eigen::MatrixXi(e.confusion);
  out["predicted"] = e.predicted;
  return out;
}

py::list toList(const std::vector<SelectionStep>& steps)
{
  py::list out;
  for (const auto& s : steps)
    out.append(py::dict(py::arg("feature") = s.feature, py::arg("misclassified") = s.misclassified,
                        py::arg("error") = s.error));
  return out;
}

// The lab's alignment search (aligned_1nn) is MatchOptions' default; every binding that aligns maps uses
// it unless told otherwise.
const locale_features::MatchOptions kLabMatch;

locale_features::MatchOptions matchOptions(const std::vector<std::string>& sensors, double max_rotation_deg,
                                           double rotation_step_deg, int max_shift_cells, double blur_sigma_cells,
                                           bool sensed_overlap_only = false)
{
  locale_features::MatchOptions o;
  o.sensed_overlap_only = sensed_overlap_only;
  o.sensors = sensors;
  o.align_sensor = sensors.empty() ? "" : sensors.front();
  o.max_rotation_deg = max_rotation_deg;
  o.rotation_step_deg = rotation_step_deg;
  o.max_shift_cells = max_shift_cells;
  o.blur_sigma_cells = blur_sigma_cells;
  return o;
}
}  // namespace

void defineLab(py::module_& m)
{
  py::class_<PyTrainer>(m, "Trainer", "A classifier ready to be trained on any subset of the patterns.");

  m.def(
      "feature_trainer",
      [](const Eigen::MatrixXd& X, const std::vector<int>& y, int classes, const std::string& classifier,
         const std::vector<int>& features, bool normalise) {
        return PyTrainer{ featureTrainer(classifierFactory(classifier), X, y, classes, features,
                                         normalise) };
      },
      py::arg("X"), py::arg("y"), py::arg("classes"), py::arg("classifier"), py::arg("features") = std::vector<int>{},
      py::arg("normalise") = true,
      "A classifier ('knn:3', 'knn:3:lowest', 'mmd:diagonal', 'bayes:shrinkage:0.2' ...) on the columns "
      "`features` of X, z-scored on each training part.");
  m.def(
      "distance_trainer",
      [](const Eigen::MatrixXd& D, const std::vector<int>& y, int classes, int k, const std::string& tie_rule) {
        return PyTrainer{ distanceTrainer(D, y, classes, k, tieRuleOf(tie_rule)) };
      },
      py::arg("D"), py::arg("y"), py::arg("classes"), py::arg("k") = 1, py::arg("tie_rule") = "nearest",
      "k-NN on a precomputed distance matrix.");

  m.def(
      "leave_one_out",
      [](const PyTrainer& t, const std::vector<int>& y, int classes) { return toDict(leaveOneOut(t.train, y, classes)); },
      py::arg("trainer"), py::arg("y"), py::arg("classes"));
  m.def(
      "resubstitution",
      [](const PyTrainer& t, const std::vector<int>& y, int classes) { return toDict(resubstitution(t.train, y, classes)); },
      py::arg("trainer"), py::arg("y"), py::arg("classes"));
  m.def(
      "holdout",
      [](const PyTrainer& t, const std::vector<int>& y, int classes, const std::vector<int>& training,
         const std::vector<int>& testing) { return toDict(holdout(t.train, y, classes, training, testing)); },
      py::arg("trainer"), py::arg("y"), py::arg("classes"), py::arg("training"), py::arg("testing"));
  m.def("stratified_split", &stratifiedSplit, py::arg("y"), py::arg("classes"), py::arg("test_fraction"),
        py::arg("seed"), "(training, testing) pattern indices, per class the given fraction tested.");
  m.def("bootstrap_samples", &bootstrapSamples, py::arg("n"), py::arg("samples") = 200, py::arg("seed") = 1);
  m.def(
      "bootstrap",
      [](const PyTrainer& t, const std::vector<int>& y, int classes, const std::vector<std::vector<int>>& samples) {
        const BootstrapEstimate b = bootstrap(t.train, y, classes, samples);
        return py::dict(py::arg("e0") = b.e0, py::arg("apparent") = b.apparent, py::arg("e632") = b.e632,
                        py::arg("e0_tested") = b.e0_tested);
      },
      py::arg("trainer"), py::arg("y"), py::arg("classes"), py::arg("samples"));
  m.def(
      "bootstrap_with_selection",
      [](const std::vector<PyTrainer>& candidates, const std::vector<int>& y, int classes,
         const std::vector<std::vector<int>>& samples) {
        std::vector<Trainer> trainers;
        for (const auto& c : candidates)
          trainers.push_back(c.train);
        const SelectionBootstrapEstimate s = bootstrapWithSelection(trainers, y, classes, samples);
        return py::dict(py::arg("e0") = s.estimate.e0, py::arg("apparent") = s.estimate.apparent,
                        py::arg("e632") = s.estimate.e632, py::arg("e0_tested") = s.estimate.e0_tested,
                        py::arg("chosen_per_sample") = s.chosen_per_sample, py::arg("chosen_on_all") = s.chosen_on_all);
      },
      py::arg("candidates"), py::arg("y"), py::arg("classes"), py::arg("samples"),
      "E0/E632 of choosing the candidate by leave-one-out inside each bootstrap sample, then testing it.");
  m.def(
      "binomial_interval",
      [](double error, int n, double z) {
        const Interval i = binomialInterval(error, n, z);
        return py::dict(py::arg("low") = i.low, py::arg("high") = i.high,
                        py::arg("approximation_valid") = i.approximation_valid);
      },
      py::arg("error"), py::arg("n"), py::arg("z") = 1.96);

  m.def(
      "forward_selection",
      [](const Eigen::MatrixXd& X, const std::vector<int>& y, int classes, const std::string& classifier,
         int max_features, bool normalise, const std::function<void(int, int)>& progress) {
        return toList(forwardSelection(classifierFactory(classifier), X, y, classes, max_features,
                                       normalise, progress));
      },
      py::arg("X"), py::arg("y"), py::arg("classes"), py::arg("classifier"), py::arg("max_features"),
      py::arg("normalise") = true, py::arg("progress") = nullptr,
      "Whitney's sequential forward selection by leave-one-out error: [{feature, misclassified, error}].");
  m.def(
      "individually_best",
      [](const Eigen::MatrixXd& X, const std::vector<int>& y, int classes, const std::string& classifier,
         int max_features, bool normalise) {
        return toList(individuallyBest(classifierFactory(classifier), X, y, classes, max_features,
                                       normalise));
      },
      py::arg("X"), py::arg("y"), py::arg("classes"), py::arg("classifier"), py::arg("max_features"),
      py::arg("normalise") = true);
  m.def(
      "exhaustive_selection",
      [](const Eigen::MatrixXd& X, const std::vector<int>& y, int classes, const std::string& classifier, int size,
         bool normalise, long max_subsets) {
        const SubsetResult r = exhaustiveSelection(classifierFactory(classifier), X, y, classes,
                                                   size, normalise, max_subsets);
        return py::dict(py::arg("features") = r.features, py::arg("misclassified") = r.misclassified,
                        py::arg("error") = r.error, py::arg("subsets_tried") = r.subsets_tried);
      },
      py::arg("X"), py::arg("y"), py::arg("classes"), py::arg("classifier"), py::arg("size"),
      py::arg("normalise") = true, py::arg("max_subsets") = 200000);

  m.def(
      "bayes_posteriors",
      [](const Eigen::MatrixXd& X, const std::vector<int>& y, int classes, const Eigen::MatrixXd& queries,
         const std::vector<double>& priors, const std::string& covariance, double shrinkage) {
        const Covariance c = covariance == "full"        ? Covariance::kFull
                             : covariance == "shrinkage" ? Covariance::kShrinkage
                             : covariance == "diagonal"
                                 ? Covariance::kDiagonal
                                 : throw std::invalid_argument("covariance must be diagonal, full or shrinkage, got '" +
                                                               covariance + "'");
        GaussianBayes bayes(priors, c, shrinkage);
        bayes.fit(X, y, classes);
        Eigen::MatrixXd out(queries.rows(), classes);
        for (Eigen::Index i = 0; i < queries.rows(); ++i)
        {
          const auto p = bayes.posteriors(queries.row(i));
          for (int c2 = 0; c2 < classes; ++c2)
            out(i, c2) = p[c2];
        }
        return out;
      },
      py::arg("X"), py::arg("y"), py::arg("classes"), py::arg("queries"), py::arg("priors") = std::vector<double>{},
      py::arg("covariance") = "diagonal", py::arg("shrinkage") = 0.2,
      "Equation 5.2's posteriors P(c | x) of each query row (no normalisation: pass z-scored features).");

  m.def("rejection_threshold", &rejectionThreshold, py::arg("D"), py::arg("y"), py::arg("training"),
        py::arg("quantile"));
  m.def(
      "held_out_locales",
      [](const Eigen::MatrixXd& D, const std::vector<int>& y, int classes, double quantile, double fraction,
         uint64_t seed, int k) {
        const OpenSetEstimate o = heldOutLocales(D, y, classes, quantile, fraction, seed, k);
        return py::dict(py::arg("false_accept") = o.false_accept, py::arg("false_reject") = o.false_reject,
                        py::arg("known_error") = o.known_error, py::arg("unknown_tested") = o.unknown_tested,
                        py::arg("known_tested") = o.known_tested, py::arg("mean_threshold") = o.mean_threshold);
      },
      py::arg("D"), py::arg("y"), py::arg("classes"), py::arg("quantile"), py::arg("known_test_fraction") = 0.3,
      py::arg("seed") = 1, py::arg("k") = 1,
      "Whole locales held out in turn: false-accept and false-reject rates of the rejection threshold.");

  m.def(
      "match_distance_matrix",
      [](const std::vector<std::map<std::string, py::array_t<uint8_t, py::array::c_style | py::array::forcecast>>>&
             map_sets,
         const std::vector<std::string>& sensors, const std::vector<double>& weights, double max_rotation_deg,
         double rotation_step_deg, int max_shift_cells, double blur_sigma_cells, bool sensed_overlap_only,
         const std::function<void(int, int)>& progress) {
        const auto options = matchOptions(sensors, max_rotation_deg, rotation_step_deg, max_shift_cells,
                                          blur_sigma_cells, sensed_overlap_only);
        std::vector<locale_features::PreparedMaps> prepared;
        for (const auto& set : map_sets)
          prepared.push_back(locale_features::prepareMaps(toGrids(set), options));
        cv::Mat D;
        if (progress)  // the callback runs Python: keep the lock, it is called from this thread only
          D = locale_features::matchDistanceMatrix(prepared, options, weights, progress);
        else
        {
          py::gil_scoped_release unlocked;
          D = locale_features::matchDistanceMatrix(prepared, options, weights);
        }
        Eigen::MatrixXd out;
        cv::cv2eigen(D, out);
        return out;
      },
      py::arg("map_sets"), py::arg("sensors") = std::vector<std::string>{ "sonar", "vision" },
      py::arg("weights") = std::vector<double>{}, py::arg("max_rotation_deg") = kLabMatch.max_rotation_deg,
      py::arg("rotation_step_deg") = kLabMatch.rotation_step_deg, py::arg("max_shift_cells") = kLabMatch.max_shift_cells,
      py::arg("blur_sigma_cells") = kLabMatch.blur_sigma_cells,
      py::arg("sensed_overlap_only") = false, py::arg("progress") = nullptr,
      "Distances sum(weight * (1 - similarity)) between aligned map sets ({sensor: grid}); the first sensor "
      "aligns (sensed_overlap_only: its similarity over what both maps sensed, MatchOptions').");
  m.def(
      "model_trainer",
      [](const std::vector<std::map<std::string, py::array_t<uint8_t, py::array::c_style | py::array::forcecast>>>&
             map_sets,
         const std::vector<int>& y, int classes, const std::vector<std::string>& sensors, double max_rotation_deg,
         bool sensed_overlap_only) {
        std::vector<locale_features::MapSet> sets;
        for (const auto& set : map_sets)
          sets.push_back(toGrids(set));
        const auto options = matchOptions(sensors, max_rotation_deg, kLabMatch.rotation_step_deg, kLabMatch.max_shift_cells,
                                          kLabMatch.blur_sigma_cells, sensed_overlap_only);
        const auto classifier =
            std::make_shared<const locale_features::LocaleModelClassifier>(std::move(sets), y, classes, options);
        return PyTrainer{ [classifier](const std::vector<int>& training) -> Predictor {
          const auto models =
              std::make_shared<const locale_features::LocaleModelClassifier::Models>(classifier->models(training));
          return [classifier, models](int pattern) { return classifier->nearest(*models, pattern); };
        } };
      },
      py::arg("map_sets"), py::arg("y"), py::arg("classes"),
      py::arg("sensors") = std::vector<std::string>{ "sonar", "vision" },
      py::arg("max_rotation_deg") = kLabMatch.max_rotation_deg, py::arg("sensed_overlap_only") = false,
      "The nearest locale model: each class's training map sets fused (locale_features::fuseMapSets), a "
      "pattern given the class whose model its maps match best (the same search as match_distance_matrix).");
  m.def(
      "match_maps",
      [](const std::map<std::string, py::array_t<uint8_t, py::array::c_style | py::array::forcecast>>& a,
         const std::map<std::string, py::array_t<uint8_t, py::array::c_style | py::array::forcecast>>& b,
         const std::vector<std::string>& sensors) {
        const auto options =
            matchOptions(sensors, kLabMatch.max_rotation_deg, kLabMatch.rotation_step_deg, kLabMatch.max_shift_cells, kLabMatch.blur_sigma_cells);
        const auto r = locale_features::matchMaps(locale_features::prepareMaps(toGrids(a), options),
                                                  locale_features::prepareMaps(toGrids(b), options), options);
        return py::dict(py::arg("similarity") = r.similarity, py::arg("rotation_deg") = r.rotation_deg,
                        py::arg("shift_x") = r.shift_x, py::arg("shift_y") = r.shift_y);
      },
      py::arg("a"), py::arg("b"), py::arg("sensors") = std::vector<std::string>{ "sonar", "vision" });
}
