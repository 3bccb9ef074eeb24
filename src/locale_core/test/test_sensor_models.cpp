#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "locale_core/sensor_models.h"

using namespace locale_core;

namespace
{
// The sensor sits at the centre of cell (50, 50) of the default grid (origin -10, 0.2 m cells).
constexpr double kX = 0.1, kY = 0.1;

RangeReading beam(double theta, double range, double max_range = 5.0)
{
  return RangeReading{ Pose2D{ kX, kY, theta }, range, max_range };
}

/// A small deterministic generator, so the random-ray tests give the same rays everywhere.
class Lcg
{
public:
  explicit Lcg(unsigned seed) : state_(seed) {}
  double uniform(double lo, double hi)
  {
    state_ = state_ * 1664525u + 1013904223u;
    return lo + (hi - lo) * (state_ >> 8) / double(1u << 24);
  }

private:
  unsigned state_;
};

/// The sonar rule written out with the bounds-checked line, to compare the fast path against.
void insertReference(const RangeReading& r, HimmGrid* grid)
{
  const CellIndex start = grid->cellOf(r.sensor.x, r.sensor.y);
  const double d = std::min(r.range, r.max_range);
  const CellIndex end = grid->cellOf(r.sensor.x + d * std::cos(r.sensor.theta), r.sensor.y + d * std::sin(r.sensor.theta));
  forEachCellOnLine(start, end, [&](const CellIndex& c) {
    if (!(c == end))
      grid->add(c, -1);
  });
  if (r.range < r.max_range)
    grid->add(end, 3);
}

/// Every cell not listed must still be never sensed.
void expectOnly(const HimmGrid& grid, const std::vector<std::pair<CellIndex, int>>& expected)
{
  for (const auto& [cell, value] : expected)
    EXPECT_EQ(grid.at(cell), value) << "cell (" << cell.x << ", " << cell.y << ")";
  EXPECT_EQ(grid.countSensed(), static_cast<int>(expected.size()));
}
}  // namespace

TEST(SonarModel, BeamAtZeroDegrees)
{
  HimmGrid grid;
  SonarModel().insert(beam(0.0, 1.0), &grid);
  // End point (1.1, 0.1) -> cell floor(11.1 / 0.2) = 55. Cells 50..54 get -1 (0 -> 1), 55 gets +3.
  expectOnly(grid, { { { 50, 50 }, 1 }, { { 51, 50 }, 1 }, { { 52, 50 }, 1 }, { { 53, 50 }, 1 },
                     { { 54, 50 }, 1 }, { { 55, 50 }, 3 } });
}

TEST(SonarModel, BeamAt90Degrees)
{
  HimmGrid grid;
  SonarModel().insert(beam(M_PI / 2, 1.0), &grid);
  expectOnly(grid, { { { 50, 50 }, 1 }, { { 50, 51 }, 1 }, { { 50, 52 }, 1 }, { { 50, 53 }, 1 },
                     { { 50, 54 }, 1 }, { { 50, 55 }, 3 } });
}

TEST(SonarModel, BeamAt45Degrees)
{
  HimmGrid grid;
  SonarModel().insert(beam(M_PI / 4, std::sqrt(2.0)), &grid);
  // End point (1.1, 1.1) -> cell (55, 55); the line is the diagonal.
  expectOnly(grid, { { { 50, 50 }, 1 }, { { 51, 51 }, 1 }, { { 52, 52 }, 1 }, { { 53, 53 }, 1 },
                     { { 54, 54 }, 1 }, { { 55, 55 }, 3 } });
}

TEST(SonarModel, BeamAtOddAngle)
{
  HimmGrid grid;
  // Towards (1.1, 0.5): 21.8 degrees, range sqrt(1.16). End cell (floor(55.5), floor(52.5)) = (55, 52).
  SonarModel().insert(beam(std::atan2(0.4, 1.0), std::sqrt(1.16)), &grid);
  // The line y = 0.1 + 0.4 (x - 0.1) at the cell centres x = 0.3, 0.5, 0.7, 0.9 gives
  // y = 0.18, 0.26, 0.34, 0.42 -> rows 50, 51, 51, 52.
  expectOnly(grid, { { { 50, 50 }, 1 }, { { 51, 50 }, 1 }, { { 52, 51 }, 1 }, { { 53, 51 }, 1 },
                     { { 54, 52 }, 1 }, { { 55, 52 }, 3 } });
}

TEST(SonarModel, BeamAt180Degrees)
{
  HimmGrid grid;
  SonarModel().insert(beam(M_PI, 1.0), &grid);
  // End point (-0.9, 0.1) -> cell floor(9.1 / 0.2) = 45.
  expectOnly(grid, { { { 50, 50 }, 1 }, { { 49, 50 }, 1 }, { { 48, 50 }, 1 }, { { 47, 50 }, 1 },
                     { { 46, 50 }, 1 }, { { 45, 50 }, 3 } });
}

TEST(SonarModel, RayStartsAtTheSensorNotTheRobot)
{
  HimmGrid grid;
  // A transducer 0.4 m ahead of a robot at (0.1, 0.1): the ray starts at (0.5, 0.1), cell 52,
  // not at the robot's cell 50.
  SonarModel().insert(RangeReading{ Pose2D{ 0.5, 0.1, 0.0 }, 0.6, 5.0 }, &grid);
  expectOnly(grid, { { { 52, 50 }, 1 }, { { 53, 50 }, 1 }, { { 54, 50 }, 1 }, { { 55, 50 }, 3 } });
}

TEST(SonarModel, HitCellIsNeverDecrementedByItsOwnReading)
{
  HimmGrid grid;
  // Range shorter than a cell: start cell == hit cell, so it only gets +3.
  SonarModel().insert(beam(0.0, 0.05), &grid);
  expectOnly(grid, { { { 50, 50 }, 3 } });
}

TEST(SonarModel, ClampsAt15AndAt1)
{
  HimmGrid grid;
  for (int i = 0; i < 7; ++i)
    SonarModel().insert(beam(0.0, 1.0), &grid);
  EXPECT_EQ(grid.at(55, 50), 15) << "3 * 7 = 21 clamps to 15";
  EXPECT_EQ(grid.at(50, 50), 1) << "seven -1 on a fresh cell stays at the floor 1";
  EXPECT_EQ(grid.at(54, 50), 1);
  // A longer reading now clears through the old hit: 15 - 1 = 14.
  SonarModel().insert(beam(0.0, 2.0), &grid);
  EXPECT_EQ(grid.at(55, 50), 14);
  EXPECT_EQ(grid.at(60, 50), 3);
}

TEST(SonarModel, MaximumRangeAndInfinityOnlyClear)
{
  for (double range : { 5.0, std::numeric_limits<double>::infinity() })
  {
    HimmGrid grid;
    SonarModel().insert(beam(0.0, range, 5.0), &grid);
    // Max range end point (5.1, 0.1) -> cell 75; cells 50..74 cleared, 75 untouched.
    EXPECT_EQ(grid.countSensed(), 25) << "range " << range;
    EXPECT_EQ(grid.at(50, 50), 1);
    EXPECT_EQ(grid.at(74, 50), 1);
    EXPECT_EQ(grid.at(75, 50), 0);
  }
}

TEST(SonarModel, RaysLeavingTheGridAreClipped)
{
  HimmGrid grid;
  // From x = 9.5 (cell 97) a 2 m beam ends at cell 107, outside: 97..99 cleared, no hit.
  SonarModel().insert(RangeReading{ Pose2D{ 9.5, 0.1, 0.0 }, 2.0, 5.0 }, &grid);
  expectOnly(grid, { { { 97, 50 }, 1 }, { { 98, 50 }, 1 }, { { 99, 50 }, 1 } });
  // And a sensor outside the grid still clears what its ray crosses inside.
  HimmGrid grid2;
  SonarModel().insert(RangeReading{ Pose2D{ 10.5, 0.1, M_PI }, 1.0, 5.0 }, &grid2);
  // From cell 102 to cell 97 (end (9.5, 0.1)): 99, 98 cleared, 97 hit.
  expectOnly(grid2, { { { 99, 50 }, 1 }, { { 98, 50 }, 1 }, { { 97, 50 }, 3 } });
}

TEST(SonarModel, GrowthRateOperatorOnTheHitCell)
{
  HimmGrid grid;
  grid.set(CellIndex{ 56, 50 }, 10);
  grid.set(CellIndex{ 55, 51 }, 6);
  HimmUpdateRules rules;
  rules.growth_rate_operator = true;
  SonarModel(rules).insert(beam(0.0, 1.0), &grid);
  // Hit: 0 + 3 = 3; neighbours (54,50) = 1 (just cleared), (56,50) = 10, (55,51) = 6:
  // 3 + floor(17 / 2) = 11.
  EXPECT_EQ(grid.at(55, 50), 11);
  EXPECT_EQ(grid.at(54, 50), 1);
}

TEST(SonarModel, GrowthRateOperatorIsOffByDefault)
{
  HimmGrid grid;
  grid.set(CellIndex{ 56, 50 }, 10);
  SonarModel().insert(beam(0.0, 1.0), &grid);
  EXPECT_EQ(grid.at(55, 50), 3);
}

TEST(SonarModel, RejectsBadRules)
{
  HimmUpdateRules rules;
  rules.hit_increment = 0;
  EXPECT_THROW(SonarModel{ rules }, std::invalid_argument);
}

TEST(InfraredModel, DetectionIncrementsTheLineAndNoDetectionDecrementsIt)
{
  HimmGrid grid;
  const InfraredModel ir;
  // Line from 0.2 m (cell 51) to 0.6 m (end (0.7, 0.1), cell 53).
  const ProximityReading on{ Pose2D{ kX, kY, 0.0 }, true, 0.2, 0.6 };
  ProximityReading off = on;
  off.detected = false;
  ir.insert(on, &grid);
  ir.insert(on, &grid);
  ir.insert(on, &grid);
  expectOnly(grid, { { { 51, 50 }, 3 }, { { 52, 50 }, 3 }, { { 53, 50 }, 3 } });
  ir.insert(off, &grid);
  expectOnly(grid, { { { 51, 50 }, 2 }, { { 52, 50 }, 2 }, { { 53, 50 }, 2 } });
  HimmGrid fresh;
  ir.insert(off, &fresh);
  expectOnly(fresh, { { { 51, 50 }, 1 }, { { 52, 50 }, 1 }, { { 53, 50 }, 1 } });
}

TEST(InfraredModel, LineFollowsTheSensorHeading)
{
  HimmGrid grid;
  InfraredModel().insert(ProximityReading{ Pose2D{ kX, kY, -M_PI / 2 }, true, 0.0, 0.4 }, &grid);
  // From cell (50,50) down to (0.1, -0.3) -> row floor(48.5) = 48.
  expectOnly(grid, { { { 50, 50 }, 1 }, { { 50, 49 }, 1 }, { { 50, 48 }, 1 } });
}

TEST(BumperModel, ContactIncrementsTheContactCellOnly)
{
  HimmGrid grid;
  const BumperModel bumper;
  bumper.insert(ContactReading{ Pose2D{ 1.1, 0.1, 0.0 }, true }, &grid);
  expectOnly(grid, { { { 55, 50 }, 3 } });
  bumper.insert(ContactReading{ Pose2D{ 1.1, 0.1, 0.0 }, false }, &grid);
  bumper.insert(ContactReading{ Pose2D{ 2.1, 0.1, 0.0 }, false }, &grid);
  expectOnly(grid, { { { 55, 50 }, 3 } });
  bumper.insert(ContactReading{ Pose2D{ 1.1, 0.1, 0.0 }, true }, &grid);
  EXPECT_EQ(grid.at(55, 50), 6);
}

TEST(BresenhamLine, VisitsBothEndsInOrder)
{
  std::vector<CellIndex> cells;
  forEachCellOnLine(CellIndex{ 0, 0 }, CellIndex{ -3, 1 }, [&](const CellIndex& c) { cells.push_back(c); });
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_EQ(cells.front(), (CellIndex{ 0, 0 }));
  EXPECT_EQ(cells.back(), (CellIndex{ -3, 1 }));
}

TEST(SonarModel, FastPathMatchesTheBoundsCheckedLine)
{
  // Rays inside the grid take the offset-stepping fast path; this reference takes the checked one.
  HimmGrid fast, reference;
  const SonarModel sonar;
  Lcg rng(12345);
  auto uniform = [&](double lo, double hi) { return rng.uniform(lo, hi); };
  for (int i = 0; i < 5000; ++i)
  {
    const RangeReading r{ Pose2D{ uniform(-4, 4), uniform(-4, 4), uniform(-M_PI, M_PI) }, uniform(0.0, 5.5), 5.0 };
    sonar.insert(r, &fast);
    insertReference(r, &reference);
  }
  EXPECT_TRUE(fast == reference);
  EXPECT_GT(fast.countSensed(), 1000);
}

TEST(SonarModel, RingInsertEqualsOneReadingAtATime)
{
  std::vector<SensorMount> mounts;
  for (int k = 0; k < 24; ++k)
  {
    const double a = k * M_PI / 12;
    mounts.emplace_back(Pose2D{ 0.3 * std::cos(a), 0.3 * std::sin(a), a });
  }
  HimmGrid ring_grid, single_grid;
  const SonarModel sonar;
  for (int step = 0; step < 200; ++step)
  {
    const Pose2D robot{ -3.0 + 0.03 * step, 1.0 + 0.01 * step, 0.05 * step };
    float ranges[24];
    for (int k = 0; k < 24; ++k)
      ranges[k] = static_cast<float>(0.5 + 0.37 * ((step * 7 + k * 3) % 13));
    sonar.insertRing(robot, mounts, ranges, 5.0, &ring_grid);
    for (int k = 0; k < 24; ++k)
    {
      const Pose2D& m = mounts[k].pose;
      const Pose2D sensor{ robot.x + std::cos(robot.theta) * m.x - std::sin(robot.theta) * m.y,
                           robot.y + std::sin(robot.theta) * m.x + std::cos(robot.theta) * m.y, robot.theta + m.theta };
      sonar.insert(RangeReading{ sensor, ranges[k], 5.0 }, &single_grid);
    }
  }
  EXPECT_GT(ring_grid.countSensed(), 500);
  int differing = 0;
  for (size_t i = 0; i < ring_grid.cells().size(); ++i)
    differing += ring_grid.cells()[i] != single_grid.cells()[i];
  EXPECT_EQ(differing, 0);
}

TEST(SonarModel, FastPathIsExactUpToItsLongestLines)
{
  // 1 m cells on a 4200 x 4200 grid: rays of up to ~4100 steps, near the fast path's limit of 4096,
  // where an overflow or a rounding error of the multiply-shift division would show.
  GridGeometry g;
  g.width = g.height = 4200;
  g.resolution = 1.0;
  g.origin_x = g.origin_y = 0.0;
  HimmGrid fast(g), reference(g);
  const SonarModel sonar;
  Lcg rng(777);
  auto uniform = [&](double lo, double hi) { return rng.uniform(lo, hi); };
  for (int i = 0; i < 300; ++i)
  {
    const double theta = uniform(0.0, M_PI / 2);
    const RangeReading r{ Pose2D{ uniform(1.0, 50.0), uniform(1.0, 50.0), theta }, uniform(3000.0, 4100.0), 1e9 };
    sonar.insert(r, &fast);
    insertReference(r, &reference);
  }
  EXPECT_TRUE(fast == reference);
}
