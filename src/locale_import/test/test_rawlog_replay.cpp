#include <gtest/gtest.h>

#include <mrpt/core/Clock.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRange.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

#include "locale_import/rawlog_replay.h"
#include "locale_import/trajectory_file.h"

using locale_core::HimmGrid;
using locale_core::Pose2D;
using namespace locale_import;

namespace
{
// One drive: three odometry poses, a front laser 0.25 m ahead of the centre with three beams over 180
// degrees at each.
const std::vector<mrpt::poses::CPose2D> kPoses{ { 0.0, 0.0, 0.0 }, { 0.83, 0.41, 0.3 }, { 1.37, 1.12, 0.9 } };
const std::vector<std::vector<float>> kRanges{ { 1.05f, 2.13f, 1.57f }, { 0.93f, 1.71f, 1.29f },
                                               { 1.44f, 0.87f, 2.61f } };

/// The drive's k-th time (s): one pose a second from 100 s.
double timeOf(std::size_t k) { return 100.0 + static_cast<double>(k); }

mrpt::obs::CObservation2DRangeScan::Ptr scanAt(std::size_t k)
{
  auto scan = mrpt::obs::CObservation2DRangeScan::Create();
  scan->aperture = static_cast<float>(M_PI);
  scan->rightToLeft = true;
  scan->maxRange = 8.0f;
  scan->sensorPose = mrpt::poses::CPose3D(0.25, 0.0, 0.0, 0.0, 0.0, 0.0);
  scan->resizeScan(kRanges[k].size());
  for (std::size_t i = 0; i < kRanges[k].size(); ++i)
  {
    scan->setScanRange(i, kRanges[k][i]);
    scan->setScanRangeValidity(i, true);
  }
  scan->timestamp = mrpt::Clock::fromDouble(timeOf(k));
  return scan;
}

std::string tempPath(const std::string& name)
{
  return (std::filesystem::temp_directory_path() / ("locale_import_test_" + name)).string();
}

/// The drive as an observations-only rawlog: odometry, then the scan, at each pose.
void writeObservationsOnly(const std::string& path)
{
  mrpt::io::CFileOutputStream file(path);
  auto out = mrpt::serialization::archiveFrom(file);
  for (std::size_t k = 0; k < kPoses.size(); ++k)
  {
    auto odo = mrpt::obs::CObservationOdometry::Create();
    odo->odometry = kPoses[k];
    odo->timestamp = mrpt::Clock::fromDouble(timeOf(k));
    out << *odo << *scanAt(k);
  }
}

/// The drive as actions and sensory frames: the odometry increment, then a frame with the scan.
void writeActionsAndFrames(const std::string& path)
{
  mrpt::io::CFileGZOutputStream file(path);
  auto out = mrpt::serialization::archiveFrom(file);
  for (std::size_t k = 0; k < kPoses.size(); ++k)
  {
    mrpt::obs::CActionCollection actions;
    mrpt::obs::CActionRobotMovement2D motion;
    motion.computeFromOdometry(k == 0 ? kPoses[0] : kPoses[k] - kPoses[k - 1],
                               mrpt::obs::CActionRobotMovement2D::TMotionModelOptions());
    actions.insert(motion);
    mrpt::obs::CSensoryFrame frame;
    frame.insert(scanAt(k));
    out << actions << frame;
  }
}

/// The drive as a CARMEN log, replayed by odometry and the laser's mount.
HimmGrid carmenMap(const Pose2D& frame)
{
  std::ostringstream text;
  text.precision(17);
  text << "PARAM robot_frontlaser_offset 0.25\n";
  for (std::size_t k = 0; k < kPoses.size(); ++k)
  {
    const auto& p = kPoses[k];
    const double t = timeOf(k);
    text << "ODOM " << p.x() << " " << p.y() << " " << p.phi() << " 0 0 0 " << t << " host " << t << "\n";
    text << "RAWLASER1 0 " << -M_PI / 2 << " " << M_PI << " " << M_PI / 2 << " 8 0.01 0 3";
    for (float r : kRanges[k])
      text << " " << r;
    text << " 0 " << t << " host " << t << "\n";
  }
  std::istringstream in(text.str());
  const CarmenLog log = readCarmenLog(in);
  EXPECT_EQ(log.skipped, 0u);
  ReplayOptions options;
  options.poses = PoseSource::kOdometry;
  options.frame = frame;
  HimmGrid grid;
  EXPECT_EQ(replayScans(log, options, &grid).scans_used, 3u);
  return grid;
}

int differingCells(const HimmGrid& a, const HimmGrid& b)
{
  int n = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      n += a.at(x, y) != b.at(x, y);
  return n;
}
}  // namespace

TEST(RawlogReplay, BothFormatsAndTheCarmenLogOfOneDriveGiveTheSameMap)
{
  const std::string observations = tempPath("observations.rawlog"), actions = tempPath("actions.rawlog");
  writeObservationsOnly(observations);
  writeActionsAndFrames(actions);
  RawlogReplayOptions options;
  options.frame = Pose2D{ 0.2, -0.1, 0.1 };
  const RawlogReplay a = replayRawlog(observations, options);
  const RawlogReplay b = replayRawlog(actions, options);
  EXPECT_TRUE(a.problem.empty()) << a.problem;
  EXPECT_TRUE(b.problem.empty()) << b.problem;
  EXPECT_EQ(a.records, 6u);  // an odometry and a scan per pose
  EXPECT_EQ(b.records, 6u);  // an action and a sensory frame per pose
  EXPECT_EQ(a.scans, 3u);
  EXPECT_EQ(b.scans, 3u);
  EXPECT_EQ(a.odometry, 3u);
  EXPECT_GT(a.laser.countSensed(), 20);
  EXPECT_EQ(differingCells(a.laser, b.laser), 0);
  EXPECT_EQ(differingCells(a.laser, carmenMap(*options.frame)), 0);
  std::remove(observations.c_str());
  std::remove(actions.c_str());
}

TEST(RawlogReplay, ACorrectedTrajectoryReplacesTheOdometry)
{
  // The odometry of this rawlog says the robot never moved; the trajectory file (both formats, a
  // comment, a malformed line, one going back in time) knows the drive's true poses.
  const std::string path = tempPath("stuck_odometry.rawlog");
  {
    mrpt::io::CFileOutputStream file(path);
    auto out = mrpt::serialization::archiveFrom(file);
    for (std::size_t k = 0; k < kPoses.size(); ++k)
    {
      auto odo = mrpt::obs::CObservationOdometry::Create();
      odo->timestamp = mrpt::Clock::fromDouble(timeOf(k));
      out << *odo << *scanAt(k);
    }
  }
  std::ostringstream text;
  text.precision(17);
  text << "# t x y theta, or TUM's t x y z qx qy qz qw\n";
  for (std::size_t k = 0; k < kPoses.size(); ++k)
  {
    const auto& p = kPoses[k];
    const double t = timeOf(k);
    if (k == 1)
      text << t << " " << p.x() << " " << p.y() << " 0 0 0 " << std::sin(p.phi() / 2) << " " << std::cos(p.phi() / 2)
           << "\n";
    else
      text << t << " " << p.x() << " " << p.y() << " " << p.phi() << "\n";
    if (k == 0)
      text << "100.5 0.4 0.2\n" << "99.0 5 5 0\n";
  }
  std::istringstream in(text.str());
  const TrajectoryFile file = readTrajectoryFile(in);
  ASSERT_EQ(file.poses.size(), 3u);
  EXPECT_EQ(file.skipped, 2u);
  ASSERT_EQ(file.problems.size(), 2u);
  EXPECT_EQ(file.problems[0].rfind("line 3: ", 0), 0u) << file.problems[0];
  EXPECT_EQ(file.problems[1].rfind("line 4: time ", 0), 0u) << file.problems[1];
  EXPECT_NEAR(file.poses[1].second.theta, kPoses[1].phi(), 1e-12);

  RawlogReplayOptions options;
  options.frame = Pose2D{ 0.2, -0.1, 0.1 };
  const RawlogReplay stuck = replayRawlog(path, options);
  options.trajectory = file.poses;
  const RawlogReplay corrected = replayRawlog(path, options);
  EXPECT_EQ(corrected.scans, 3u);
  EXPECT_EQ(corrected.without_pose, 0u);
  EXPECT_GT(differingCells(stuck.laser, carmenMap(*options.frame)), 10);
  EXPECT_EQ(differingCells(corrected.laser, carmenMap(*options.frame)), 0);
  ASSERT_EQ(corrected.trajectory.size(), 6u);  // the robot's pose at each observation: the file's
  EXPECT_NEAR(corrected.trajectory.back().second.x, kPoses.back().x(), 1e-12);
  options.trajectory = Trajectory{ file.poses.begin(), file.poses.begin() + 2 };  // ends before the last scan
  EXPECT_EQ(replayRawlog(path, options).without_pose, 1u);  // the last scan
  std::remove(path.c_str());
}

TEST(RawlogReplay, RangeSensorsGoToTheSonarGrid)
{
  const std::string path = tempPath("ranges.rawlog");
  {
    mrpt::io::CFileOutputStream file(path);
    auto out = mrpt::serialization::archiveFrom(file);
    mrpt::obs::CObservationRange ranges;
    ranges.maxSensorDistance = 5.0f;
    mrpt::obs::CObservationRange::TMeasurement m;
    m.sensorPose = mrpt::math::TPose3D(0.3, 0.0, 0.0, 0.0, 0.0, 0.0);
    m.sensedDistance = 1.1f;  // from (0.3, 0) along +x: the hit at (1.4, 0), cell (57, 50)
    ranges.sensedData.push_back(m);
    ranges.timestamp = mrpt::Clock::fromDouble(5.0);
    out << ranges;
  }
  RawlogReplayOptions options;
  options.frame = Pose2D{ 0, 0, 0 };
  const RawlogReplay r = replayRawlog(path, options);
  EXPECT_EQ(r.range_readings, 1u);
  EXPECT_EQ(r.sonar.at(57, 50), 3);
  EXPECT_EQ(r.laser.countSensed(), 0);
  std::remove(path.c_str());
}

TEST(RawlogReplay, ATruncatedRecordStopsTheReadingAndKeepsWhatCameBefore)
{
  const std::string path = tempPath("truncated.rawlog");
  writeObservationsOnly(path);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 30);  // into the last scan
  RawlogReplayOptions options;
  options.frame = Pose2D{ 0, 0, 0 };
  const RawlogReplay r = replayRawlog(path, options);
  EXPECT_EQ(r.records, 5u);
  EXPECT_EQ(r.scans, 2u);
  EXPECT_NE(r.problem.find("record 6"), std::string::npos) << r.problem;
  std::remove(path.c_str());
  EXPECT_THROW(replayRawlog(tempPath("missing.rawlog"), options), std::runtime_error);
}

TEST(RawlogReplay, ANonFiniteSensorPoseIsRefusedNotTracedForEver)
{
  // A simulated EB 312 drive with one scan's sensor-pose rotation made NaN: the replay used to step
  // through some two billion cells a beam (the regression fixture of a fuzzed input).
  RawlogReplayOptions options;
  options.frame = Pose2D{ 0, 0, 0 };
  const RawlogReplay r = replayRawlog(std::string(LOCALE_IMPORT_TEST_DATA) + "/nan_sensor_pose.rawlog", options);
  EXPECT_GT(r.scans, 10u);
  EXPECT_GT(r.refused, 0u) << "the NaN scan's beams";
  EXPECT_GT(r.laser.countSensed(), 100) << "the other scans are mapped";
}

TEST(RawlogReplay, AScanClaimingMoreBeamsThanTheFileHoldsStopsReadingByName)
{
  // The same drive with one scan's beam count made 0xFF0000B5: MRPT would size the scan to 17 GB before
  // reading it (the regression fixture of a fuzzed input). The records before it are kept.
  const Rawlog log = readRawlog(std::string(LOCALE_IMPORT_TEST_DATA) + "/huge_scan_length.rawlog");
  EXPECT_NE(log.problem.find("a 2-D range scan claims 4278190261 beams, more than the"), std::string::npos)
      << log.problem;
  EXPECT_NE(log.problem.find("record " + std::to_string(log.records + 1) + ":"), std::string::npos) << log.problem;
  EXPECT_GT(log.records, 10u);
  RawlogReplayOptions options;
  options.frame = Pose2D{ 0, 0, 0 };
  EXPECT_GT(replayRawlog(log, options).laser.countSensed(), 100) << "the scans before it are mapped";
  // An intact drive reads whole.
  const Rawlog intact = readRawlog(std::string(LOCALE_IMPORT_TEST_DATA) + "/nan_sensor_pose.rawlog");
  EXPECT_EQ(intact.problem, "");
  EXPECT_GT(intact.records, log.records);
}

// Found by fuzzing (make fuzz): a scan whose sensor label claims 1.95 GB (MRPT would allocate it before
// reading), and gzip data corrupt part way (zlib's -1 was taken for a length: out of bounds).
TEST(RawlogReplay, ASensorLabelLongerThanTheFileAndCorruptCompressedDataStopTheReading)
{
  const Rawlog label = readRawlog(std::string(LOCALE_IMPORT_TEST_DATA) + "/huge_sensor_label.rawlog");
  EXPECT_NE(label.problem.find("record 2: a 2-D range scan claims 1952544370 bytes of sensor label, more than the"),
            std::string::npos)
      << label.problem;
  EXPECT_EQ(label.records, 1u);
  const Rawlog corrupt = readRawlog(std::string(LOCALE_IMPORT_TEST_DATA) + "/corrupt_gzip.rawlog");
  EXPECT_NE(corrupt.problem.find("the compressed data is corrupt after"), std::string::npos) << corrupt.problem;
  EXPECT_GT(corrupt.records, 20u) << "what was inflated before the corruption is kept";
}
