#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "locale_import/carmen_log.h"

using locale_import::CarmenLog;
using locale_import::readCarmenLog;

namespace
{
const char* kLog =
    "# CARMEN Logfile\n"
    "PARAM robot_frontlaser_offset 0.25\n"
    "ODOM 1.0 2.0 0.5 0.3 0.0 0.0 100.0 host 100.01\n"
    "FLASER 4 1.0 2.0 3.0 4.0 1.1 2.1 0.51 1.0 2.0 0.5 100.05 host 100.06\n"
    "SONAR 0.1 0.2\n"
    "\n"
    "RLASER 181 " /* filled below */;
}  // namespace

TEST(CarmenLog, ReadsOdometryScansPositionsAndParameters)
{
  std::ostringstream text;
  text << kLog;
  for (int i = 0; i < 181; ++i)
    text << "2.5 ";
  text << "0 0 3.14 0 0 3.14 100.1 host 100.1\n";
  text << "ROBOTLASER1 0 -1.5708 3.1416 0.7854 30.0 0.01 0 5 1 2 3 4 5 2 0.5 0.6 "
          "1.2 2.2 0.52 1.0 2.0 0.5 0.3 0.0 0.5 0.3 0 100.2 host 100.2\n";
  text << "RAWLASER1 0 -1.5708 3.1416 1.5708 8.0 0.01 0 3 1 2 3 0 100.3 host 100.3\n";
  text << "POS 1.5 2.5 0.6 100.4 host 100.4\n";
  std::istringstream in(text.str());
  const CarmenLog log = readCarmenLog(in);

  EXPECT_EQ(log.lines, 10u);
  EXPECT_EQ(log.skipped, 0u) << (log.problems.empty() ? "" : log.problems.front());
  EXPECT_EQ(log.ignored, 3u);  // the comment, SONAR, the blank line
  EXPECT_EQ(log.params.at("robot_frontlaser_offset"), "0.25");
  ASSERT_EQ(log.odometry.size(), 1u);
  EXPECT_DOUBLE_EQ(log.odometry[0].pose.theta, 0.5);
  EXPECT_DOUBLE_EQ(log.odometry[0].timestamp, 100.0);
  ASSERT_EQ(log.positions.size(), 1u);
  EXPECT_DOUBLE_EQ(log.positions[0].pose.x, 1.5);
  EXPECT_DOUBLE_EQ(log.positions[0].timestamp, 100.4);

  ASSERT_EQ(log.scans.size(), 4u);
  const auto& front = log.scans[0];
  EXPECT_EQ(front.kind, "FLASER");
  ASSERT_EQ(front.ranges.size(), 4u);
  EXPECT_FLOAT_EQ(front.ranges[3], 4.0f);
  EXPECT_DOUBLE_EQ(front.start_angle, -M_PI / 2);
  EXPECT_DOUBLE_EQ(front.angular_resolution, M_PI / 4);  // an even count: 180 degrees / n
  EXPECT_DOUBLE_EQ(front.laser_pose.x, 1.1);
  EXPECT_DOUBLE_EQ(front.robot_pose.theta, 0.5);
  EXPECT_DOUBLE_EQ(front.timestamp, 100.05);
  const auto& rear = log.scans[1];
  EXPECT_EQ(rear.kind, "RLASER");
  EXPECT_EQ(rear.ranges.size(), 181u);
  EXPECT_DOUBLE_EQ(rear.angular_resolution, M_PI / 180);  // 181: both ends included
  const auto& robot = log.scans[2];
  EXPECT_EQ(robot.kind, "ROBOTLASER1");
  EXPECT_EQ(robot.ranges.size(), 5u);
  EXPECT_DOUBLE_EQ(robot.start_angle, -1.5708);
  EXPECT_DOUBLE_EQ(robot.angular_resolution, 0.7854);
  EXPECT_DOUBLE_EQ(robot.max_range, 30.0);
  EXPECT_DOUBLE_EQ(robot.laser_pose.x, 1.2);
  EXPECT_DOUBLE_EQ(robot.robot_pose.x, 1.0);
  EXPECT_TRUE(robot.has_poses);
  EXPECT_DOUBLE_EQ(robot.timestamp, 100.2);
  EXPECT_FALSE(log.scans[3].has_poses);
  EXPECT_EQ(log.scans[3].ranges.size(), 3u);
}

TEST(CarmenLog, MalformedLinesAreSkippedWithTheirNumberAndTheRestIsRead)
{
  std::istringstream in(
      "ODOM 1.0 2.0 0.5 0.3 0.0 0.0 100.0 host 100.01\n"
      "FLASER 4 1.0 2.0 3.0 1.1 2.1 0.51 1.0 2.0 0.5 100.05 host 100.06\n"  // 4 announced, 3 follow
      "ODOM 1.0 abc 0.5 0.3 0.0 0.0 100.0 host 100.01\n"
      "ROBOTLASER1 0 -1.5708 3.1416 0.7854 30.0 0.01 0 5 1 2\n"  // truncated
      "ODOM 1.1 2.0 0.5 0.3 0.0 0.0 100.1 host 100.11\n");
  const CarmenLog log = readCarmenLog(in);
  EXPECT_EQ(log.odometry.size(), 2u);
  EXPECT_TRUE(log.scans.empty());
  EXPECT_EQ(log.skipped, 3u);
  ASSERT_EQ(log.problems.size(), 3u);
  EXPECT_NE(log.problems[0].find("line 2: FLASER"), std::string::npos) << log.problems[0];
  EXPECT_NE(log.problems[0].find("4 readings announced"), std::string::npos) << log.problems[0];
  EXPECT_NE(log.problems[1].find("line 3: ODOM"), std::string::npos) << log.problems[1];
  EXPECT_NE(log.problems[1].find("'abc'"), std::string::npos) << log.problems[1];
  EXPECT_NE(log.problems[2].find("line 4: ROBOTLASER1"), std::string::npos) << log.problems[2];
  EXPECT_NE(log.problems[2].find("truncated"), std::string::npos) << log.problems[2];
}

TEST(CarmenLog, NonFinitePosesAnglesAndTimesAreRefusedNamingTheField)
{
  std::istringstream in(
      "FLASER 3 1.0 2.0 3.0 1.1 2.1 0.51 1.0 2.0 inf 100.05 host 100.06\n"
      "ODOM 1.0 2.0 -inf 0.3 0.0 0.0 100.0 host 100.01\n"
      "ROBOTLASER1 0 -1.5708 3.1416 inf 30.0 0.01 0 2 1 2 0 0 0 0 0 0 0 0 0 0 0 0 100.0 host 100.0\n"
      "FLASER 3 1.0 inf 3.0 1.1 2.1 0.51 1.0 2.0 0.5 1e400 host 100.06\n"
      "FLASER 3 1.0 inf 3.0 1.1 2.1 0.51 1.0 2.0 0.5 100.05 host 100.06\n");  // an infinite range: no return
  const CarmenLog log = readCarmenLog(in);
  EXPECT_EQ(log.skipped, 4u);
  ASSERT_EQ(log.problems.size(), 4u);
  EXPECT_NE(log.problems[0].find("line 1: FLASER: odometry pose inf is not finite"), std::string::npos)
      << log.problems[0];
  EXPECT_NE(log.problems[1].find("line 2: ODOM: pose -inf is not finite"), std::string::npos) << log.problems[1];
  EXPECT_NE(log.problems[2].find("angular_resolution inf"), std::string::npos) << log.problems[2];
  EXPECT_NE(log.problems[3].find("timestamp inf"), std::string::npos) << log.problems[3];
  ASSERT_EQ(log.scans.size(), 1u);
  EXPECT_TRUE(std::isinf(log.scans[0].ranges[1]));
}

TEST(CarmenLog, OnlyTheFirstProblemsAreKeptButAllAreCounted)
{
  std::ostringstream text;
  for (int i = 0; i < 10; ++i)
    text << "ODOM x\n";
  std::istringstream in(text.str());
  const CarmenLog log = readCarmenLog(in, 3);
  EXPECT_EQ(log.skipped, 10u);
  EXPECT_EQ(log.problems.size(), 3u);
}
