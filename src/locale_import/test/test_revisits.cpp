#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "locale_import/revisits.h"

using namespace locale_import;

TEST(Revisits, LoopEdgesAreReadAfterTheirCommentOnly)
{
  std::istringstream in("VERTEX2 0 0 0 0\n#SEQUENTIAL EDGES\nEDGE2 1 2 0.1 0 0 100 0 100 500 0 0\n"
                        "#LOOP EDGES\nEDGE2 40 3 0 0 0 1 0 1 1 0 0\nEDGE2 3 40 0 0 0 1 0 1 1 0 0\nEDGE2 x 2\n"
                        "EDGE2 50 9 0 0 0\n");
  const auto edges = readLoopEdges(in);
  ASSERT_EQ(edges.size(), 2u);
  EXPECT_EQ(edges[0], std::make_pair(std::size_t{ 3 }, std::size_t{ 40 }));
  EXPECT_EQ(edges[1], std::make_pair(std::size_t{ 9 }, std::size_t{ 50 }));
}

TEST(Revisits, WindowsSpanTheirLengthOfPathAroundTheirCentre)
{
  std::vector<Pose2D> poses;
  for (int k = 0; k <= 20; ++k)  // 10 m along x, a pose every 0.5 m
    poses.push_back(Pose2D{ 0.5 * k, 0.0, 0.0 });
  const auto windows = windowsAlong(poses, 4.0, 2.0);
  ASSERT_EQ(windows.size(), 4u);  // starting at 0, 2, 4, 6 m
  EXPECT_EQ(windows[0].first, 0u);
  EXPECT_EQ(windows[0].last, 8u);
  EXPECT_EQ(windows[0].centre, 4u);
  EXPECT_NEAR(windows[1].pose.x, 4.0, 1e-9);
  EXPECT_NEAR(windows[3].path_at, 8.0, 1e-9);
  EXPECT_THROW(windowsAlong(poses, 0.0, 1.0), std::invalid_argument);
}

TEST(Revisits, SamePlaceWhereAPathPassesNearACentreOrByALoopEdge)
{
  // Scans 0-9 along x from 0 to 4.5 m; 10-19 back along y = 1 from 5 m; 20-29 far away at x = 20 m.
  std::vector<Pose2D> poses;
  for (int k = 0; k < 10; ++k)
    poses.push_back(Pose2D{ 0.5 * k, 0.0, 0.0 });
  for (int k = 0; k < 10; ++k)
    poses.push_back(Pose2D{ 5.0 - 0.5 * k, 1.0, 3.14 });
  for (int k = 0; k < 10; ++k)
    poses.push_back(Pose2D{ 20.0, 0.5 * k, 1.57 });
  std::vector<DriveWindow> w(3);
  for (std::size_t k = 0; k < 3; ++k)
  {
    w[k].first = 10 * k, w[k].last = 10 * k + 9, w[k].centre = 10 * k + 5;
    w[k].pose = poses[w[k].centre];
  }
  // Centres (2.5, 0) and (2.5, 1): 1 m apart. Window 1's path passes 1 m from window 0's centre.
  const RevisitTruth by_path(w, poses, {}, 1.5);
  EXPECT_TRUE(by_path.samePlace(0, 1));
  EXPECT_TRUE(by_path.centresClose(0, 1));
  EXPECT_FALSE(by_path.samePlace(0, 2));
  const RevisitTruth strict(w, poses, {}, 0.5);
  EXPECT_FALSE(strict.samePlace(0, 1));
  EXPECT_FALSE(strict.centresClose(0, 1));
  const RevisitTruth by_edge(w, poses, { { 5, 25 } }, 1.5);
  EXPECT_TRUE(by_edge.samePlace(0, 2));
  EXPECT_TRUE(by_edge.samePlace(2, 0));
  EXPECT_FALSE(by_edge.samePlace(1, 2));
}

TEST(Revisits, APassAlongTheSameCorridorIsTheSamePlaceThoughItsCentreIsFurther)
{
  std::vector<Pose2D> poses;
  for (int k = 0; k < 40; ++k)  // 0..19.5 m along x, then the same corridor again
    poses.push_back(Pose2D{ 0.5 * (k % 20), 0.0, 0.0 });
  std::vector<DriveWindow> w(2);
  w[0].first = 0, w[0].last = 15, w[0].centre = 8;    // 0..7.5 m, centre 4 m
  w[1].first = 26, w[1].last = 39, w[1].centre = 33;  // 3..9.5 m, centre 6.5 m
  for (auto& x : w)
    x.pose = poses[x.centre];
  const RevisitTruth truth(w, poses, {}, 1.5);
  EXPECT_FALSE(truth.centresClose(0, 1));
  EXPECT_TRUE(truth.samePlace(0, 1));
}

TEST(Revisits, CandidatesLieFarEnoughBack)
{
  std::vector<DriveWindow> w(4);
  for (int k = 0; k < 4; ++k)
    w[static_cast<std::size_t>(k)].path_at = 5.0 * k;
  EXPECT_TRUE(candidatesOf(w, 1, 10.0).empty());
  EXPECT_EQ(candidatesOf(w, 3, 10.0), (std::vector<std::size_t>{ 0, 1 }));
}

TEST(Revisits, PrecisionAndRecallOverEveryThreshold)
{
  // Scores 0.9 right, 0.8 right, 0.7 wrong, 0.6 right; one query without a revisit (0.5, wrong).
  std::vector<RevisitAnswer> answers(5);
  const double scores[] = { 0.7, 0.9, 0.5, 0.6, 0.8 };
  const bool right[] = { false, true, false, true, true }, revisit[] = { true, true, false, true, true };
  for (std::size_t k = 0; k < 5; ++k)
  {
    answers[k].score = scores[k];
    answers[k].right = right[k];
    answers[k].has_revisit = revisit[k];
  }
  const auto curve = precisionRecall(answers);
  ASSERT_EQ(curve.size(), 5u);
  EXPECT_DOUBLE_EQ(curve[0].threshold, 0.9);
  EXPECT_DOUBLE_EQ(curve[1].recall, 0.5);     // 2 of the 4 revisits
  EXPECT_DOUBLE_EQ(curve[2].precision, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(curve[3].recall, 0.75);
  EXPECT_DOUBLE_EQ(recallAtPrecision(curve, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(recallAtPrecision(curve, 0.75), 0.75);
  EXPECT_DOUBLE_EQ(recallAtPrecision({}, 0.99), 0.0);
}

namespace
{
// Windows 2 m apart along x (a pass eastward), and the fit of every pair from a known placement of the
// query pass onto the candidate pass: the query pass is the candidate pass 0.3 m to the side.
std::vector<std::vector<WindowMatch>> matchesOf(const std::vector<DriveWindow>& w, const Pose2D& placement,
                                                double similarity)
{
  std::vector<std::vector<WindowMatch>> m(w.size(), std::vector<WindowMatch>(w.size()));
  for (std::size_t a = 0; a < w.size(); ++a)
    for (std::size_t b = 0; b < w.size(); ++b)
      m[a][b] = { true, similarity, w[b].pose.relative(placement.compose(w[a].pose)) };
  return m;
}
}  // namespace

TEST(Revisits, ARunCountsWhenItsPairsAgreeOnOnePlacement)
{
  std::vector<DriveWindow> w(4);
  for (std::size_t k = 0; k < w.size(); ++k)
    w[k].pose = Pose2D{ 2.0 * static_cast<double>(k), 0.0, 0.0 };
  RunOptions run;
  run.length = 2;
  auto m = matchesOf(w, Pose2D{ 0.0, 0.3, 0.0 }, 0.8);
  EXPECT_NEAR(consistentRunScore(m, w, 3, 2, run).value(), 0.8, 1e-12);
  EXPECT_FALSE(consistentRunScore(m, w, 0, 2, run)) << "no window before the drive's first";

  // The earlier pair snaps to an offset of its own (a corridor that fits anywhere along it): no run.
  m[2][1].fit = m[2][1].fit.compose(Pose2D{ 1.0, 0.0, 0.0 });
  m[2][3].fit = m[2][3].fit.compose(Pose2D{ 1.0, 0.0, 0.0 });
  EXPECT_FALSE(consistentRunScore(m, w, 3, 2, run));
  RunOptions loose = run;
  loose.tolerance_m = 1.5;
  EXPECT_NEAR(consistentRunScore(m, w, 3, 2, loose).value(), 0.8, 1e-12);
  run.length = 1;
  run.min_agreeing = 1;
  EXPECT_DOUBLE_EQ(consistentRunScore(m, w, 3, 2, run).value(), 0.8) << "a run of one is the pair alone";
  m[3][2].matched = false;
  EXPECT_FALSE(consistentRunScore(m, w, 3, 2, run)) << "a pair not matched has no score";
}

TEST(Revisits, APassTheOtherWayRoundRunsBackwards)
{
  // The query pass drives westward over the candidate pass's places: query window k is at candidate
  // window 3 - k, turned round.
  std::vector<DriveWindow> w(8);
  for (std::size_t k = 0; k < 4; ++k)
  {
    w[k].pose = Pose2D{ 2.0 * static_cast<double>(k), 0.0, 0.0 };
    w[4 + k].pose = Pose2D{ 6.0 - 2.0 * static_cast<double>(k), 0.0, M_PI };
  }
  std::vector<std::vector<WindowMatch>> m(8, std::vector<WindowMatch>(8));
  for (std::size_t a = 4; a < 8; ++a)
    for (std::size_t b = 0; b < 4; ++b)
      m[a][b] = { true, 0.7, w[b].pose.relative(w[a].pose) };
  RunOptions run;
  run.length = 3;
  EXPECT_NEAR(consistentRunScore(m, w, 6, 1, run).value(), 0.7, 1e-12);  // (6,1), (5,2), (4,3)
  EXPECT_THROW((RunOptions{ 0, 0.5, 5.0 }).validate(), std::invalid_argument);
  EXPECT_THROW((RunOptions{ 2, -1.0, 5.0 }).validate(), std::invalid_argument);
  EXPECT_THROW((RunOptions{ 2, 0.5, 5.0, 3 }).validate(), std::invalid_argument) << "more to agree than the run has";
  EXPECT_THROW((RunOptions{ 2, 0.5, 5.0, 0 }).validate(), std::invalid_argument);
}

TEST(Revisits, ALongHistoryCountsThePairsThatAgree)
{
  std::vector<DriveWindow> w(6);
  for (std::size_t k = 0; k < w.size(); ++k)
    w[k].pose = Pose2D{ 2.0 * static_cast<double>(k), 0.0, 0.0 };
  auto m = matchesOf(w, Pose2D{ 0.0, 0.3, 0.0 }, 0.6);
  for (std::size_t a = 0; a < w.size(); ++a)  // as in the drive: a query is matched with earlier windows only
    for (std::size_t b = a; b < w.size(); ++b)
      m[a][b].matched = false;
  m[4][3].fit = m[4][3].fit.compose(Pose2D{ 1.0, 0.0, 0.0 });  // one pair of the history snaps elsewhere
  RunOptions run{ 4, 0.5, 5.0, 3 };
  // (5,4), (4,3) off, (3,2), (2,1): three agree; the score is their sum over the run's length.
  EXPECT_NEAR(consistentRunScore(m, w, 5, 4, run).value(), 3 * 0.6 / 4, 1e-12);
  run.min_agreeing = 4;
  EXPECT_FALSE(consistentRunScore(m, w, 5, 4, run)) << "every pair asked to agree";
  run = RunOptions{ 4, 0.5, 5.0, 2 };
  // (2,1) has only (1,0) and (0,-1) behind it: two of four agree, the pairs beyond the drive's start do not.
  EXPECT_NEAR(consistentRunScore(m, w, 2, 1, run).value(), 2 * 0.6 / 4, 1e-12);
  m[5][4].matched = false;
  EXPECT_FALSE(consistentRunScore(m, w, 5, 4, run)) << "the pair itself must be matched";
}

TEST(Revisits, AFitClaimsTheSamePlaceOnlyWhereItPutsACentreNearThePath)
{
  // Both windows' paths run 4 m along their own x axis through their centres.
  std::vector<Pose2D> poses;
  for (int k = 0; k <= 8; ++k)
    poses.push_back(Pose2D{ 0.5 * k, 0.0, 0.0 });
  std::vector<DriveWindow> w(1);
  w[0].first = 0, w[0].last = 8, w[0].centre = 4;
  w[0].pose = poses[4];
  const auto paths = localPaths(w, poses);
  ASSERT_EQ(paths[0].size(), 9u);
  EXPECT_NEAR(paths[0].front().x, -2.0, 1e-12);
  const auto& path = paths[0];
  EXPECT_TRUE(fitClaimsSamePlace(Pose2D{ 1.0, 1.0, 0.0 }, path, path, 1.5));   // beside the path
  EXPECT_TRUE(fitClaimsSamePlace(Pose2D{ 0.0, 1.2, M_PI }, path, path, 1.5));  // the other way round
  EXPECT_FALSE(fitClaimsSamePlace(Pose2D{ 8.0, 0.0, 0.0 }, path, path, 1.5)) << "one corridor, 8 m on";
  // Across: the query's path crosses the candidate's 3 m from both centres, so neither centre is near.
  EXPECT_FALSE(fitClaimsSamePlace(Pose2D{ 3.0, 3.0, M_PI / 2 }, path, path, 1.5));
  EXPECT_TRUE(fitClaimsSamePlace(Pose2D{ 1.0, 3.0, M_PI / 2 }, path, path, 1.5));  // over the candidate's path
}

TEST(Revisits, SimilaritiesAreStandardisedAmongEachQuerysCandidates)
{
  std::vector<std::vector<WindowMatch>> m(2, std::vector<WindowMatch>(4));
  const double row[] = { 0.6, 0.7, 0.8 };
  for (std::size_t c = 0; c < 3; ++c)
    m[0][c] = { true, row[c], Pose2D{} };
  m[1][0] = { true, 0.9, Pose2D{} };  // one candidate alone: nothing to stand out from
  standardisePerQuery(m);
  const double sd = std::sqrt(0.02 / 3.0);
  EXPECT_NEAR(m[0][0].similarity, -0.1 / sd, 1e-9);
  EXPECT_NEAR(m[0][1].similarity, 0.0, 1e-9);
  EXPECT_NEAR(m[0][2].similarity, 0.1 / sd, 1e-9);
  EXPECT_FALSE(m[0][3].matched);
  EXPECT_DOUBLE_EQ(m[1][0].similarity, 0.0);
}
