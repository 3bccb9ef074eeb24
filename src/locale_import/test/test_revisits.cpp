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
