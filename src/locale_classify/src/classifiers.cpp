#include "locale_classify/classifiers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <functional>
#include <numeric>
#include <stdexcept>
#include <string>

namespace locale_classify
{
namespace
{
void checkTraining(const Eigen::MatrixXd& X, const std::vector<int>& y, int classes)
{
  if (X.rows() != static_cast<Eigen::Index>(y.size()) || X.rows() == 0)
    throw std::invalid_argument(std::to_string(X.rows()) + " patterns but " + std::to_string(y.size()) + " labels");
  for (int label : y)
    if (label < 0 || label >= classes)
      throw std::invalid_argument("label " + std::to_string(label) + " is outside 0.." + std::to_string(classes - 1));
}
Eigen::MatrixXd select(const Eigen::MatrixXd& X, const std::vector<int>& features)
{
  if (features.empty())
    return X;
  Eigen::MatrixXd out(X.rows(), features.size());
  for (size_t j = 0; j < features.size(); ++j)
    out.col(j) = X.col(features[j]);
  return out;
}
}  // namespace

void ZScore::fit(const Eigen::MatrixXd& X)
{
  mean_ = X.colwise().mean();
  scale_ = ((X.rowwise() - mean_).array().square().colwise().sum() / std::max<Eigen::Index>(1, X.rows() - 1))
               .sqrt()
               .matrix();
  for (Eigen::Index j = 0; j < scale_.size(); ++j)
    if (!(scale_(j) > 0.0))
      scale_(j) = 1.0;
}

Eigen::MatrixXd ZScore::apply(const Eigen::MatrixXd& X) const
{
  return ((X.rowwise() - mean_).array().rowwise() / scale_.array()).matrix();
}

Eigen::RowVectorXd ZScore::apply(const Eigen::RowVectorXd& x) const
{
  return ((x - mean_).array() / scale_.array()).matrix();
}

KNearestNeighbours::KNearestNeighbours(int k) : k_(k)
{
  if (k < 1)
    throw std::invalid_argument("k must be >= 1, got " + std::to_string(k));
}

void KNearestNeighbours::fit(const Eigen::MatrixXd& X, const std::vector<int>& y, int classes)
{
  checkTraining(X, y, classes);
  X_ = X;
  y_ = y;
  classes_ = classes;
}

int KNearestNeighbours::predict(const Eigen::RowVectorXd& x) const
{
  const Eigen::Index n = X_.rows();
  std::vector<double> d(n);
  for (Eigen::Index i = 0; i < n; ++i)
    d[i] = (X_.row(i) - x).squaredNorm();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  const int k = std::min<int>(k_, static_cast<int>(n));
  std::partial_sort(order.begin(), order.begin() + k, order.end(),
                    [&](int a, int b) { return d[a] < d[b] || (d[a] == d[b] && a < b); });
  std::vector<int> votes(classes_, 0);
  for (int i = 0; i < k; ++i)
    ++votes[y_[order[i]]];
  const int most = *std::max_element(votes.begin(), votes.end());
  for (int i = 0; i < k; ++i)  // the nearest neighbour whose class is among the tied ones
    if (votes[y_[order[i]]] == most)
      return y_[order[i]];
  return y_[order[0]];
}

MinimumMahalanobis::MinimumMahalanobis(Covariance covariance, double shrinkage)
  : covariance_(covariance), shrinkage_(shrinkage)
{
  if (!(shrinkage >= 0.0 && shrinkage <= 1.0))
    throw std::invalid_argument("shrinkage must be within 0..1");
}

void MinimumMahalanobis::fit(const Eigen::MatrixXd& X, const std::vector<int>& y, int classes)
{
  checkTraining(X, y, classes);
  present_.assign(classes, false);
  log_determinants_.assign(classes, 0.0);
  const Eigen::Index d = X.cols();
  means_.assign(classes, Eigen::RowVectorXd::Zero(d));
  inverses_.assign(classes, Eigen::MatrixXd::Identity(d, d));
  for (int c = 0; c < classes; ++c)
  {
    std::vector<Eigen::Index> rows;
    for (size_t i = 0; i < y.size(); ++i)
      if (y[i] == c)
        rows.push_back(static_cast<Eigen::Index>(i));
    if (rows.empty())
      continue;  // absent: never predicted
    present_[c] = true;
    Eigen::MatrixXd Xc(rows.size(), d);
    for (size_t r = 0; r < rows.size(); ++r)
      Xc.row(r) = X.row(rows[r]);
    means_[c] = Xc.colwise().mean();
    const Eigen::MatrixXd centred = Xc.rowwise() - means_[c];
    Eigen::MatrixXd S = centred.transpose() * centred / std::max<double>(1.0, static_cast<double>(rows.size()) - 1.0);
    const double floor = 1e-9 * std::max(1.0, S.diagonal().maxCoeff());  // a constant feature stays invertible
    switch (covariance_)
    {
      case Covariance::kDiagonal:
        S = Eigen::MatrixXd(S.diagonal().array().max(floor).matrix().asDiagonal());
        break;
      case Covariance::kFull:
        S += floor * Eigen::MatrixXd::Identity(d, d);
        break;
      case Covariance::kShrinkage:
        S = (1.0 - shrinkage_) * S + shrinkage_ * (S.trace() / d) * Eigen::MatrixXd::Identity(d, d);
        S += floor * Eigen::MatrixXd::Identity(d, d);
        break;
    }
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(S);
    inverses_[c] = ldlt.solve(Eigen::MatrixXd::Identity(d, d));
    log_determinants_[c] = ldlt.vectorD().array().log().sum();
  }
}

double MinimumMahalanobis::distance(const Eigen::RowVectorXd& x, int c) const
{
  const Eigen::RowVectorXd e = x - means_.at(c);
  return e * inverses_[c] * e.transpose();
}

int MinimumMahalanobis::predict(const Eigen::RowVectorXd& x) const
{
  int best = -1;
  double best_distance = 0.0;
  for (int c = 0; c < static_cast<int>(means_.size()); ++c)
    if (present_[c])
    {
      const double d = distance(x, c);
      if (best < 0 || d < best_distance)
      {
        best = c;
        best_distance = d;
      }
    }
  return best;
}

ErrorEstimate leaveOneOut(const std::function<std::unique_ptr<Classifier>()>& make, const Eigen::MatrixXd& X,
                          const std::vector<int>& y, int classes, const std::vector<int>& features, bool normalise)
{
  checkTraining(X, y, classes);
  const Eigen::MatrixXd Xs = select(X, features);
  const Eigen::Index n = Xs.rows();
  ErrorEstimate out;
  out.confusion = Eigen::MatrixXi::Zero(classes, classes);
  for (Eigen::Index held = 0; held < n; ++held)
  {
    Eigen::MatrixXd train(n - 1, Xs.cols());
    std::vector<int> labels;
    for (Eigen::Index i = 0, r = 0; i < n; ++i)
      if (i != held)
      {
        train.row(r++) = Xs.row(i);
        labels.push_back(y[i]);
      }
    Eigen::RowVectorXd test = Xs.row(held);
    if (normalise)
    {
      ZScore z;
      z.fit(train);  // the training part only
      train = z.apply(train);
      test = z.apply(test);
    }
    auto classifier = make();
    classifier->fit(train, labels, classes);
    const int predicted = classifier->predict(test);
    ++out.confusion(y[held], predicted);
    out.misclassified += predicted != y[held];
  }
  out.error = static_cast<double>(out.misclassified) / n;
  return out;
}

std::vector<SelectionStep> forwardSelection(const std::function<std::unique_ptr<Classifier>()>& make,
                                            const Eigen::MatrixXd& X, const std::vector<int>& y, int classes,
                                            int max_features, bool normalise)
{
  std::vector<SelectionStep> steps;
  std::vector<int> chosen;
  std::vector<bool> used(static_cast<size_t>(X.cols()), false);
  for (int size = 0; size < std::min<int>(max_features, static_cast<int>(X.cols())); ++size)
  {
    SelectionStep best;
    for (int f = 0; f < X.cols(); ++f)
    {
      if (used[f])
        continue;
      std::vector<int> candidate = chosen;
      candidate.push_back(f);
      const ErrorEstimate e = leaveOneOut(make, X, y, classes, candidate, normalise);
      if (best.feature < 0 || e.misclassified < best.misclassified)
        best = SelectionStep{ f, e.misclassified, e.error };
    }
    chosen.push_back(best.feature);
    used[best.feature] = true;
    steps.push_back(best);
  }
  return steps;
}


ErrorEstimate resubstitution(const std::function<std::unique_ptr<Classifier>()>& make, const Eigen::MatrixXd& X,
                             const std::vector<int>& y, int classes, const std::vector<int>& features, bool normalise)
{
  checkTraining(X, y, classes);
  Eigen::MatrixXd Xs = select(X, features);
  if (normalise)
  {
    ZScore z;
    z.fit(Xs);
    Xs = z.apply(Xs);
  }
  auto classifier = make();
  classifier->fit(Xs, y, classes);
  ErrorEstimate out;
  out.confusion = Eigen::MatrixXi::Zero(classes, classes);
  for (Eigen::Index i = 0; i < Xs.rows(); ++i)
  {
    const int predicted = classifier->predict(Xs.row(i));
    ++out.confusion(y[i], predicted);
    out.misclassified += predicted != y[i];
  }
  out.error = static_cast<double>(out.misclassified) / Xs.rows();
  return out;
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

BootstrapEstimate bootstrap(const std::function<std::unique_ptr<Classifier>()>& make, const Eigen::MatrixXd& X,
                            const std::vector<int>& y, int classes, const std::vector<std::vector<int>>& samples,
                            const std::vector<int>& features, bool normalise)
{
  checkTraining(X, y, classes);
  const Eigen::MatrixXd Xs = select(X, features);
  const int n = static_cast<int>(Xs.rows());
  long wrong = 0, left_out = 0;
  for (const auto& sample : samples)
  {
    std::vector<bool> in(static_cast<size_t>(n), false);
    Eigen::MatrixXd train(sample.size(), Xs.cols());
    std::vector<int> labels;
    for (size_t r = 0; r < sample.size(); ++r)
    {
      in[sample[r]] = true;
      train.row(r) = Xs.row(sample[r]);
      labels.push_back(y[sample[r]]);
    }
    ZScore z;
    if (normalise)
    {
      z.fit(train);  // the bootstrap sample only
      train = z.apply(train);
    }
    auto classifier = make();
    classifier->fit(train, labels, classes);
    for (int i = 0; i < n; ++i)
      if (!in[i])
      {
        const Eigen::RowVectorXd x = normalise ? z.apply(Eigen::RowVectorXd(Xs.row(i))) : Eigen::RowVectorXd(Xs.row(i));
        wrong += classifier->predict(x) != y[i];
        ++left_out;
      }
  }
  BootstrapEstimate out;
  out.e0 = left_out > 0 ? static_cast<double>(wrong) / left_out : 0.0;
  out.apparent = resubstitution(make, X, y, classes, features, normalise).error;
  out.e632 = 0.368 * out.apparent + 0.632 * out.e0;
  return out;
}

Interval binomialInterval(double error, int n, double z)
{
  const double half = z * std::sqrt(error * (1.0 - error) / std::max(1, n));
  return Interval{ std::max(0.0, error - half), std::min(1.0, error + half), n * error * (1.0 - error) > 5.0 };
}

GaussianBayes::GaussianBayes(std::vector<double> priors, Covariance covariance, double shrinkage)
  : model_(covariance, shrinkage)
{
  if (!priors.empty())
    setPriors(std::move(priors));
}

void GaussianBayes::setPriors(std::vector<double> priors)
{
  double total = 0.0;
  for (double p : priors)
  {
    if (!(p >= 0.0) || !std::isfinite(p))
      throw std::invalid_argument("class priors must be finite and >= 0");
    total += p;
  }
  if (!(total > 0.0))
    throw std::invalid_argument("class priors must not all be 0");
  for (double& p : priors)
    p /= total;
  priors_ = std::move(priors);
}

void GaussianBayes::fit(const Eigen::MatrixXd& X, const std::vector<int>& y, int classes)
{
  if (!priors_.empty() && static_cast<int>(priors_.size()) != classes)
    throw std::invalid_argument(std::to_string(priors_.size()) + " priors for " + std::to_string(classes) + " classes");
  model_.fit(X, y, classes);
}

std::vector<double> GaussianBayes::posteriors(const Eigen::RowVectorXd& x) const
{
  const int classes = model_.classes();
  if (!priors_.empty() && static_cast<int>(priors_.size()) != classes)
    throw std::invalid_argument(std::to_string(priors_.size()) + " priors for " + std::to_string(classes) + " classes");
  std::vector<double> g(classes, -std::numeric_limits<double>::infinity());
  double top = -std::numeric_limits<double>::infinity();
  for (int c = 0; c < classes; ++c)
  {
    const double prior = priors_.empty() ? 1.0 / classes : priors_[c];
    if (!model_.present(c) || prior <= 0.0)
      continue;
    g[c] = std::log(prior) - 0.5 * model_.logDeterminant(c) - 0.5 * model_.distance(x, c);
    top = std::max(top, g[c]);
  }
  std::vector<double> p(classes, 0.0);
  double sum = 0.0;
  for (int c = 0; c < classes; ++c)
    if (std::isfinite(g[c]))
      sum += p[c] = std::exp(g[c] - top);  // log-sum-exp: no underflow far from every class
  for (double& v : p)
    v /= sum;
  return p;
}

int GaussianBayes::predict(const Eigen::RowVectorXd& x) const
{
  const auto p = posteriors(x);
  return static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
}

}  // namespace locale_classify
