/**
 * @file classifiers.h
 * @brief Locale classifiers of the thesis's chapter 5 and their leave-one-out error (ROS-free).
 *
 * Patterns are the rows of an Eigen matrix; labels are class indices 0..classes-1.
 */
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace locale_classify
{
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

/**
 * @brief k nearest neighbours (Euclidean). The class with most of the k votes wins; on a tie between
 * classes, the tied class of the nearest neighbour. Equal distances keep the training order.
 */
class KNearestNeighbours : public Classifier
{
public:
  explicit KNearestNeighbours(int k = 3);
  void fit(const Eigen::MatrixXd& X, const std::vector<int>& y, int classes) override;
  int predict(const Eigen::RowVectorXd& x) const override;

private:
  int k_;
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
  std::vector<Eigen::MatrixXd> inverses_;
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

/// A leave-one-out estimate: each pattern classified by a classifier fitted on all the others.
struct ErrorEstimate
{
  double error = 0.0;
  int misclassified = 0;
  Eigen::MatrixXi confusion;  ///< rows: true class, columns: predicted class
};

/**
 * @brief Leave-one-out error of a classifier on the columns `features` of X (all if empty); with
 * `normalise`, the z-score is fitted on the training part of each split only.
 */
ErrorEstimate leaveOneOut(const std::function<std::unique_ptr<Classifier>()>& make, const Eigen::MatrixXd& X,
                          const std::vector<int>& y, int classes, const std::vector<int>& features = {},
                          bool normalise = true);

/// The apparent (resubstitution) error: trained and tested on all patterns.
ErrorEstimate resubstitution(const std::function<std::unique_ptr<Classifier>()>& make, const Eigen::MatrixXd& X,
                             const std::vector<int>& y, int classes, const std::vector<int>& features = {},
                             bool normalise = true);

/// B bootstrap samples of n pattern indices, drawn with replacement; the same for a seed.
std::vector<std::vector<int>> bootstrapSamples(int n, int samples, uint64_t seed);

struct BootstrapEstimate
{
  double e0 = 0.0;        ///< errors on the patterns left out of each sample, over all samples (section 5.2)
  double apparent = 0.0;  ///< resubstitution error
  double e632 = 0.0;      ///< 0.368 apparent + 0.632 E0 (Efron)
};

/// E0 and E632 over the given bootstrap samples (bootstrapSamples(n, 200, seed) by default).
BootstrapEstimate bootstrap(const std::function<std::unique_ptr<Classifier>()>& make, const Eigen::MatrixXd& X,
                            const std::vector<int>& y, int classes, const std::vector<std::vector<int>>& samples,
                            const std::vector<int>& features = {}, bool normalise = true);

/// The thesis's binomial interval for an error rate from n test patterns: the normal approximation.
struct Interval
{
  double low = 0.0, high = 0.0;
  bool approximation_valid = false;  ///< n e (1 - e) > 5, as the De Moivre-Laplace theorem needs
};
Interval binomialInterval(double error, int n, double z = 1.96);

/// One step of a forward selection: the feature added, and the leave-one-out result with it.
struct SelectionStep
{
  int feature = -1;
  int misclassified = 0;  ///< tau of Tables 5.1 and 5.4
  double error = 0.0;
};

/**
 * @brief Sequential forward selection (Whitney): starting empty, add each time the feature whose
 * addition gives the lowest leave-one-out error (ties: the lowest feature index), up to `max_features`.
 */
std::vector<SelectionStep> forwardSelection(const std::function<std::unique_ptr<Classifier>()>& make,
                                            const Eigen::MatrixXd& X, const std::vector<int>& y, int classes,
                                            int max_features, bool normalise = true);

}  // namespace locale_classify
