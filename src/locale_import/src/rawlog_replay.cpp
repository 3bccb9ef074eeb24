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
#include <optional>
#include <stdexcept>
#include <utility>

namespace locale_import
{
namespace
{
Pose2D planar(const mrpt::poses::CPose2D& p) { return Pose2D{ p.x(), p.y(), p.phi() }; }
Pose2D planar(const mrpt::poses::CPose3D& p) { return Pose2D{ p.x(), p.y(), p.yaw() }; }
Pose2D planar(const mrpt::math::TPose3D& p) { return Pose2D{ p.x, p.y, p.yaw }; }

using Event = Rawlog::Event;

/// The events of one observation (a sensory frame holds several).
void readObservation(const mrpt::obs::CObservation& obs, std::vector<Event>* events)
{
  using namespace mrpt::obs;
  Event e;
  e.time = mrpt::Clock::toDouble(obs.timestamp);
  if (const auto* odo = dynamic_cast<const CObservationOdometry*>(&obs))
  {
    e.kind = Event::Kind::kOdometry;
    e.pose = planar(odo->odometry);
  }
  else if (const auto* scan = dynamic_cast<const CObservation2DRangeScan*>(&obs))
  {
    e.kind = Event::Kind::kScan;
    const std::size_t n = scan->getScanSize();
    e.scan.laser = planar(scan->sensorPose);  // on the robot
    if (n >= 2)
    {
      // MRPT's convention: beam 0 at -aperture/2, counter-clockwise when rightToLeft.
      e.scan.angular_resolution = scan->aperture / static_cast<double>(n - 1);
      e.scan.start_angle = -0.5 * scan->aperture;
      if (!scan->rightToLeft)
      {
        e.scan.start_angle = -e.scan.start_angle;
        e.scan.angular_resolution = -e.scan.angular_resolution;
      }
      e.scan.max_range = scan->maxRange;
      e.scan.ranges.resize(n);
      for (std::size_t i = 0; i < n; ++i)
        e.scan.ranges[i] = scan->getScanRangeValidity(i) ? scan->getScanRange(i) : NAN;
    }
  }
  else if (const auto* range = dynamic_cast<const CObservationRange*>(&obs))
  {
    e.kind = Event::Kind::kRanges;
    e.max_range = range->maxSensorDistance;
    for (const auto& m : range->sensedData)
      if (m.sensedDistance >= 0)
        e.ranges.emplace_back(planar(m.sensorPose), m.sensedDistance);
  }
  events->push_back(std::move(e));
}
}  // namespace

Rawlog readRawlog(const std::string& path)
{
  if (!std::ifstream(path))
    throw std::runtime_error("cannot read the rawlog " + path);
  mrpt::io::CFileGZInputStream file;
  if (!file.open(path))
    throw std::runtime_error("cannot open the rawlog " + path);
  auto archive = mrpt::serialization::archiveFrom(file);
  Rawlog out;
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
    {
      if (const auto motion = actions->getBestMovementEstimation())
      {
        Event e;
        e.kind = Event::Kind::kMotion;
        e.pose = planar(motion->poseChange->getMeanVal());
        out.events.push_back(std::move(e));
      }
    }
    else if (const auto frame = std::dynamic_pointer_cast<mrpt::obs::CSensoryFrame>(object))
    {
      for (const auto& obs : *frame)
        if (obs)
          readObservation(*obs, &out.events);
    }
    else if (const auto observation = std::dynamic_pointer_cast<mrpt::obs::CObservation>(object))
      readObservation(*observation, &out.events);
    else
      out.events.emplace_back();  // kOther
  }
  return out;
}

RawlogReplay replayRawlog(const Rawlog& log, const RawlogReplayOptions& options)
{
  if (options.beam_step < 1)
    throw std::invalid_argument("beam_step must be >= 1, got " + std::to_string(options.beam_step));
  const locale_core::SensorGridInserter laser(rangeGridSpec("laser", options.rules, options.limits));
  const locale_core::SensorGridInserter sonar(rangeGridSpec("sonar", options.rules));
  RawlogReplay out;
  out.laser = out.sonar = locale_core::HimmGrid(options.geometry);
  out.records = log.records;
  out.problem = log.problem;
  std::optional<Pose2D> frame = options.frame;
  mrpt::poses::CPose2D odometry;  // MRPT's own composition of the increments, as the rawlog's tools do
  for (const Event& e : log.events)
  {
    switch (e.kind)
    {
      case Event::Kind::kMotion:
        odometry = odometry + mrpt::poses::CPose2D(e.pose.x, e.pose.y, e.pose.theta);
        continue;
      case Event::Kind::kOdometry:
        odometry = mrpt::poses::CPose2D(e.pose.x, e.pose.y, e.pose.theta);
        if (!options.trajectory)
          out.trajectory.emplace_back(e.time, e.pose);
        else if (const auto corrected = poseAt(*options.trajectory, e.time))
          out.trajectory.emplace_back(e.time, *corrected);
        ++out.odometry;
        continue;
      case Event::Kind::kOther:
        ++out.other;
        continue;
      case Event::Kind::kScan:
      case Event::Kind::kRanges:
        break;
    }
    const std::optional<Pose2D> corrected =
        options.trajectory ? poseAt(*options.trajectory, e.time) : std::optional<Pose2D>(planar(odometry));
    if (!corrected)
    {
      ++out.without_pose;
      continue;
    }
    const Pose2D robot = *corrected;
    out.trajectory.emplace_back(e.time, robot);
    if (e.time < options.start_time || e.time > options.end_time)
    {
      ++out.outside;
      continue;
    }
    if (e.kind == Event::Kind::kScan)
    {
      if (e.scan.ranges.size() < 2)
        continue;
      Scan2D scan = e.scan;
      scan.laser = robot.compose(e.scan.laser);
      if (!frame)
        frame = scan.laser;
      out.refused += insertScan(*frame, scan, options.beam_step, laser, &out.laser);
      ++out.scans;
      continue;
    }
    if (!frame)
      frame = robot;
    for (const auto& [mount, distance] : e.ranges)
    {
      const Pose2D sensor = frame->relative(robot.compose(mount));
      out.refused += sonar.insert(sensor, locale_core::logRangeReading(distance, e.max_range), &out.sonar) !=
                     locale_core::InsertOutcome::kInserted;
      ++out.range_readings;
    }
  }
  out.frame = frame.value_or(Pose2D{});
  return out;
}

RawlogReplay replayRawlog(const std::string& path, const RawlogReplayOptions& options)
{
  if (options.beam_step < 1)  // before reading the whole file
    throw std::invalid_argument("beam_step must be >= 1, got " + std::to_string(options.beam_step));
  return replayRawlog(readRawlog(path), options);
}

}  // namespace locale_import
