#include "locale_import/rawlog_replay.h"

#include <mrpt/core/Clock.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRange.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace locale_import
{
namespace
{
Pose2D planar(const mrpt::poses::CPose2D& p) { return Pose2D{ p.x(), p.y(), p.phi() }; }
Pose2D planar(const mrpt::poses::CPose3D& p) { return Pose2D{ p.x(), p.y(), p.yaw() }; }
Pose2D planar(const mrpt::math::TPose3D& p) { return Pose2D{ p.x, p.y, p.yaw }; }

class Replayer
{
public:
  Replayer(const RawlogReplayOptions& options, const locale_core::SonarModel& model, RawlogReplay* out)
    : options_(options), model_(model), out_(out), frame_(options.frame)
  {
  }

  void action(const mrpt::obs::CActionCollection& actions)
  {
    if (const auto motion = actions.getBestMovementEstimation())
      odometry_ = odometry_ + motion->poseChange->getMeanVal();
  }

  void observation(const mrpt::obs::CObservation& obs)
  {
    using namespace mrpt::obs;
    if (const auto* odo = dynamic_cast<const CObservationOdometry*>(&obs))
    {
      odometry_ = odo->odometry;
      out_->trajectory.emplace_back(mrpt::Clock::toDouble(obs.timestamp), planar(odometry_));
      ++out_->odometry;
      return;
    }
    const bool scan = dynamic_cast<const CObservation2DRangeScan*>(&obs) != nullptr;
    const bool ranges = dynamic_cast<const CObservationRange*>(&obs) != nullptr;
    if (!scan && !ranges)
    {
      ++out_->other;
      return;
    }
    const double t = mrpt::Clock::toDouble(obs.timestamp);
    out_->trajectory.emplace_back(t, planar(odometry_));
    if (t < options_.start_time || t > options_.end_time)
    {
      ++out_->outside;
      return;
    }
    const Pose2D robot = planar(odometry_);
    if (scan)
      insert(static_cast<const CObservation2DRangeScan&>(obs), robot);
    else
      insert(static_cast<const CObservationRange&>(obs), robot);
  }

  Pose2D frame() const { return frame_.value_or(Pose2D{}); }

private:
  void insert(const mrpt::obs::CObservation2DRangeScan& obs, const Pose2D& robot)
  {
    const std::size_t n = obs.getScanSize();
    if (n < 2)
      return;
    Scan2D scan;
    scan.laser = compose(robot, planar(obs.sensorPose));
    // MRPT's convention: beam 0 at -aperture/2, counter-clockwise when rightToLeft.
    scan.angular_resolution = obs.aperture / static_cast<double>(n - 1);
    scan.start_angle = -0.5 * obs.aperture;
    if (!obs.rightToLeft)
    {
      scan.start_angle = -scan.start_angle;
      scan.angular_resolution = -scan.angular_resolution;
    }
    scan.max_range = obs.maxRange;
    scan.ranges.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      scan.ranges[i] = obs.getScanRangeValidity(i) ? obs.getScanRange(i) : NAN;
    if (!frame_)
      frame_ = scan.laser;
    insertScan(*frame_, scan, options_.beam_step, model_, &out_->laser);
    ++out_->scans;
  }

  void insert(const mrpt::obs::CObservationRange& obs, const Pose2D& robot)
  {
    if (!frame_)
      frame_ = robot;
    for (const auto& m : obs.sensedData)
    {
      if (!(m.sensedDistance >= 0))
        continue;
      const Pose2D sensor = relativeTo(*frame_, compose(robot, planar(m.sensorPose)));
      model_.insert(locale_core::RangeReading{ sensor, m.sensedDistance, obs.maxSensorDistance }, &out_->sonar);
      ++out_->range_readings;
    }
  }

  const RawlogReplayOptions& options_;
  const locale_core::SonarModel& model_;
  RawlogReplay* out_;
  std::optional<Pose2D> frame_;
  mrpt::poses::CPose2D odometry_;
};
}  // namespace

RawlogReplay replayRawlog(const std::string& path, const RawlogReplayOptions& options,
                          const locale_core::SonarModel& model)
{
  if (options.beam_step < 1)
    throw std::invalid_argument("beam_step must be >= 1, got " + std::to_string(options.beam_step));
  if (!std::ifstream(path))
    throw std::runtime_error("cannot read the rawlog " + path);
  mrpt::io::CFileGZInputStream file;
  if (!file.open(path))
    throw std::runtime_error("cannot open the rawlog " + path);
  auto archive = mrpt::serialization::archiveFrom(file);
  RawlogReplay out;
  out.laser = out.sonar = locale_core::HimmGrid(options.geometry);
  Replayer replayer(options, model, &out);
  for (;;)
  {
    mrpt::serialization::CSerializable::Ptr object;
    try
    {
      object = archive.ReadObject();
    }
    catch (const mrpt::serialization::CExceptionEOF&)
    {
      break;  // the end of the file, between two records
    }
    catch (const std::exception& e)  // cut off inside a record, or a class MRPT does not know
    {
      const std::string what = e.what();
      const std::size_t message = what.find("Message:");
      std::string first = what.substr(message == std::string::npos ? 0 : message + 8);
      first.erase(0, first.find_first_not_of(" \t"));
      out.problem = "record " + std::to_string(out.records + 1) + ": " + first.substr(0, first.find('\n')) +
                    " (reading stopped; the " + std::to_string(out.records) + " records before it are kept)";
      break;
    }
    ++out.records;
    if (const auto actions = std::dynamic_pointer_cast<mrpt::obs::CActionCollection>(object))
      replayer.action(*actions);
    else if (const auto frame = std::dynamic_pointer_cast<mrpt::obs::CSensoryFrame>(object))
    {
      for (const auto& obs : *frame)
        if (obs)
          replayer.observation(*obs);
    }
    else if (const auto observation = std::dynamic_pointer_cast<mrpt::obs::CObservation>(object))
      replayer.observation(*observation);
    else
      ++out.other;
  }
  out.frame = replayer.frame();
  return out;
}

}  // namespace locale_import
