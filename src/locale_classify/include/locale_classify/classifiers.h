/**
 * @file classifiers.h
 * @brief Locale classifiers of the thesis's chapter 5 (ROS-free); their error estimates: evaluation.h.
 *
 * Patterns are the rows of an Eigen matrix; labels are class indices 0..classes-1.
 */
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace locale_classify
{
/// @throws std::invalid_argument naming the first label outside 0..classes-1.
void checkLabelRange(const std::vector<int>& y, int classes);
/// @throws std::invalid_argument unless X has one row per label, at least one, and labels are 0..classes-1.
void checkTraining(const Eigen::MatrixXd& X, const std::vector<int>& y, int classes);

/// z-score normalisation, fitted on training patterns only and applied to any.
class ZScore
{
public:
  void fit(const Eigen::MatrixXd& X);
  Eigen::MatrixXd apply(const Eigen::MatrixXd& X) const;
  Eigen::RowVectorXd apply(const Eigen::RowVectorXd& x) const;

private:
  Eigen::RowVectorXd mean_, scale_;  // a feature constant in training keeps scale 1
};

class Classifier
{
public:
  virtual ~Classifier() = default;
  /// @throws std::invalid_argument for mismatched sizes or a class without patterns.
  virtual void fit(const Eigen::MatrixXd& X, const std::vector<int>& y, int classes) = 0;
  virtual int predict(const Eigen::RowVectorXd& x) const = 0;
};

/// What k-NN does when two or more classes have the most votes.
enum class TieRule
{
  kNearest,      ///< the tied class of the nearest neighbour (ours, the default)
  kLowestClass,  ///< the lowest class index among the tied (scikit-learn's KNeighborsClassifier)
};

/// The k-NN vote over neighbours' labels sorted nearest first (at most k of them).
int voteOfNeighbours(const std::vector<int>& labels_nearest_first, int classes, TieRule tie_rule);

/**
 * @brief k nearest neighbours (Euclidean). The class with most of the k votes wins; on a tie between
 * classes, the tie rule decides (by default the tied class of the nearest neighbour). Equal distances
 * keep the training order.
 */
class KNearestNeighbours : public Classifier
{
public:
  explicit KNearestNeighbours(int k = 3, TieRule tie_rule = TieRule::kNearest);
  void fit(const Eigen::MatrixXd& X, const std::vector<int>& y, int classes) override;
  int predict(const Eigen::RowVectorXd& x) const override;

private:
  int k_;
  TieRule tie_rule_;
  Eigen::MatrixXd X_;
  std::vector<int> y_;
  int classes_ = 0;
};

enum class Covariance
{
  kDiagonal,   ///< per class, the thesis's section 5.1.2
  kFull,       ///< per class, with a tiny ridge so a class with few patterns stays invertible
  kShrinkage,  ///< per class, (1 - a) S + a (trace(S) / d) I
};

/// Minimum Mahalanobis distance to the class means, each class with its own covariance. A class without
/// training patterns (a bootstrap sample may miss one) is never predicted.
class MinimumMahalanobis : public Classifier
{
public:
  explicit MinimumMahalanobis(Covariance covariance = Covariance::kDiagonal, double shrinkage = 0.2);
  void fit(const Eigen::MatrixXd& X, const std::vector<int>& y, int classes) override;
  int predict(const Eigen::RowVectorXd& x) const override;
  /// The squared Mahalanobis distance of x to class c's mean.
  double distance(const Eigen::RowVectorXd& x, int c) const;
  /// ln |Sigma_c| of class c's (regularised) covariance.
  double logDeterminant(int c) const { return log_determinants_.at(c); }
  bool present(int c) const { return present_.at(c); }
  int classes() const { return static_cast<int>(present_.size()); }

private:
  Covariance covariance_;
  double shrinkage_;
  std::vector<Eigen::RowVectorXd> means_;
  std::vector<Eigen::MatrixXd> lower_factors_;        // full and shrinkage: L of Sigma = L L' (Cholesky),
                                                      // or of the small matrix M of a low-rank class
  std::vector<Eigen::MatrixXd> low_rank_bases_;       // shrinkage, fewer patterns than features: B, U = B'
  std::vector<double> ridges_;                        // ... and the ridge r of Sigma = r I + U U' (0: dense)
  std::vector<Eigen::RowVectorXd> inverse_diagonals_;  // diagonal
  std::vector<bool> present_;
  std::vector<double> log_determinants_;
};

/**
 * @brief The Gaussian Bayes classifier of equation 5.2: g_c(x) = ln P(c) - 1/2 ln |Sigma_c|
 * - 1/2 (x - mu_c)' Sigma_c^-1 (x - mu_c), class priors as an input, posteriors as an output.
 */
class GaussianBayes : public Classifier
{
public:
  /// Empty priors: uniform. @throws std::invalid_argument for a negative prior or all zero.
  explicit GaussianBayes(std::vector<double> priors = {}, Covariance covariance = Covariance::kDiagonal,
                         double shrinkage = 0.2);
  void fit(const Eigen::MatrixXd& X, const std::vector<int>& y, int classes) override;
  /// New priors for the same fitted model (the topological graph changes them as the robot moves).
  void setPriors(std::vector<double> priors);
  /// P(c | x) for every class (0 for a class without training patterns or a zero prior); they sum to 1.
  std::vector<double> posteriors(const Eigen::RowVectorXd& x) const;
  int predict(const Eigen::RowVectorXd& x) const override;

private:
  std::vector<double> priors_;
  MinimumMahalanobis model_;
};

/**
 * @brief A classifier from a short spec, so that tools and the Python binding name them one way:
 * `knn:K[:lowest]` (k-NN, optionally scikit-learn's tie rule), `mmd:diagonal|full|shrinkage[:A]` and
 * `bayes:diagonal|full|shrinkage[:A]` (uniform priors), A the shrinkage (default 0.2).
 * @throws std::invalid_argument naming the spec when it is not one of these.
 */
std::function<std::unique_ptr<Classifier>()> classifierFactory(const std::string& spec);

}  // namespace locale_classify
