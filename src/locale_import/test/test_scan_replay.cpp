#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "locale_import/scan_replay.h"

using locale_core::HimmGrid;
using locale_core::Pose2D;
using namespace locale_import;

namespace
{
CarmenLog parse(const std::string& text)
{
  std::istringstream in(text);
  return readCarmenLog(in);
}

// The robot at (1.1, 2.05) heading 90 degrees by odometry, its front laser 0.25 m ahead (at (1.1, 2.3),
// cell (55, 61)); FLASER's own laser pose says the same. Three beams, -90, 0 and 90 degrees (an odd
// count spans 180 degrees ends included): 1.0, 0.6, 1.0 m, each ending mid-cell.
const char* kFlaser =
    "FLASER 3 1.0 0.6 1.0 1.1 2.3 1.5707963267948966 1.1 2.05 1.5707963267948966 10.5 host 10.5\n";
const std::string kLog = std::string("PARAM robot_frontlaser_offset 0.25\n") +
    "ODOM 1.1 2.05 1.5707963267948966 0 0 0 10.0 host 10.0\n" + kFlaser +
    "ODOM 1.1 2.05 1.5707963267948966 0 0 0 11.0 host 11.0\n"
    "RAWLASER1 0 -1.5707963267948966 3.14159 1.5707963267948966 8.0 0.01 0 3 1.0 0.6 1.0 0 10.6 host 10.6\n";

bool sameCells(const HimmGrid& a, const HimmGrid& b)
{
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      if (a.at(x, y) != b.at(x, y))
        return false;
  return true;
}
}  // namespace

TEST(ScanReplay, PoseAtInterpolatesTheShortWayRound)
{
  const Trajectory t{ { 0.0, Pose2D{ 0, 0, 3.0 } }, { 2.0, Pose2D{ 2, 4, -3.0 } } };
  const auto p = poseAt(t, 1.0);
  ASSERT_TRUE(p.has_value());
  EXPECT_DOUBLE_EQ(p->x, 1.0);
  EXPECT_DOUBLE_EQ(p->y, 2.0);
  EXPECT_NEAR(std::abs(p->theta), M_PI, 1e-9);  // through 180 degrees, not through 0
  EXPECT_FALSE(poseAt(t, 2.5).has_value());
  EXPECT_FALSE(poseAt({}, 0.0).has_value());
}

TEST(ScanReplay, TheLasersOwnPoseAndOdometryWithTheMountGiveTheSameMap)
{
  const CarmenLog log = parse(kLog);
  ASSERT_EQ(log.skipped, 0u) << log.problems.front();
  ReplayOptions by_laser;
  by_laser.frame = Pose2D{ 0, 0, 0 };
  ReplayOptions by_odometry = by_laser;
  by_odometry.poses = PoseSource::kOdometry;
  HimmGrid a, b;
  const ReplayResult ra = replayScans(log, by_laser, &a);
  const ReplayResult rb = replayScans(log, by_odometry, &b);
  EXPECT_EQ(ra.scans_used, 1u);
  EXPECT_EQ(ra.scans_without_pose, 1u);  // RAWLASER1 has no pose of its own
  EXPECT_EQ(rb.scans_used, 2u);          // odometry places it: ODOM interpolated at 10.6, the mount
  // The FLASER alone by its laser pose; FLASER and the identical RAWLASER1 by odometry: each cell of
  // the first map, the hit cells twice.
  HimmGrid flaser_twice;
  replayScans(parse(std::string(kFlaser) + kFlaser), by_laser, &flaser_twice);
  EXPECT_TRUE(sameCells(b, flaser_twice));
  // Beam 0 looks along -90 degrees of the laser, +x of the frame: 1.0 m from (1.1, 2.3) hits (2.1, 2.3),
  // cell (60, 61); beam 1 ahead, +y: (1.1, 2.9), cell (55, 64); beam 2 along -x: (0.1, 2.3), cell (50, 61).
  EXPECT_EQ(a.at(60, 61), 3);
  EXPECT_EQ(a.at(55, 64), 3);
  EXPECT_EQ(a.at(50, 61), 3);
  EXPECT_EQ(a.at(57, 61), 1) << "a cell before the hit: -1 from never sensed";
  EXPECT_EQ(flaser_twice.at(60, 61), 6);
}

TEST(ScanReplay, TheWindowTheBeamStepAndBadOptions)
{
  const CarmenLog log = parse(kLog);
  ReplayOptions options;
  options.end_time = 10.0;
  HimmGrid grid;
  EXPECT_EQ(replayScans(log, options, &grid).scans_outside, 2u);
  EXPECT_EQ(grid.countSensed(), 0);
  options = ReplayOptions();
  options.frame = Pose2D{ 0, 0, 0 };
  options.beam_step = 2;  // beams 0 and 2 (along +x and -x of the frame), not beam 1
  HimmGrid stepped;
  replayScans(log, options, &stepped);
  EXPECT_EQ(stepped.at(60, 61), 3);
  EXPECT_EQ(stepped.at(50, 61), 3);
  EXPECT_EQ(stepped.at(55, 64), 0);
  options.beam_step = 0;
  EXPECT_THROW(replayScans(log, options, &stepped), std::invalid_argument);
}
