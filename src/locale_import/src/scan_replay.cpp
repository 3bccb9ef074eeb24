#include "locale_import/scan_replay.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>


namespace locale_import
{
namespace
{
double wrap(double a) { return locale_core::normalizeAngle(a); }

Trajectory trajectoryOf(const std::vector<CarmenOdometry>& records)
{
  Trajectory t;
  for (const auto& r : records)
    t.emplace_back(r.timestamp, r.pose);
  return t;
}

Trajectory trajectoryOf(const std::vector<CarmenPosition>& records)
{
  Trajectory t;
  for (const auto& r : records)
    t.emplace_back(r.timestamp, r.pose);
  return t;
}

double param(const CarmenLog& log, const char* name)
{
  const auto it = log.params.find(name);
  return it == log.params.end() ? 0.0 : std::strtod(it->second.c_str(), nullptr);
}
}  // namespace

std::optional<Pose2D> poseAt(const Trajectory& trajectory, double t)
{
  if (trajectory.empty() || t < trajectory.front().first || t > trajectory.back().first)
    return std::nullopt;
  const auto after = std::lower_bound(trajectory.begin(), trajectory.end(), t,
                                      [](const auto& entry, double time) { return entry.first < time; });
  if (after->first == t || after == trajectory.begin())
    return after->second;
  const auto& [t0, a] = *(after - 1);
  const auto& [t1, b] = *after;
  const double f = (t - t0) / (t1 - t0);
  return Pose2D{ a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), wrap(a.theta + f * wrap(b.theta - a.theta)) };
}

std::optional<Pose2D> laserPose(const CarmenLog& log, const CarmenScan& scan, PoseSource source,
                                const Trajectory& odometry, const Trajectory& corrected)
{
  if (source == PoseSource::kLaser)
    return scan.has_poses ? std::optional<Pose2D>(scan.laser_pose) : std::nullopt;
  Pose2D mount{ param(log, "robot_frontlaser_offset"), 0.0, 0.0 };
  if (scan.kind == "RLASER")
    mount = Pose2D{ param(log, "robot_rearlaser_offset"), 0.0, M_PI };
  else if (scan.has_poses && scan.kind != "FLASER")  // ROBOTLASER1 says where its laser sits
    mount = scan.robot_pose.relative(scan.laser_pose);
  std::optional<Pose2D> robot;
  if (source == PoseSource::kOdometry)
    robot = scan.has_poses ? std::optional<Pose2D>(scan.robot_pose) : poseAt(odometry, scan.timestamp);
  else
    robot = poseAt(corrected, scan.timestamp);
  if (!robot)
    return std::nullopt;
  return robot->compose(mount);
}

Trajectory carmenTrajectory(const CarmenLog& log, PoseSource source)
{
  if (source == PoseSource::kOdometry)
    return trajectoryOf(log.odometry);
  if (source == PoseSource::kCorrected)
    return trajectoryOf(log.positions);
  Trajectory t;
  for (const CarmenScan& scan : log.scans)
    if (scan.has_poses)
      t.emplace_back(scan.timestamp, scan.laser_pose);
  return t;
}

locale_core::SensorGridSpec rangeGridSpec(const std::string& name, const locale_core::HimmUpdateRules& rules,
                                          const locale_core::RangeLimits& limits)
{
  locale_core::SensorGridSpec spec;
  spec.name = name;
  spec.model = locale_core::SensorModelKind::kRange;
  spec.rules = rules;
  spec.limits = limits;
  return spec;
}

std::size_t insertScan(const Pose2D& frame, const Scan2D& scan, int beam_step,
                       const locale_core::SensorGridInserter& laser, locale_core::HimmGrid* grid)
{
  const Pose2D in_frame = frame.relative(scan.laser);
  std::size_t refused = 0;
  for (std::size_t i = 0; i < scan.ranges.size(); i += static_cast<std::size_t>(beam_step))
  {
    const locale_core::SensorReading beam = locale_core::logRangeReading(
        scan.ranges[i], scan.max_range, scan.start_angle + static_cast<double>(i) * scan.angular_resolution);
    if (!locale_core::isUsable(beam.range_class))
      continue;  // NaN or negative: no reading
    refused += laser.insert(in_frame, beam, grid) != locale_core::InsertOutcome::kInserted;
  }
  return refused;
}

ReplayResult replayScans(const CarmenLog& log, const ReplayOptions& options, locale_core::HimmGrid* grid)
{
  if (options.beam_step < 1)
    throw std::invalid_argument("beam_step must be >= 1, got " + std::to_string(options.beam_step));
  if (!(options.default_max_range > 0))
    throw std::invalid_argument("the default max range must be > 0 m, got " +
                                std::to_string(options.default_max_range));
  const locale_core::SensorGridInserter laser(rangeGridSpec("laser", options.rules, options.limits));
  const Trajectory odometry = trajectoryOf(log.odometry), corrected = trajectoryOf(log.positions);
  ReplayResult result;
  std::optional<Pose2D> frame = options.frame;
  for (const CarmenScan& scan : log.scans)
  {
    if (scan.timestamp < options.start_time || scan.timestamp > options.end_time)
    {
      ++result.scans_outside;
      continue;
    }
    const std::optional<Pose2D> laser_pose = laserPose(log, scan, options.poses, odometry, corrected);
    if (!laser_pose)
    {
      ++result.scans_without_pose;
      continue;
    }
    if (!frame)
      frame = *laser_pose;
    const double max_range = scan.max_range > 0 ? scan.max_range : options.default_max_range;
    result.beams_refused += insertScan(
        *frame, Scan2D{ *laser_pose, scan.start_angle, scan.angular_resolution, max_range, scan.ranges },
        options.beam_step, laser, grid);
    ++result.scans_used;
  }
  result.frame = frame.value_or(Pose2D{});
  return result;
}

}  // namespace locale_import
