#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "locale_sim/simulator.h"
#include "world_fixtures.h"

using namespace locale_sim;
using namespace locale_world;

namespace
{
Surface segment(const std::string& id, Vec2 a, Vec2 b, bool smooth = false, double intensity = 0.55)
{
  Surface s;
  s.id = id;
  s.kind = smooth ? "whiteboard" : "wall";
  s.points = { a, b };
  s.smooth = smooth;
  s.intensity = intensity;
  return s;
}

/// Robot facing `theta` at (x, y); transducer 0 and IR 0 look along theta.
Simulator at(const World& world, double x, double y, double theta, const RobotDescription& robot = RobotDescription(),
             uint64_t seed = 7)
{
  SimulatorOptions options;
  options.seed = seed;
  return Simulator(world, robot, Pose2D{ x, y, theta }, options);
}
}  // namespace

TEST(Sonar, RangeToAWallIsWithinItsNoise)
{
  const World world = fixtures::emptyRoom();
  Simulator sim = at(world, 2.0, 3.0, 0.0);
  const SonarDescription& s = sim.robot().sonar;
  const double truth = 10.0 - 2.0 - s.ring_radius;  // transducer 0 at x = 2.3, east wall at x = 10
  std::vector<double> ranges;
  int lost = 0;
  for (int i = 0; i < 400; ++i)
  {
    const double r = sim.fireSonar(0).range;
    if (std::isinf(r))
      ++lost;
    else
      ranges.push_back(r);
  }
  const double mean = std::accumulate(ranges.begin(), ranges.end(), 0.0) / ranges.size();
  double var = 0.0;
  for (double r : ranges)
    var += (r - mean) * (r - mean);
  const double sigma = std::sqrt(var / (ranges.size() - 1));
  const double expected_sigma = s.noise_base + s.noise_per_metre * truth;
  EXPECT_NEAR(mean, truth, 3 * expected_sigma / std::sqrt(ranges.size()) + 0.01);
  EXPECT_NEAR(sigma, expected_sigma, 0.25 * expected_sigma);
  EXPECT_LT(lost, 12) << "dropout is 0.5%";
}

TEST(Sonar, SmoothSurfaceAtGrazingIncidenceGivesNoEcho)
{
  RobotDescription robot;
  robot.sonar.cone = 10.0 * M_PI / 180.0;  // narrow, so the whole cone meets the board
  robot.sonar.multipath_probability = 0.0;
  robot.sonar.dropout = 0.0;
  // A whiteboard along the east wall, hit at 40..50 degrees from its normal.
  const World smooth = fixtures::emptyRoom({ segment("board", { 9.98, 0.5 }, { 9.98, 5.5 }, true) });
  const World rough = fixtures::emptyRoom({ segment("board", { 9.98, 0.5 }, { 9.98, 5.5 }, false) });
  Simulator on_smooth = at(smooth, 7.0, 1.0, M_PI / 4, robot);
  Simulator on_rough = at(rough, 7.0, 1.0, M_PI / 4, robot);
  // On the rough board the first echo comes from the cone's shortest ray, the one at 40 degrees.
  const double to_board = 9.98 - (7.0 + 0.3 * std::cos(M_PI / 4));
  const double first_echo = to_board / std::cos(40.0 * M_PI / 180.0);
  for (int i = 0; i < 50; ++i)
  {
    EXPECT_TRUE(std::isinf(on_smooth.fireSonar(0).range)) << "a specular miss";
    EXPECT_NEAR(on_rough.fireSonar(0).range, first_echo, 0.2);
  }
  // Head-on, the same whiteboard echoes.
  Simulator head_on = at(smooth, 7.0, 3.0, 0.0, robot);
  EXPECT_NEAR(head_on.fireSonar(0).range, 9.98 - 7.3, 0.2);
}

TEST(Sonar, SpecularBeamMayReturnAsALongMultipathRange)
{
  RobotDescription robot;
  robot.sonar.cone = 10.0 * M_PI / 180.0;
  robot.sonar.multipath_probability = 1.0;
  robot.sonar.dropout = 0.0;
  const World world = fixtures::emptyRoom({ segment("board", { 9.98, 0.5 }, { 9.98, 5.5 }, true) });
  Simulator sim = at(world, 7.0, 1.0, M_PI / 4, robot);
  // Off the board at 45 degrees, up to the north wall (y = 6) and back: longer than the true 3.9 m.
  const Vec2 start{ 7.0 + 0.3 * std::cos(M_PI / 4), 1.0 + 0.3 * std::sin(M_PI / 4) };
  const double first = (9.98 - start.x) * std::sqrt(2.0);
  const double bounce_y = start.y + (9.98 - start.x);
  const double second = (6.0 - bounce_y) * std::sqrt(2.0);
  const double r = sim.fireSonar(0).range;
  EXPECT_NEAR(r, first + second, 0.4);
  EXPECT_GT(r, first + 1.0);
}

TEST(LowFurniture, TableIsInvisibleToSonarButSeenByInfraredAndBumper)
{
  RobotDescription robot;
  robot.sonar.dropout = 0.0;
  robot.infrared.missed_detection = 0.0;
  robot.infrared.false_detection = 0.0;
  const World world = fixtures::emptyRoom({ fixtures::box("table", 4, 2, 6, 4, 0.75, "table") });
  Simulator sim = at(world, 3.0, 3.0, 0.0, robot);
  EXPECT_GT(sim.fireSonar(0).range, 6.0) << "the beam passes over the table to the far wall";
  EXPECT_TRUE(sim.readInfrared(0).detected) << "the table edge is 0.7 m from the IR detector";
  EXPECT_FALSE(sim.readBumper(0).contact);
  Simulator touching = at(world, 4.0 - 0.31, 3.0, 0.0, robot);
  EXPECT_TRUE(touching.readBumper(0).contact) << "front bumper against the table";
  EXPECT_FALSE(touching.readBumper(2).contact) << "back bumper free";
  Simulator far = at(world, 2.0, 3.0, 0.0, robot);
  EXPECT_FALSE(far.readInfrared(0).detected) << "1.7 m away: beyond IR range";
}

namespace
{
/// The largest step between neighbouring columns of the row-averaged image.
double strongestEdge(const CameraImage& image)
{
  std::vector<double> column(image.width, 0.0);
  for (int v = 0; v < image.height; ++v)
    for (int u = 0; u < image.width; ++u)
      column[u] += image.pixels[static_cast<size_t>(v) * image.width + u] / double(image.height);
  double edge = 0.0;
  for (int u = 1; u < image.width; ++u)
    edge = std::max(edge, std::abs(column[u] - column[u - 1]));
  return edge;
}
}  // namespace

TEST(Camera, WhiteboardShowsNoEdgesWherePosterStripesDo)
{
  Surface board = segment("board", { 9.98, 0.5 }, { 9.98, 5.5 }, true, 0.95);
  Surface poster = segment("poster", { 9.98, 0.5 }, { 9.98, 5.5 }, false, 0.5);
  for (double s = 0.0; s < 5.0; s += 0.4)
    poster.bands.push_back(IntensityBand{ s, s + 0.2, 0.1 });
  const World with_board = fixtures::emptyRoom({ board });
  const World with_poster = fixtures::emptyRoom({ poster });
  const int front = 2;  // rome's cameras: left, right, front
  const CameraImage plain = at(with_board, 7.0, 3.0, 0.0).renderCamera(front);
  const CameraImage striped = at(with_poster, 7.0, 3.0, 0.0).renderCamera(front);
  EXPECT_EQ(plain.width, 256);
  EXPECT_EQ(plain.height, 32);
  EXPECT_LT(strongestEdge(plain), 6.0) << "noise only";
  EXPECT_GT(strongestEdge(striped), 60.0) << "stripe edges";
}

TEST(Camera, SideCameraLooksSideways)
{
  Surface dark = segment("dark", { 0.02, 0.5 }, { 0.02, 5.5 }, false, 0.05);
  const World world = fixtures::emptyRoom({ dark });
  // Facing north, the left camera looks west at the dark board, the right one east at a plain wall.
  Simulator sim = at(world, 5.0, 3.0, M_PI / 2);
  auto mean = [](const CameraImage& image) {
    return std::accumulate(image.pixels.begin(), image.pixels.end(), 0.0) / image.pixels.size();
  };
  EXPECT_LT(mean(sim.renderCamera(0)), 30.0);
  EXPECT_GT(mean(sim.renderCamera(1)), 100.0);
}
