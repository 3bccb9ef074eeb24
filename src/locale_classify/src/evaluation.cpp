#include "locale_classify/evaluation.h"
#include "locale_core/parallel.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

namespace locale_classify
{
namespace
{
void checkLabels(const std::vector<int>& y, int classes)
{
  if (y.empty())
    throw std::invalid_argument("no patterns to evaluate");
  checkLabelRange(y, classes);
}

/// The errors on the patterns a bootstrap sample left out.
void testLeftOut(const Predictor& predict, const std::vector<int>& y, const std::vector<int>& sample, long* wrong,
                 long* left_out)
{
  std::vector<char> in(y.size(), 0);
  for (int i : sample)
    in.at(i) = 1;
  for (size_t i = 0; i < y.size(); ++i)
    if (!in[i])
    {
      *wrong += predict(static_cast<int>(i)) != y[i];
      ++*left_out;
    }
}

/**
 * E0 and E632 of `predictorFor(b)`, the predictor trained on sample b: the errors on the patterns each
 * sample left out, pooled over the samples (section 5.2), which share the machine's threads.
 */
BootstrapEstimate pooledBootstrap(const std::vector<std::vector<int>>& samples, const std::vector<int>& y,
                                  const std::function<Predictor(int)>& predictorFor, double apparent)
{
  // Per-sample counts, added up afterwards: the threads never write the same counter.
  std::vector<long> wrong_in(samples.size(), 0), left_out_in(samples.size(), 0);
  locale_core::parallelFor(static_cast<int>(samples.size()),
              [&](int b, bool) { testLeftOut(predictorFor(b), y, samples[b], &wrong_in[b], &left_out_in[b]); });
  const long wrong = std::accumulate(wrong_in.begin(), wrong_in.end(), 0L);
  BootstrapEstimate out;
  out.e0_tested = std::accumulate(left_out_in.begin(), left_out_in.end(), 0L);
  out.e0 = out.e0_tested > 0 ? static_cast<double>(wrong) / out.e0_tested : 0.0;
  out.apparent = apparent;
  out.e632 = 0.368 * out.apparent + 0.632 * out.e0;
  return out;
}

ErrorEstimate test(const Predictor& predict, const std::vector<int>& y, int classes, const std::vector<int>& testing)
{
  ErrorEstimate out;
  out.confusion = Eigen::MatrixXi::Zero(classes, classes);
  for (int i : testing)
  {
    const int p = predict(i);
    out.predicted.push_back(p);
    ++out.confusion(y.at(i), p);
    out.misclassified += p != y[i];
  }
  out.tested = static_cast<int>(testing.size());
  out.error = out.tested > 0 ? static_cast<double>(out.misclassified) / out.tested : 0.0;
  return out;
}

std::vector<int> allPatterns(size_t n)
{
  std::vector<int> out(n);
  std::iota(out.begin(), out.end(), 0);
  return out;
}

/// The training patterns sorted by distance to `pattern` (ties: training order), at most k of them.
std::vector<int> nearestTraining(const Eigen::MatrixXd& D, const std::vector<int>& training, int pattern, int k)
{
  std::vector<int> order(training.size());
  std::iota(order.begin(), order.end(), 0);
  k = std::min<int>(k, static_cast<int>(order.size()));
  std::partial_sort(order.begin(), order.begin() + k, order.end(), [&](int a, int b) {
    const double da = D(pattern, training[a]), db = D(pattern, training[b]);
    return da < db || (da == db && a < b);
  });
  order.resize(k);
  for (int& o : order)
    o = training[o];
  return order;
}
}  // namespace

Eigen::MatrixXd selectColumns(const Eigen::MatrixXd& X, const std::vector<int>& features)
{
  if (features.empty())
    return X;
  Eigen::MatrixXd out(X.rows(), features.size());
  for (size_t j = 0; j < features.size(); ++j)
  {
    if (features[j] < 0 || features[j] >= X.cols())
      throw std::invalid_argument("feature " + std::to_string(features[j]) + " is outside 0.." +
                                  std::to_string(X.cols() - 1));
    out.col(j) = X.col(features[j]);
  }
  return out;
}

Trainer featureTrainer(const ClassifierFactory& make, const Eigen::MatrixXd& X, const std::vector<int>& y,
                       int classes, const std::vector<int>& features, bool normalise)
{
  checkTraining(X, y, classes);
  auto Xs = std::make_shared<const Eigen::MatrixXd>(selectColumns(X, features));
  return [make, Xs, y, classes, normalise](const std::vector<int>& training) -> Predictor {
    Eigen::MatrixXd train(training.size(), Xs->cols());
    std::vector<int> labels(training.size());
    for (size_t r = 0; r < training.size(); ++r)
    {
      train.row(r) = Xs->row(training[r]);
      labels[r] = y[training[r]];
    }
    auto z = std::make_shared<ZScore>();
    if (normalise)
    {
      z->fit(train);  // the training part only
      train = z->apply(train);
    }
    std::shared_ptr<Classifier> classifier = make();
    classifier->fit(train, labels, classes);
    return [Xs, z, classifier, normalise](int pattern) {
      const Eigen::RowVectorXd x = Xs->row(pattern);
      return classifier->predict(normalise ? z->apply(x) : x);
    };
  };
}

Trainer distanceTrainer(const Eigen::MatrixXd& D, const std::vector<int>& y, int classes, int k, TieRule tie_rule)
{
  if (D.rows() != D.cols() || D.rows() != static_cast<Eigen::Index>(y.size()))
    throw std::invalid_argument("a " + std::to_string(D.rows()) + " x " + std::to_string(D.cols()) +
                                " distance matrix for " + std::to_string(y.size()) + " patterns");
  if (k < 1)
    throw std::invalid_argument("k must be >= 1, got " + std::to_string(k));
  checkLabels(y, classes);
  auto shared = std::make_shared<const Eigen::MatrixXd>(D);
  return [shared, y, classes, k, tie_rule](const std::vector<int>& training) -> Predictor {
    return [shared, y, classes, k, tie_rule, training](int pattern) {
      std::vector<int> labels;
      for (int t : nearestTraining(*shared, training, pattern, k))
        labels.push_back(y[t]);
      return voteOfNeighbours(labels, classes, tie_rule);
    };
  };
}

ErrorEstimate leaveOneOut(const Trainer& train, const std::vector<int>& y, int classes)
{
  checkLabels(y, classes);
  const int n = static_cast<int>(y.size());
  ErrorEstimate out;
  out.confusion = Eigen::MatrixXi::Zero(classes, classes);
  std::vector<int> others;
  for (int held = 0; held < n; ++held)
  {
    others.clear();
    for (int i = 0; i < n; ++i)
      if (i != held)
        others.push_back(i);
    const int p = train(others)(held);
    out.predicted.push_back(p);
    ++out.confusion(y[held], p);
    out.misclassified += p != y[held];
  }
  out.tested = n;
  out.error = static_cast<double>(out.misclassified) / n;
  return out;
}

ErrorEstimate resubstitution(const Trainer& train, const std::vector<int>& y, int classes)
{
  checkLabels(y, classes);
  const std::vector<int> all = allPatterns(y.size());
  return test(train(all), y, classes, all);
}

ErrorEstimate holdout(const Trainer& train, const std::vector<int>& y, int classes, const std::vector<int>& training,
                      const std::vector<int>& testing)
{
  checkLabels(y, classes);
  if (training.empty())
    throw std::invalid_argument("holdout: no training patterns");
  return test(train(training), y, classes, testing);
}

std::pair<std::vector<int>, std::vector<int>> stratifiedSplit(const std::vector<int>& y, int classes,
                                                              double test_fraction, uint64_t seed)
{
  checkLabels(y, classes);
  if (!(test_fraction >= 0.0 && test_fraction < 1.0))
    throw std::invalid_argument("the test fraction must be within [0, 1)");
  std::mt19937_64 rng(seed);
  std::vector<int> training, testing;
  for (int c = 0; c < classes; ++c)
  {
    std::vector<int> members;
    for (size_t i = 0; i < y.size(); ++i)
      if (y[i] == c)
        members.push_back(static_cast<int>(i));
    std::shuffle(members.begin(), members.end(), rng);
    const int n_test = std::min<int>(static_cast<int>(std::lround(test_fraction * members.size())),
                                     std::max(0, static_cast<int>(members.size()) - 1));
    testing.insert(testing.end(), members.begin(), members.begin() + n_test);
    training.insert(training.end(), members.begin() + n_test, members.end());
  }
  std::sort(training.begin(), training.end());
  std::sort(testing.begin(), testing.end());
  return { training, testing };
}

std::vector<std::vector<int>> bootstrapSamples(int n, int samples, uint64_t seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> pick(0, n - 1);
  std::vector<std::vector<int>> out(static_cast<size_t>(samples), std::vector<int>(static_cast<size_t>(n)));
  for (auto& sample : out)
    for (int& i : sample)
      i = pick(rng);
  return out;
}

BootstrapEstimate bootstrap(const Trainer& train, const std::vector<int>& y, int classes,
                            const std::vector<std::vector<int>>& samples)
{
  checkLabels(y, classes);
  return pooledBootstrap(samples, y, [&](int b) { return train(samples[b]); },
                         resubstitution(train, y, classes).error);
}

namespace
{
/// Leave-one-out errors among the distinct patterns of `training` (each held out with all its copies).
int innerLeaveOneOutErrors(const Trainer& train, const std::vector<int>& y, const std::vector<int>& training)
{
  std::vector<int> distinct = training;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  int errors = 0;
  std::vector<int> rest;
  for (int held : distinct)
  {
    rest.clear();
    for (int t : training)
      if (t != held)
        rest.push_back(t);
    if (!rest.empty())
      errors += train(rest)(held) != y[held];
  }
  return errors;
}

int chooseCandidate(const std::vector<Trainer>& candidates, const std::vector<int>& y,
                    const std::vector<int>& training)
{
  int best = 0, best_errors = -1;
  for (size_t c = 0; c < candidates.size(); ++c)
  {
    const int e = innerLeaveOneOutErrors(candidates[c], y, training);
    if (best_errors < 0 || e < best_errors)
    {
      best = static_cast<int>(c);
      best_errors = e;
    }
  }
  return best;
}
}  // namespace

SelectionBootstrapEstimate bootstrapWithSelection(const std::vector<Trainer>& candidates, const std::vector<int>& y,
                                                  int classes, const std::vector<std::vector<int>>& samples)
{
  checkLabels(y, classes);
  if (candidates.empty())
    throw std::invalid_argument("bootstrap with selection: no candidates");
  SelectionBootstrapEstimate out;
  out.chosen_on_all = chooseCandidate(candidates, y, allPatterns(y.size()));
  // Every sample runs a leave-one-out per candidate to choose, then tests the one it chose.
  out.chosen_per_sample.assign(samples.size(), 0);
  out.estimate = pooledBootstrap(
      samples, y,
      [&](int b) {
        out.chosen_per_sample[b] = chooseCandidate(candidates, y, samples[b]);
        return candidates[out.chosen_per_sample[b]](samples[b]);
      },
      resubstitution(candidates[out.chosen_on_all], y, classes).error);
  return out;
}

Interval binomialInterval(double error, int n, double z)
{
  const double half = z * std::sqrt(error * (1.0 - error) / std::max(1, n));
  return Interval{ std::max(0.0, error - half), std::min(1.0, error + half), n * error * (1.0 - error) > 5.0 };
}

std::vector<SelectionStep> forwardSelection(const ClassifierFactory& make, const Eigen::MatrixXd& X,
                                            const std::vector<int>& y, int classes, int max_features,
                                            bool normalise, const Progress& progress)
{
  std::vector<SelectionStep> steps;
  std::vector<int> chosen;
  std::vector<bool> used(static_cast<size_t>(X.cols()), false);
  const int sizes = std::min<int>(max_features, static_cast<int>(X.cols()));
  for (int size = 0; size < sizes; ++size)
  {
    SelectionStep best;
    for (int f = 0; f < X.cols(); ++f)
    {
      if (used[f])
        continue;
      std::vector<int> candidate = chosen;
      candidate.push_back(f);
      const ErrorEstimate e = leaveOneOut(featureTrainer(make, X, y, classes, candidate, normalise), y, classes);
      if (best.feature < 0 || e.misclassified < best.misclassified)
        best = SelectionStep{ f, e.misclassified, e.error };
    }
    chosen.push_back(best.feature);
    used[best.feature] = true;
    steps.push_back(best);
    if (progress)
      progress(size + 1, sizes);
  }
  return steps;
}

std::vector<SelectionStep> individuallyBest(const ClassifierFactory& make, const Eigen::MatrixXd& X,
                                            const std::vector<int>& y, int classes, int max_features, bool normalise)
{
  std::vector<std::pair<int, int>> alone;  // (misclassified, feature)
  for (int f = 0; f < X.cols(); ++f)
    alone.emplace_back(leaveOneOut(featureTrainer(make, X, y, classes, { f }, normalise), y, classes).misclassified,
                       f);
  std::sort(alone.begin(), alone.end());
  std::vector<SelectionStep> steps;
  std::vector<int> chosen;
  for (int s = 0; s < std::min<int>(max_features, static_cast<int>(alone.size())); ++s)
  {
    chosen.push_back(alone[s].second);
    const ErrorEstimate e = leaveOneOut(featureTrainer(make, X, y, classes, chosen, normalise), y, classes);
    steps.push_back(SelectionStep{ alone[s].second, e.misclassified, e.error });
  }
  return steps;
}

SubsetResult exhaustiveSelection(const ClassifierFactory& make, const Eigen::MatrixXd& X, const std::vector<int>& y,
                                 int classes, int size, bool normalise, long max_subsets)
{
  const int d = static_cast<int>(X.cols());
  if (size < 1 || size > d)
    throw std::invalid_argument("exhaustive search: a subset of " + std::to_string(size) + " of " +
                                std::to_string(d) + " features");
  double count = 1.0;  // C(d, size), as a double so that it cannot overflow
  for (int i = 0; i < size; ++i)
    count = count * (d - i) / (i + 1);
  if (count > static_cast<double>(max_subsets))
    throw std::invalid_argument("exhaustive search: " + std::to_string(static_cast<long long>(count)) +
                                " subsets of " + std::to_string(size) + " of " + std::to_string(d) +
                                " features exceed the limit of " + std::to_string(max_subsets));
  std::vector<int> subset(static_cast<size_t>(size));
  std::iota(subset.begin(), subset.end(), 0);
  SubsetResult best;
  while (true)
  {
    const ErrorEstimate e = leaveOneOut(featureTrainer(make, X, y, classes, subset, normalise), y, classes);
    ++best.subsets_tried;
    if (best.features.empty() || e.misclassified < best.misclassified)
    {
      best.features = subset;
      best.misclassified = e.misclassified;
      best.error = e.error;
    }
    int i = size - 1;  // the next combination in lexicographic order
    while (i >= 0 && subset[i] == d - size + i)
      --i;
    if (i < 0)
      break;
    ++subset[i];
    for (int j = i + 1; j < size; ++j)
      subset[j] = subset[j - 1] + 1;
  }
  return best;
}

double rejectionThreshold(const Eigen::MatrixXd& D, const std::vector<int>& y, const std::vector<int>& training,
                          double quantile)
{
  if (!(quantile >= 0.0 && quantile <= 1.0))
    throw std::invalid_argument("the rejection quantile must be within 0..1");
  std::vector<double> nearest;
  for (int i : training)
  {
    double best = std::numeric_limits<double>::infinity();
    for (int j : training)
      if (j != i && y[j] == y[i])
        best = std::min(best, D(i, j));
    if (std::isfinite(best))
      nearest.push_back(best);
  }
  if (nearest.empty())
    throw std::invalid_argument("rejection threshold: no class has two training patterns");
  std::sort(nearest.begin(), nearest.end());
  const double at = quantile * (nearest.size() - 1);  // linear interpolation between order statistics
  const size_t lo = static_cast<size_t>(std::floor(at));
  const size_t hi = std::min(nearest.size() - 1, lo + 1);
  return nearest[lo] + (at - lo) * (nearest[hi] - nearest[lo]);
}

OpenSetEstimate heldOutLocales(const Eigen::MatrixXd& D, const std::vector<int>& y, int classes, double quantile,
                               double known_test_fraction, uint64_t seed, int k)
{
  const Trainer knn = distanceTrainer(D, y, classes, k);
  OpenSetEstimate out;
  int accepted_unknown = 0, rejected_known = 0, wrong_known = 0;
  for (int unknown = 0; unknown < classes; ++unknown)
  {
    const auto [training_all, testing_all] = stratifiedSplit(y, classes, known_test_fraction, seed + unknown);
    std::vector<int> training, known, held;
    for (int i : training_all)
      (y[i] == unknown ? held : training).push_back(i);
    for (int i : testing_all)
      (y[i] == unknown ? held : known).push_back(i);
    if (training.empty() || held.empty())
      continue;
    const double threshold = rejectionThreshold(D, y, training, quantile);
    out.mean_threshold += threshold / classes;
    auto nearestDistance = [&](int i) {
      double best = std::numeric_limits<double>::infinity();
      for (int t : training)
        best = std::min(best, D(i, t));
      return best;
    };
    for (int i : held)
      accepted_unknown += nearestDistance(i) <= threshold;
    const Predictor predict = knn(training);
    for (int i : known)
    {
      if (nearestDistance(i) > threshold)
        ++rejected_known;
      else
        wrong_known += predict(i) != y[i];
    }
    out.unknown_tested += static_cast<int>(held.size());
    out.known_tested += static_cast<int>(known.size());
  }
  out.false_accept = out.unknown_tested > 0 ? static_cast<double>(accepted_unknown) / out.unknown_tested : 0.0;
  out.false_reject = out.known_tested > 0 ? static_cast<double>(rejected_known) / out.known_tested : 0.0;
  out.known_error = out.known_tested > 0 ? static_cast<double>(wrong_known) / out.known_tested : 0.0;
  return out;
}

}  // namespace locale_classify
