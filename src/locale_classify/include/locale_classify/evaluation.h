/**
 * @file evaluation.h
 * @brief Error estimation (thesis section 5.2), feature selection (5.1.3) and unknown-locale rejection.
 *
 * Every estimator works through a Trainer: given the indices of the training patterns (repeats allowed,
 * as a bootstrap sample has them) it returns a predictor of any pattern's class. A feature-table
 * classifier (featureTrainer) and a nearest-neighbour rule on a precomputed distance matrix
 * (distanceTrainer, e.g. of aligned map matching) are both Trainers, so both get the same estimates.
 */
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "locale_classify/classifiers.h"

namespace locale_classify
{
using Predictor = std::function<int(int pattern)>;
using Trainer = std::function<Predictor(const std::vector<int>& training_patterns)>;
using ClassifierFactory = std::function<std::unique_ptr<Classifier>()>;

/**
 * @brief A classifier on the columns `features` of X (all if empty); with `normalise` the z-score is
 * fitted on the training patterns only, then applied to every pattern it predicts.
 */
Trainer featureTrainer(const ClassifierFactory& make, const Eigen::MatrixXd& X, const std::vector<int>& y,
                       int classes, const std::vector<int>& features = {}, bool normalise = true);

/**
 * @brief k-NN on a precomputed symmetric distance matrix D (n x n): the k training patterns nearest a
 * pattern vote, ties as KNearestNeighbours (equal distances keep the training order).
 */
Trainer distanceTrainer(const Eigen::MatrixXd& D, const std::vector<int>& y, int classes, int k = 1,
                        TieRule tie_rule = TieRule::kNearest);

/// An error estimate on some test patterns.
struct ErrorEstimate
{
  double error = 0.0;
  int misclassified = 0;
  int tested = 0;
  Eigen::MatrixXi confusion;   ///< rows: true class, columns: predicted class
  std::vector<int> predicted;  ///< per tested pattern, in the order tested (leave-one-out: pattern order)
};

/// Leave-one-out: each pattern classified by the classifier trained on all the others.
ErrorEstimate leaveOneOut(const Trainer& train, const std::vector<int>& y, int classes);
/// The apparent (resubstitution) error: trained and tested on all patterns.
ErrorEstimate resubstitution(const Trainer& train, const std::vector<int>& y, int classes);
/// Holdout: trained on `training`, tested on `testing`.
ErrorEstimate holdout(const Trainer& train, const std::vector<int>& y, int classes, const std::vector<int>& training,
                      const std::vector<int>& testing);

/// A seeded stratified split: per class, round(test_fraction * its count) patterns (at least one left to
/// train on) go to the test part. Returns {training, testing}.
std::pair<std::vector<int>, std::vector<int>> stratifiedSplit(const std::vector<int>& y, int classes,
                                                              double test_fraction, uint64_t seed);

/// B bootstrap samples of n pattern indices, drawn with replacement; the same for a seed.
std::vector<std::vector<int>> bootstrapSamples(int n, int samples, uint64_t seed);

struct BootstrapEstimate
{
  double e0 = 0.0;        ///< errors on the patterns left out of each sample, over all samples (section 5.2)
  double apparent = 0.0;  ///< resubstitution error
  double e632 = 0.0;      ///< 0.368 apparent + 0.632 E0 (Efron)
  long e0_tested = 0;     ///< left-out patterns over all samples
};

/// E0 and E632 over the given bootstrap samples (bootstrapSamples(n, 200, seed) by default).
BootstrapEstimate bootstrap(const Trainer& train, const std::vector<int>& y, int classes,
                            const std::vector<std::vector<int>>& samples);

/// The bootstrap of a whole procedure: "choose among candidates, then classify".
struct SelectionBootstrapEstimate
{
  BootstrapEstimate estimate;         ///< of the procedure, not of any one candidate
  std::vector<int> chosen_per_sample; ///< per bootstrap sample, the candidate it chose
  int chosen_on_all = -1;             ///< the candidate chosen on all patterns (the apparent error's)
};

/**
 * @brief E0 and E632 of choosing, inside each bootstrap sample only, the candidate with the fewest
 * leave-one-out errors among the sample's distinct patterns (ties: the first), then testing it on the
 * patterns the sample left out. The choice never sees the patterns it is tested on.
 */
SelectionBootstrapEstimate bootstrapWithSelection(const std::vector<Trainer>& candidates, const std::vector<int>& y,
                                                  int classes, const std::vector<std::vector<int>>& samples);

/// The thesis's binomial interval for an error rate from n test patterns: the normal approximation.
struct Interval
{
  double low = 0.0, high = 0.0;
  bool approximation_valid = false;  ///< n e (1 - e) > 5, as the De Moivre-Laplace theorem needs
};
Interval binomialInterval(double error, int n, double z = 1.96);

/// One step of a selection: the feature added, and the leave-one-out result of the subset so far.
struct SelectionStep
{
  int feature = -1;
  int misclassified = 0;  ///< tau of Tables 5.1 and 5.4
  double error = 0.0;
};

/// Called after each step of a selection with (steps done, steps in all).
using Progress = std::function<void(int, int)>;

/**
 * @brief Sequential forward selection (Whitney): starting empty, add each time the feature whose
 * addition gives the lowest leave-one-out error (ties: the lowest feature index), up to `max_features`.
 */
std::vector<SelectionStep> forwardSelection(const ClassifierFactory& make, const Eigen::MatrixXd& X,
                                            const std::vector<int>& y, int classes, int max_features,
                                            bool normalise = true, const Progress& progress = nullptr);

/// Individually best features: ranked by their own leave-one-out error (ties: lowest index), the
/// subsets of the first 1, 2, ... `max_features` of them, each with its leave-one-out error.
std::vector<SelectionStep> individuallyBest(const ClassifierFactory& make, const Eigen::MatrixXd& X,
                                            const std::vector<int>& y, int classes, int max_features,
                                            bool normalise = true);

struct SubsetResult
{
  std::vector<int> features;
  int misclassified = 0;
  double error = 0.0;
  long subsets_tried = 0;
};

/// Exhaustive search: the subset of `size` features with the lowest leave-one-out error (ties: the
/// lexicographically first). @throws std::invalid_argument when there are more than `max_subsets`.
SubsetResult exhaustiveSelection(const ClassifierFactory& make, const Eigen::MatrixXd& X, const std::vector<int>& y,
                                 int classes, int size, bool normalise = true, long max_subsets = 200000);

/// The columns `features` of X (all if empty).
Eigen::MatrixXd selectColumns(const Eigen::MatrixXd& X, const std::vector<int>& features);

/**
 * @brief Unknown-locale rejection on a distance matrix: a pattern whose distance to every training
 * pattern exceeds the threshold is reported unknown. The threshold is chosen on training data only: the
 * `quantile` of each training pattern's distance to its nearest other training pattern of the same class.
 */
double rejectionThreshold(const Eigen::MatrixXd& D, const std::vector<int>& y, const std::vector<int>& training,
                          double quantile);

struct OpenSetEstimate
{
  double false_accept = 0.0;  ///< patterns of a held-out locale accepted as a known one
  double false_reject = 0.0;  ///< held-out patterns of known locales rejected as unknown
  double known_error = 0.0;   ///< known patterns accepted but given the wrong locale
  int unknown_tested = 0, known_tested = 0;
  double mean_threshold = 0.0;
};

/**
 * @brief Whole locales held out: for each class in turn, train on the other classes less a stratified
 * `known_test_fraction` of their patterns (seeded), pick the threshold on that training part, and test
 * the held-out class (it should be rejected) and the held-out known patterns (they should be accepted).
 */
OpenSetEstimate heldOutLocales(const Eigen::MatrixXd& D, const std::vector<int>& y, int classes, double quantile,
                               double known_test_fraction = 0.3, uint64_t seed = 1, int k = 1);

}  // namespace locale_classify
