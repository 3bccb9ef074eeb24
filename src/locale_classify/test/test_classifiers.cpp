#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "locale_classify/evaluation.h"

using namespace locale_classify;

namespace
{
Eigen::MatrixXd rows(std::initializer_list<std::initializer_list<double>> r)
{
  Eigen::MatrixXd X(r.size(), r.begin()->size());
  int i = 0;
  for (const auto& row : r)
  {
    int j = 0;
    for (double v : row)
      X(i, j++) = v;
    ++i;
  }
  return X;
}
}  // namespace

TEST(ZScore, FittedOnTrainingAndConstantFeaturesKeepScale)
{
  ZScore z;
  z.fit(rows({ { 1, 5 }, { 3, 5 } }));
  const Eigen::RowVectorXd x = z.apply(Eigen::RowVectorXd(Eigen::Vector2d(2, 7)));
  EXPECT_DOUBLE_EQ(x(0), 0.0);  // mean 2, sample std sqrt(2)
  EXPECT_DOUBLE_EQ(x(1), 2.0) << "a constant training feature keeps scale 1";
  EXPECT_DOUBLE_EQ(z.apply(Eigen::RowVectorXd(Eigen::Vector2d(4, 5)))(0), 2.0 / std::sqrt(2.0));
}

TEST(KNearestNeighbours, MajorityAndTheTieRule)
{
  // Class 0 at x = 0 and 1, class 1 at 10, 11, class 2 at 5.
  const Eigen::MatrixXd X = rows({ { 0 }, { 1 }, { 10 }, { 11 }, { 5 } });
  const std::vector<int> y{ 0, 0, 1, 1, 2 };
  KNearestNeighbours three(3);
  three.fit(X, y, 3);
  EXPECT_EQ(three.predict(Eigen::RowVectorXd::Constant(1, 2.0)), 0) << "0, 1 (class 0) and 5: majority 0";
  // At 7: neighbours 5 (class 2), 10 (class 1), 11 (class 1): majority 1.
  EXPECT_EQ(three.predict(Eigen::RowVectorXd::Constant(1, 7.0)), 1);
  // k = 2 at 4: 5 (class 2) and 1 (class 0) tie 1-1: the nearest, class 2.
  KNearestNeighbours two(2);
  two.fit(X, y, 3);
  EXPECT_EQ(two.predict(Eigen::RowVectorXd::Constant(1, 4.0)), 2);
  // k = 3 at 3.2: 5 (2), 1 (0), 0 (0)... a 2-1 majority for class 0 despite class 2 being nearest.
  EXPECT_EQ(three.predict(Eigen::RowVectorXd::Constant(1, 3.2)), 0);
  EXPECT_THROW(KNearestNeighbours(0), std::invalid_argument);
}

TEST(MinimumMahalanobis, DiagonalDistanceByHand)
{
  // Class 0: (0,0) (2,0) (0,2) (2,2): mean (1,1), variances 4/3 each. Class 1 far away.
  const Eigen::MatrixXd X = rows({ { 0, 0 }, { 2, 0 }, { 0, 2 }, { 2, 2 }, { 10, 10 }, { 12, 10 }, { 10, 12 } });
  const std::vector<int> y{ 0, 0, 0, 0, 1, 1, 1 };
  MinimumMahalanobis mmd;
  mmd.fit(X, y, 2);
  const Eigen::RowVectorXd x = Eigen::RowVectorXd(Eigen::Vector2d(1, 3));
  EXPECT_NEAR(mmd.distance(x, 0), 4.0 / (4.0 / 3.0), 1e-9) << "(3 - 1)^2 / (4/3)";
  EXPECT_EQ(mmd.predict(x), 0);
  EXPECT_EQ(mmd.predict(Eigen::RowVectorXd(Eigen::Vector2d(11, 11))), 1);
}

TEST(MinimumMahalanobis, FullCovarianceFollowsACorrelation)
{
  // Class 0 lies along the diagonal; class 1 is a round cloud whose mean is nearer the test point.
  const Eigen::MatrixXd X = rows({ { 0, 0 }, { 1, 1.1 }, { 2, 1.9 }, { 3, 3.05 }, { 4, 4 }, { 2.5, 1 }, { 3.5, 1 },
                                   { 3, 0.5 }, { 3, 1.5 } });
  const std::vector<int> y{ 0, 0, 0, 0, 0, 1, 1, 1, 1 };
  const Eigen::RowVectorXd x = Eigen::RowVectorXd(Eigen::Vector2d(2.6, 2.6));
  MinimumMahalanobis full(Covariance::kFull), shrunk(Covariance::kShrinkage, 0.1);
  full.fit(X, y, 2);
  shrunk.fit(X, y, 2);
  EXPECT_EQ(full.predict(x), 0) << "on class 0's line";
  EXPECT_EQ(shrunk.predict(x), 0);
  EXPECT_LT(full.distance(x, 0), full.distance(x, 1));
}

TEST(MinimumMahalanobis, ShrinkageWithFewerPatternsThanFeaturesEqualsTheDenseCovariance)
{
  // Two classes of 4 and 12 patterns in 8 features: the first takes the low-rank (Woodbury) path, the
  // second the dense one; both must be the regularised covariance written out by hand.
  const double a = 0.3;
  const int d = 8;
  Eigen::MatrixXd X = Eigen::MatrixXd::Random(16, d);
  X.col(2) *= 5.0;  // features of unequal scale
  std::vector<int> y(16, 1);
  std::fill(y.begin(), y.begin() + 4, 0);
  MinimumMahalanobis model(Covariance::kShrinkage, a);
  model.fit(X, y, 2);
  const Eigen::MatrixXd queries = Eigen::MatrixXd::Random(5, d) * 2.0;
  for (int c = 0; c < 2; ++c)
  {
    const Eigen::MatrixXd Xc = c == 0 ? Eigen::MatrixXd(X.topRows(4)) : Eigen::MatrixXd(X.bottomRows(12));
    const Eigen::RowVectorXd mean = Xc.colwise().mean();
    const Eigen::MatrixXd centred = Xc.rowwise() - mean;
    Eigen::MatrixXd S = centred.transpose() * centred / (Xc.rows() - 1.0);
    const double floor = 1e-9 * std::max(1.0, S.diagonal().maxCoeff());
    S = (1.0 - a) * S + a * (S.trace() / d) * Eigen::MatrixXd::Identity(d, d);
    S += floor * Eigen::MatrixXd::Identity(d, d);
    EXPECT_NEAR(model.logDeterminant(c), std::log(S.determinant()), 1e-9) << "class " << c;
    for (int q = 0; q < queries.rows(); ++q)
    {
      const Eigen::RowVectorXd e = queries.row(q) - mean;
      const double expected = e * S.inverse() * e.transpose();
      EXPECT_NEAR(model.distance(queries.row(q), c), expected, 1e-9 * expected) << "class " << c << ", query " << q;
    }
  }
}

TEST(LeaveOneOut, ErrorConfusionAndNormalisationInsideTheSplit)
{
  // Two classes separated only in feature 0; feature 1 is large noise. kNN needs the z-score.
  const Eigen::MatrixXd X = rows({ { 0.0, 900 }, { 0.1, -700 }, { 0.2, 300 }, { 1.0, -200 }, { 1.1, 800 },
                                   { 1.2, -900 } });
  const std::vector<int> y{ 0, 0, 0, 1, 1, 1 };
  auto knn = [] { return std::make_unique<KNearestNeighbours>(1); };
  const ErrorEstimate only_feature0 = leaveOneOut(featureTrainer(knn, X, y, 2, { 0 }), y, 2);
  EXPECT_EQ(only_feature0.misclassified, 0);
  EXPECT_EQ(only_feature0.confusion(0, 0), 3);
  EXPECT_EQ(only_feature0.confusion(1, 1), 3);
  const ErrorEstimate raw = leaveOneOut(featureTrainer(knn, X, y, 2, {}, false), y, 2);
  EXPECT_GT(raw.misclassified, 0) << "unnormalised, the noise feature dominates";
  EXPECT_DOUBLE_EQ(raw.error, raw.misclassified / 6.0);
  EXPECT_EQ(raw.confusion.sum(), 6);
  auto mmd = [] { return std::make_unique<MinimumMahalanobis>(); };
  EXPECT_EQ(leaveOneOut(featureTrainer(mmd, X, y, 2), y, 2).misclassified, 0) << "per-class variances discount the noise feature";
}

TEST(ForwardSelection, PicksTheInformativeFeatureFirst)
{
  // Feature 1 separates the classes; 0 and 2 are noise.
  const Eigen::MatrixXd X = rows({ { 3, 0.0, 7 }, { -1, 0.1, 2 }, { 4, 0.2, -5 }, { 0, 1.0, 6 }, { 2, 1.1, -3 },
                                   { -2, 1.2, 1 } });
  const std::vector<int> y{ 0, 0, 0, 1, 1, 1 };
  const auto steps = forwardSelection([] { return std::make_unique<KNearestNeighbours>(1); }, X, y, 2, 2);
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].feature, 1);
  EXPECT_EQ(steps[0].misclassified, 0);
  EXPECT_NE(steps[1].feature, 1);
  EXPECT_DOUBLE_EQ(steps[1].error, steps[1].misclassified / 6.0);
}

TEST(ErrorEstimates, ResubstitutionBootstrapAndTheBinomialInterval)
{
  // Two overlapping classes in one feature: some errors, so the estimates differ.
  const Eigen::MatrixXd X = rows({ { 0.0 }, { 0.4 }, { 0.8 }, { 1.2 }, { 0.9 }, { 1.3 }, { 1.7 }, { 2.1 } });
  const std::vector<int> y{ 0, 0, 0, 0, 1, 1, 1, 1 };
  auto knn = [] { return std::make_unique<KNearestNeighbours>(1); };
  EXPECT_EQ(resubstitution(featureTrainer(knn, X, y, 2), y, 2).misclassified, 0) << "1-NN recognises its own training patterns";
  const auto samples = bootstrapSamples(8, 200, 42);
  ASSERT_EQ(samples.size(), 200u);
  EXPECT_EQ(samples, bootstrapSamples(8, 200, 42)) << "the same for a seed";
  EXPECT_NE(samples, bootstrapSamples(8, 200, 43));
  const BootstrapEstimate b = bootstrap(featureTrainer(knn, X, y, 2), y, 2, samples);
  EXPECT_GT(b.e0, 0.0);
  EXPECT_LT(b.e0, 1.0);
  EXPECT_DOUBLE_EQ(b.apparent, 0.0);
  EXPECT_DOUBLE_EQ(b.e632, 0.368 * b.apparent + 0.632 * b.e0);
  // A bootstrap sample may miss a whole class: MMD still predicts (never the absent class).
  auto mmd = [] { return std::make_unique<MinimumMahalanobis>(); };
  const BootstrapEstimate m = bootstrap(featureTrainer(mmd, X, y, 2), y, 2, { { 0, 1, 2, 3, 0, 1, 2, 3 } });
  EXPECT_DOUBLE_EQ(m.e0, 1.0) << "only class 0 trained: every left-out class 1 pattern is wrong";
  const Interval i = binomialInterval(0.1, 100);
  EXPECT_NEAR(i.low, 0.1 - 1.96 * 0.03, 1e-12);
  EXPECT_NEAR(i.high, 0.1 + 1.96 * 0.03, 1e-12);
  EXPECT_TRUE(i.approximation_valid);
  EXPECT_FALSE(binomialInterval(0.01, 100).approximation_valid) << "n e (1 - e) = 0.99";
  EXPECT_DOUBLE_EQ(binomialInterval(0.0, 100).low, 0.0);
}

TEST(GaussianBayes, PosteriorsFollowEquation52AndThePriors)
{
  // Two 1-D classes with the same variance 1 (samples -1, 0, 1 around 0 and around 4).
  const Eigen::MatrixXd X = rows({ { -1 }, { 0 }, { 1 }, { 3 }, { 4 }, { 5 } });
  const std::vector<int> y{ 0, 0, 0, 1, 1, 1 };
  GaussianBayes bayes;
  bayes.fit(X, y, 2);
  const Eigen::RowVectorXd mid = Eigen::RowVectorXd::Constant(1, 2.0), near0 = Eigen::RowVectorXd::Constant(1, 1.5);
  auto p = bayes.posteriors(mid);
  EXPECT_NEAR(p[0], 0.5, 1e-12) << "half way, equal priors";
  EXPECT_NEAR(p[0] + p[1], 1.0, 1e-12);
  EXPECT_EQ(bayes.predict(near0), 0);
  // Priors 1:9 for class 1: the posterior odds are the prior odds times the likelihood ratio.
  bayes.setPriors({ 1.0, 9.0 });
  p = bayes.posteriors(near0);
  const double likelihood_ratio = std::exp(-0.5 * (1.5 * 1.5) + 0.5 * (2.5 * 2.5));  // N(1.5; 0, 1) / N(1.5; 4, 1)
  EXPECT_NEAR(p[0] / p[1], likelihood_ratio / 9.0, 1e-9);
  EXPECT_EQ(bayes.predict(near0), 1) << "the prior outweighs the likelihood";
  bayes.setPriors({ 1.0, 0.0 });
  EXPECT_DOUBLE_EQ(bayes.posteriors(Eigen::RowVectorXd::Constant(1, 4.0))[0], 1.0) << "a zero prior excludes a class";
  EXPECT_THROW(bayes.setPriors({ -1.0, 2.0 }), std::invalid_argument);
  GaussianBayes wrong({ 0.2, 0.3, 0.5 });
  EXPECT_THROW(wrong.fit(X, y, 2), std::invalid_argument);
  // Far from both classes, no underflow to NaN.
  GaussianBayes far;
  far.fit(X, y, 2);
  const auto q = far.posteriors(Eigen::RowVectorXd::Constant(1, 1e6));
  EXPECT_FALSE(std::isnan(q[0]));
  EXPECT_NEAR(q[0] + q[1], 1.0, 1e-12);
}

TEST(KNearestNeighbours, ScikitLearnTieRuleIsAnOption)
{
  // k = 3 at 5.2: neighbours 5 (class 2), 7 (class 1), 3 (class 0): a three-way tie.
  const Eigen::MatrixXd X = rows({ { 3 }, { 7 }, { 5 } });
  const std::vector<int> y{ 0, 1, 2 };
  KNearestNeighbours nearest(3), lowest(3, TieRule::kLowestClass);
  nearest.fit(X, y, 3);
  lowest.fit(X, y, 3);
  EXPECT_EQ(nearest.predict(Eigen::RowVectorXd::Constant(1, 5.2)), 2) << "ours: the nearest of the tied";
  EXPECT_EQ(lowest.predict(Eigen::RowVectorXd::Constant(1, 5.2)), 0) << "scikit-learn's: the lowest class";
}

TEST(DistanceTrainer, EqualsFeatureKnnOnItsDistances)
{
  const Eigen::MatrixXd X = rows({ { 0.0, 1 }, { 0.4, 0 }, { 0.8, 2 }, { 1.2, 1 }, { 0.9, 0 }, { 1.3, 3 }, { 1.7, 1 },
                                   { 2.1, 2 } });
  const std::vector<int> y{ 0, 0, 0, 0, 1, 1, 1, 1 };
  Eigen::MatrixXd D(8, 8);
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      D(i, j) = (X.row(i) - X.row(j)).norm();
  for (int k : { 1, 3 })
  {
    auto knn = [k] { return std::make_unique<KNearestNeighbours>(k); };
    const ErrorEstimate a = leaveOneOut(featureTrainer(knn, X, y, 2, {}, false), y, 2);
    const ErrorEstimate b = leaveOneOut(distanceTrainer(D, y, 2, k), y, 2);
    EXPECT_EQ(a.predicted, b.predicted) << "k = " << k;
    const auto samples = bootstrapSamples(8, 50, 3);
    EXPECT_DOUBLE_EQ(bootstrap(featureTrainer(knn, X, y, 2, {}, false), y, 2, samples).e0,
                     bootstrap(distanceTrainer(D, y, 2, k), y, 2, samples).e0);
  }
  EXPECT_THROW(distanceTrainer(Eigen::MatrixXd::Zero(3, 3), y, 2), std::invalid_argument);
}

TEST(Holdout, StratifiedSplitIsSeededAndKeepsEveryClass)
{
  std::vector<int> y;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 10; ++r)
      y.push_back(c);
  const auto [training, testing] = stratifiedSplit(y, 3, 0.3, 7);
  EXPECT_EQ(testing.size(), 9u);
  EXPECT_EQ(training.size(), 21u);
  EXPECT_EQ(stratifiedSplit(y, 3, 0.3, 7).second, testing);
  for (int c = 0; c < 3; ++c)
    EXPECT_EQ(std::count_if(testing.begin(), testing.end(), [&](int i) { return y[i] == c; }), 3);
  Eigen::MatrixXd X(30, 1);
  for (int i = 0; i < 30; ++i)
    X(i, 0) = 10.0 * y[i] + (i % 10) * 0.1;
  const ErrorEstimate e = holdout(featureTrainer([] { return std::make_unique<KNearestNeighbours>(1); }, X, y, 3), y, 3,
                                  training, testing);
  EXPECT_EQ(e.tested, 9);
  EXPECT_EQ(e.misclassified, 0);
  EXPECT_THROW(stratifiedSplit(y, 3, 1.0, 1), std::invalid_argument);
}

TEST(Selection, IndividuallyBestAndExhaustiveSearch)
{
  // Feature 2 alone separates; features 0 and 1 together separate (XOR-like), but neither alone does.
  const Eigen::MatrixXd X = rows({ { 0, 0, 0.0 }, { 1, 1, 0.1 }, { 0, 0, 0.2 }, { 1, 1, 0.3 }, { 0, 1, 5.0 },
                                   { 1, 0, 5.1 }, { 0, 1, 5.2 }, { 1, 0, 5.3 } });
  const std::vector<int> y{ 0, 0, 0, 0, 1, 1, 1, 1 };
  auto knn = [] { return std::make_unique<KNearestNeighbours>(1); };
  const auto ranked = individuallyBest(knn, X, y, 2, 3);
  ASSERT_EQ(ranked.size(), 3u);
  EXPECT_EQ(ranked[0].feature, 2);
  EXPECT_EQ(ranked[0].misclassified, 0);
  const SubsetResult pair = exhaustiveSelection(knn, X, y, 2, 2);
  EXPECT_EQ(pair.subsets_tried, 3);
  EXPECT_EQ(pair.misclassified, 0);
  EXPECT_EQ(pair.features, (std::vector<int>{ 0, 1 })) << "ties: the lexicographically first subset";
  EXPECT_THROW(exhaustiveSelection(knn, X, y, 2, 2, true, 2), std::invalid_argument) << "3 subsets > limit 2";
  EXPECT_THROW(exhaustiveSelection(knn, X, y, 2, 4), std::invalid_argument);
}

TEST(Rejection, HeldOutLocalesAreRejectedAndKnownOnesAccepted)
{
  // Three tight, well-separated classes on a line.
  std::vector<int> y;
  std::vector<double> x;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 10; ++r)
    {
      y.push_back(c);
      x.push_back(100.0 * c + r * 0.1);
    }
  Eigen::MatrixXd D(30, 30);
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j)
      D(i, j) = std::abs(x[i] - x[j]);
  std::vector<int> all(30);
  std::iota(all.begin(), all.end(), 0);
  EXPECT_NEAR(rejectionThreshold(D, y, all, 1.0), 0.1, 1e-9) << "the largest nearest same-class distance";
  const OpenSetEstimate o = heldOutLocales(D, y, 3, 1.0, 0.3, 1);
  EXPECT_EQ(o.unknown_tested, 30);
  EXPECT_EQ(o.known_tested, 18);
  EXPECT_DOUBLE_EQ(o.false_accept, 0.0);
  EXPECT_LT(o.false_reject, 0.5);
  EXPECT_DOUBLE_EQ(o.known_error, 0.0);
  EXPECT_THROW(rejectionThreshold(D, y, all, 1.5), std::invalid_argument);
}

TEST(Selection, BootstrapOfTheChoiceNeverSeesItsTestPatterns)
{
  // Candidate 0 is 1-NN on a useless feature, candidate 1 on the informative one: the procedure picks 1.
  const Eigen::MatrixXd X = rows({ { 3, 0.0 }, { -1, 0.1 }, { 4, 0.2 }, { 0, 0.3 }, { 2, 1.0 }, { -2, 1.1 },
                                   { 1, 1.2 }, { 5, 1.3 } });
  const std::vector<int> y{ 0, 0, 0, 0, 1, 1, 1, 1 };
  auto knn = [] { return std::make_unique<KNearestNeighbours>(1); };
  const std::vector<Trainer> candidates{ featureTrainer(knn, X, y, 2, { 0 }), featureTrainer(knn, X, y, 2, { 1 }) };
  const auto samples = bootstrapSamples(8, 100, 5);
  const SelectionBootstrapEstimate s = bootstrapWithSelection(candidates, y, 2, samples);
  EXPECT_EQ(s.chosen_on_all, 1);
  EXPECT_EQ(s.chosen_per_sample.size(), 100u);
  const BootstrapEstimate good = bootstrap(candidates[1], y, 2, samples);
  EXPECT_GE(s.estimate.e0, good.e0) << "choosing can only cost, never gain, against the better candidate";
  EXPECT_LT(s.estimate.e0, bootstrap(candidates[0], y, 2, samples).e0);
  EXPECT_THROW(bootstrapWithSelection({}, y, 2, samples), std::invalid_argument);
}
