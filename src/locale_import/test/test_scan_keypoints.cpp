#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "locale_import/scan_keypoints.h"

using namespace locale_import;

namespace
{
/// Points every 2 cm along a polyline (closed), with 1 cm of noise.
void addWalls(const std::vector<Vec2>& corners, std::mt19937& rng, std::vector<Vec2>* out)
{
  std::normal_distribution<double> noise(0.0, 0.01);
  for (std::size_t i = 0; i < corners.size(); ++i)
  {
    const Vec2 a = corners[i], b = corners[(i + 1) % corners.size()];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    for (double t = 0.0; t < length; t += 0.02)
      out->push_back({ a.x + (b.x - a.x) * t / length + noise(rng), a.y + (b.y - a.y) * t / length + noise(rng) });
  }
}

/// An office of its own shape: niches, a pillar, a cupboard.
std::vector<Vec2> office(std::mt19937& rng)
{
  std::vector<Vec2> points;
  addWalls({ { -6, -3 }, { 2, -3 }, { 2, -1.5 }, { 2.6, -1.5 }, { 2.6, 1 }, { 5, 1 }, { 5, 4 }, { -1, 4 }, { -1, 2.5 },
             { -3, 2.5 }, { -3, 4 }, { -6, 4 } },
           rng, &points);
  addWalls({ { -2, -0.5 }, { -1.4, -0.5 }, { -1.4, 0.1 }, { -2, 0.1 } }, rng, &points);  // a pillar
  addWalls({ { 3.2, 2.6 }, { 4.4, 2.6 }, { 4.4, 3.3 }, { 3.2, 3.3 } }, rng, &points);    // a cupboard
  return points;
}

/// The same points seen from `frame` (a pose in their frame).
std::vector<Vec2> seenFrom(const std::vector<Vec2>& points, const Pose2D& frame)
{
  std::vector<Vec2> out;
  const double c = std::cos(frame.theta), s = std::sin(frame.theta);
  for (const Vec2& p : points)
  {
    const double dx = p.x - frame.x, dy = p.y - frame.y;
    out.push_back({ c * dx + s * dy, -s * dx + c * dy });
  }
  return out;
}
}  // namespace

TEST(ScanKeypoints, TheSamePlaceFromAnotherPoseIsFoundWithItsFit)
{
  const KeypointOptions options;
  std::mt19937 rng(3);
  const std::vector<Vec2> room = office(rng);
  const Pose2D candidate_frame{ 1.2, -0.8, 30.0 * M_PI / 180.0 };
  const WindowKeypoints query = describeEndpoints(endpointImage(room, options), options);
  const WindowKeypoints candidate = describeEndpoints(endpointImage(seenFrom(room, candidate_frame), options), options);
  ASSERT_GT(query.keypoints.size(), 50u);
  const WindowMatch m = matchKeypoints(query, candidate, options);
  ASSERT_TRUE(m.matched);
  EXPECT_GE(m.similarity, 30.0);
  // The query's frame (the points' own) in the candidate's frame: the inverse of candidate_frame.
  const double c = std::cos(candidate_frame.theta), s = std::sin(candidate_frame.theta);
  EXPECT_NEAR(m.fit.x, -(c * candidate_frame.x + s * candidate_frame.y), 0.1);
  EXPECT_NEAR(m.fit.y, -(-s * candidate_frame.x + c * candidate_frame.y), 0.1);
  EXPECT_NEAR(m.fit.theta, -candidate_frame.theta, 2.0 * M_PI / 180.0);

  // Another room: a plain rectangle with one niche has little to match, and nothing that fits rigidly.
  std::vector<Vec2> other;
  addWalls({ { -5, -2 }, { 5, -2 }, { 5, 2 }, { 0.5, 2 }, { 0.5, 2.8 }, { -0.5, 2.8 }, { -0.5, 2 }, { -5, 2 } }, rng,
           &other);
  const WindowMatch wrong = matchKeypoints(query, describeEndpoints(endpointImage(other, options), options), options);
  EXPECT_TRUE(!wrong.matched || wrong.similarity < 0.5 * m.similarity) << wrong.similarity << " vs " << m.similarity;
}

TEST(ScanKeypoints, EndpointsInTheCentreScansFrameAndBadOptionsRefused)
{
  CarmenLog log;
  CarmenScan scan;
  scan.start_angle = -M_PI / 2;
  scan.angular_resolution = M_PI / 2;
  scan.ranges = { 1.0f, 2.0f, 12.0f };  // right, ahead, left beyond the range limit
  scan.laser_pose = { 3.0, 4.0, M_PI / 2 };
  log.scans = { scan };
  DriveWindow window;
  window.pose = scan.laser_pose;
  const std::vector<Vec2> points = windowEndpoints(log, window, KeypointOptions());
  ASSERT_EQ(points.size(), 2u);
  EXPECT_NEAR(points[0].x, 0.0, 1e-9);
  EXPECT_NEAR(points[0].y, -1.0, 1e-9);
  EXPECT_NEAR(points[1].x, 2.0, 1e-9);
  EXPECT_NEAR(points[1].y, 0.0, 1e-9);

  KeypointOptions bad;
  bad.resolution = 0.0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  bad = KeypointOptions();
  bad.min_inliers = 2;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  EXPECT_NO_THROW(KeypointOptions().validate());
}
