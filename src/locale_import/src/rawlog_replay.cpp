#include "locale_import/rawlog_replay.h"

#include <mrpt/core/Clock.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRange.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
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
/// The whole rawlog, decompressed (a rawlog may be gzipped or not). Corrupt compressed data ends it
/// there, `*corrupt` set: what was decompressed before is kept.
std::vector<uint8_t> readAll(const std::string& path, bool* corrupt)
{
  mrpt::io::CFileGZInputStream file;
  if (!file.open(path))
    throw std::runtime_error("cannot open the rawlog " + path);
  std::vector<uint8_t> bytes;
  uint8_t chunk[1 << 12];  // small: a read that meets corrupt data returns nothing of what it inflated
  *corrupt = false;
  for (size_t n; (n = file.Read(chunk, sizeof chunk)) > 0;)
  {
    if (n > sizeof chunk)  // zlib's -1: a corrupt stream
    {
      *corrupt = true;
      break;
    }
    bytes.insert(bytes.end(), chunk, chunk + n);
  }
  return bytes;
}

struct OversizedScan
{
  size_t offset = 0;  ///< where the scan's record starts in the decompressed bytes
  std::string field;  ///< "beams" or "bytes of sensor label"
  uint64_t claimed = 0, bytes_after = 0;
};

/// The first 2-D range scan that claims more beams, or a longer sensor label, than the bytes after the
/// count could hold. MRPT sizes a scan (or a string) to its count before reading it, so a corrupt count (4
/// billion beams) is a 17 GB allocation, a corrupt label length up to 4 GB: the scan is found in the bytes
/// before MRPT reads it. The layout is MRPT's CObservation2DRangeScan, versions 6 and 7: aperture (float),
/// rightToLeft (bool), maxRange (float), the sensor pose (a CPose3D of version 3, x y z and a 3 x 3
/// rotation, 12 doubles), the beam count (uint32), 4 + 1 bytes a beam, stdError (float), the timestamp
/// (uint64), beamAperture (float), then the label's length (uint32) and its bytes. A scan laid out
/// otherwise is left to MRPT, and so is a count up to kMaxHarmlessCount: a file cut short inside such a
/// scan costs MRPT a small allocation, then it reports the cut itself.
constexpr uint32_t kMaxHarmlessCount = 1 << 16;  // far more beams than any planar laser's scan

std::optional<OversizedScan> findOversizedScan(const std::vector<uint8_t>& bytes)
{
  static const std::string scan_class = "mrpt::obs::CObservation2DRangeScan";
  static const std::string pose_class = "mrpt::poses::CPose3D";
  constexpr uint8_t kEndFlag = 0x88;  // MRPT's end of an object
  const auto at = [&](size_t i, const std::string& name) {
    return i + 1 + name.size() <= bytes.size() && bytes[i] == (0x80 | name.size()) &&
           std::memcmp(&bytes[i + 1], name.data(), name.size()) == 0;
  };
  const auto next = [&](std::vector<uint8_t>::const_iterator from) {
    return std::search(from, bytes.end(), scan_class.begin(), scan_class.end());
  };
  for (auto it = next(bytes.begin()); it != bytes.end(); it = next(it + 1))
  {
    const size_t name = static_cast<size_t>(it - bytes.begin());
    if (name == 0 || !at(name - 1, scan_class))
      continue;
    const size_t version = name + scan_class.size();
    if (version >= bytes.size() || (bytes[version] != 6 && bytes[version] != 7))
      continue;
    const size_t pose = version + 1 + 4 + 1 + 4;
    if (!at(pose, pose_class) || pose + 1 + pose_class.size() >= bytes.size() ||
        bytes[pose + 1 + pose_class.size()] != 3)
      continue;
    const size_t end_flag = pose + 1 + pose_class.size() + 1 + 12 * sizeof(double);
    if (end_flag + 5 > bytes.size() || bytes[end_flag] != kEndFlag)
      continue;
    uint32_t beams = 0;
    std::memcpy(&beams, &bytes[end_flag + 1], sizeof beams);  // MRPT writes little-endian
    const uint64_t after = bytes.size() - (end_flag + 5);
    if (beams > kMaxHarmlessCount && uint64_t{ beams } * 5 > after)
      return OversizedScan{ name - 1, "beams", beams, after };
    const uint64_t label = end_flag + 5 + uint64_t{ beams } * 5 + 4 + 8 + 4;
    if (label + 4 > bytes.size())
      continue;  // cut short: MRPT says so
    uint32_t length = 0;
    std::memcpy(&length, &bytes[label], sizeof length);
    const uint64_t after_label = bytes.size() - (label + 4);
    if (length > kMaxHarmlessCount && length > after_label)
      return OversizedScan{ name - 1, "bytes of sensor label", length, after_label };
  }
  return std::nullopt;
}
}  // namespace

Rawlog readRawlog(const std::string& path)
{
  if (!std::ifstream(path))
    throw std::runtime_error("cannot read the rawlog " + path);
  bool corrupt = false;
  std::vector<uint8_t> bytes = readAll(path, &corrupt);
  // MRPT reads the records before a scan with an impossible beam count; the one holding it ends there.
  const std::optional<OversizedScan> oversized = findOversizedScan(bytes);
  mrpt::io::CMemoryStream file;
  file.assignMemoryNotOwn(bytes.data(), oversized ? oversized->offset : bytes.size());
  auto archive = mrpt::serialization::archiveFrom(file);
  Rawlog out;
  const auto stopped_at_the_scan = [&] {
    out.problem = "record " + std::to_string(out.records + 1) + ": a 2-D range scan claims " +
                  std::to_string(oversized->claimed) + " " + oversized->field + ", more than the " +
                  std::to_string(oversized->bytes_after) +
                  " bytes after it hold (reading stopped; the " + std::to_string(out.records) +
                  " records before it are kept)";
  };
  for (;;)
  {
    mrpt::serialization::CSerializable::Ptr object;
    try
    {
      object = archive.ReadObject();
    }
    catch (const mrpt::serialization::CExceptionEOF&)
    {
      if (oversized)
        stopped_at_the_scan();
      break;  // the end of the file, between two records
    }
    catch (const std::exception& e)  // cut off inside a record, or a class MRPT does not know
    {
      if (oversized)
      {
        stopped_at_the_scan();
        break;
      }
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
  if (corrupt)
    out.problem = "the compressed data is corrupt after " + std::to_string(bytes.size()) +
                  " decompressed bytes (reading stopped; the " + std::to_string(out.records) +
                  " records before it are kept)";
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
