#include "locale_classify/classifiers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

namespace locale_classify
{
void checkTraining(const Eigen::MatrixXd& X, const std::vector<int>& y, int classes)
{
  if (X.rows() != static_cast<Eigen::Index>(y.size()) || X.rows() == 0)
    throw std::invalid_argument(std::to_string(X.rows()) + " patterns but " + std::to_string(y.size()) + " labels");
  checkLabelRange(y, classes);
}

void checkLabelRange(const std::vector<int>& y, int classes)
{
  for (int label : y)
    if (label < 0 || label >= classes)
      throw std::invalid_argument("label " + std::to_string(label) + " is outside 0.." + std::to_string(classes - 1));
}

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

int voteOfNeighbours(const std::vector<int>& labels_nearest_first, int classes, TieRule tie_rule)
{
  std::vector<int> votes(static_cast<size_t>(classes), 0);
  for (int label : labels_nearest_first)
    ++votes.at(static_cast<size_t>(label));
  const int most = *std::max_element(votes.begin(), votes.end());
  if (tie_rule == TieRule::kLowestClass)
    return static_cast<int>(std::find(votes.begin(), votes.end(), most) - votes.begin());
  for (int label : labels_nearest_first)  // the nearest neighbour whose class is among the tied ones
    if (votes[label] == most)
      return label;
  return labels_nearest_first.front();
}

KNearestNeighbours::KNearestNeighbours(int k, TieRule tie_rule) : k_(k), tie_rule_(tie_rule)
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
  std::vector<int> labels(static_cast<size_t>(k));
  for (int i = 0; i < k; ++i)
    labels[i] = y_[order[i]];
  return voteOfNeighbours(labels, classes_, tie_rule_);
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
  lower_factors_.assign(classes, Eigen::MatrixXd());
  low_rank_bases_.assign(classes, Eigen::MatrixXd());
  ridges_.assign(classes, 0.0);
  inverse_diagonals_.assign(classes, Eigen::RowVectorXd::Ones(d));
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
    const double dof = std::max<double>(1.0, static_cast<double>(rows.size()) - 1.0);
    if (covariance_ == Covariance::kDiagonal)
    {  // the variances alone; inverse and determinant of a diagonal are elementwise
      Eigen::RowVectorXd variance = centred.array().square().colwise().sum() / dof;
      const double floor = 1e-9 * std::max(1.0, variance.maxCoeff());  // a constant feature stays invertible
      variance = variance.array().max(floor);
      inverse_diagonals_[c] = variance.cwiseInverse();
      log_determinants_[c] = variance.array().log().sum();
      continue;
    }
    if (covariance_ == Covariance::kShrinkage && centred.rows() < d)
    {
      // Sigma = r I + U U' (r the shrinkage target plus the floor, U = sqrt((1 - a) / dof) centred'): with
      // fewer patterns than features (a locale's ten map sets), Woodbury's identity keeps the work to
      // patterns x patterns matrices, M = r I + U' U. The same Sigma as the dense path below, exactly.
      const Eigen::RowVectorXd variance = centred.array().square().colwise().sum() / dof;
      const double floor = 1e-9 * std::max(1.0, variance.maxCoeff());
      const double ridge = shrinkage_ * variance.sum() / d + floor;
      low_rank_bases_[c] = std::sqrt((1.0 - shrinkage_) / dof) * centred;
      Eigen::MatrixXd M = low_rank_bases_[c] * low_rank_bases_[c].transpose();
      M.diagonal().array() += ridge;
      const Eigen::LLT<Eigen::MatrixXd> llt(M);
      if (llt.info() != Eigen::Success)
        throw std::runtime_error("Mahalanobis: class " + std::to_string(c) + "'s covariance is not positive definite");
      lower_factors_[c] = llt.matrixL();
      ridges_[c] = ridge;
      log_determinants_[c] = static_cast<double>(d - centred.rows()) * std::log(ridge) +
                             2.0 * lower_factors_[c].diagonal().array().log().sum();
      continue;
    }
    Eigen::MatrixXd S = centred.transpose() * centred / dof;
    const double floor = 1e-9 * std::max(1.0, S.diagonal().maxCoeff());
    if (covariance_ == Covariance::kShrinkage)
      S = (1.0 - shrinkage_) * S + shrinkage_ * (S.trace() / d) * Eigen::MatrixXd::Identity(d, d);
    S += floor * Eigen::MatrixXd::Identity(d, d);  // full: a class with few patterns stays invertible
    // The factor, not the inverse: a distance is then one triangular solve, and a fit (leave-one-out
    // makes one per pattern) costs a seventh of factorising and inverting.
    const Eigen::LLT<Eigen::MatrixXd> llt(S);
    if (llt.info() != Eigen::Success)
      throw std::runtime_error("Mahalanobis: class " + std::to_string(c) + "'s covariance is not positive definite");
    lower_factors_[c] = llt.matrixL();
    log_determinants_[c] = 2.0 * lower_factors_[c].diagonal().array().log().sum();
  }
}

double MinimumMahalanobis::distance(const Eigen::RowVectorXd& x, int c) const
{
  const Eigen::RowVectorXd e = x - means_.at(c);
  if (covariance_ == Covariance::kDiagonal)
    return (e.array().square() * inverse_diagonals_[c].array()).sum();
  if (ridges_[c] > 0.0)  // e' Sigma^-1 e = (e'e - |L_M^-1 U' e|^2) / r
    return (e.squaredNorm() -
            lower_factors_[c].triangularView<Eigen::Lower>().solve(low_rank_bases_[c] * e.transpose()).squaredNorm()) /
           ridges_[c];
  return lower_factors_[c].triangularView<Eigen::Lower>().solve(e.transpose()).squaredNorm();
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

std::function<std::unique_ptr<Classifier>()> classifierFactory(const std::string& spec)
{
  std::vector<std::string> parts;
  std::stringstream in(spec);
  for (std::string part; std::getline(in, part, ':');)
    parts.push_back(part);
  const auto bad = [&spec](const std::string& why) {
    return std::invalid_argument("classifier '" + spec + "': " + why +
                                 " (knn:K[:lowest], mmd:diagonal|full|shrinkage[:A], bayes:...)");
  };
  if (parts.empty())
    throw bad("empty");
  if (parts[0] == "knn")
  {
    if (parts.size() < 2 || parts.size() > 3 || (parts.size() == 3 && parts[2] != "lowest"))
      throw bad("k-NN needs a k and optionally 'lowest'");
    int k = 0;
    try
    {
      k = std::stoi(parts[1]);
    }
    catch (const std::exception&)
    {
      throw bad("k is not a number");
    }
    if (k < 1)
      throw bad("k must be >= 1");
    const TieRule rule = parts.size() == 3 ? TieRule::kLowestClass : TieRule::kNearest;
    return [k, rule] { return std::make_unique<KNearestNeighbours>(k, rule); };
  }
  if (parts[0] != "mmd" && parts[0] != "bayes")
    throw bad("unknown classifier");
  const std::string kind = parts.size() > 1 ? parts[1] : "diagonal";
  Covariance covariance;
  if (kind == "diagonal")
    covariance = Covariance::kDiagonal;
  else if (kind == "full")
    covariance = Covariance::kFull;
  else if (kind == "shrinkage")
    covariance = Covariance::kShrinkage;
  else
    throw bad("unknown covariance '" + kind + "'");
  double shrinkage = 0.2;
  if (parts.size() > 2)
  {
    try
    {
      shrinkage = std::stod(parts[2]);
    }
    catch (const std::exception&)
    {
      throw bad("the shrinkage is not a number");
    }
    if (!(shrinkage >= 0.0 && shrinkage <= 1.0))
      throw bad("the shrinkage must be within 0..1");
  }
  if (parts.size() > 3)
    throw bad("too many fields");
  if (parts[0] == "mmd")
    return [covariance, shrinkage] { return std::make_unique<MinimumMahalanobis>(covariance, shrinkage); };
  return [covariance, shrinkage] { return std::make_unique<GaussianBayes>(std::vector<double>{}, covariance, shrinkage); };
}

}  // namespace locale_classify
