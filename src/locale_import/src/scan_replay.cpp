#include "locale_import/scan_replay.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "locale_sim/geometry.h"

namespace locale_import
{
namespace
{
locale_sim::Pose simPose(const Pose2D& p) { return { p.x, p.y, p.theta }; }
Pose2D corePose(const locale_sim::Pose& p) { return { p.x, p.y, p.theta }; }
double wrap(double a) { return locale_sim::Pose::normalizeAngle(a); }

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

Pose2D compose(const Pose2D& a, const Pose2D& b)
{
  return corePose(simPose(a).compose(simPose(b)));
}

Pose2D relativeTo(const Pose2D& frame, const Pose2D& p)
{
  return corePose(simPose(frame).inverse().compose(simPose(p)));
}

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
    mount = relativeTo(scan.robot_pose, scan.laser_pose);
  std::optional<Pose2D> robot;
  if (source == PoseSource::kOdometry)
    robot = scan.has_poses ? std::optional<Pose2D>(scan.robot_pose) : poseAt(odometry, scan.timestamp);
  else
    robot = poseAt(corrected, scan.timestamp);
  if (!robot)
    return std::nullopt;
  return compose(*robot, mount);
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

void insertScan(const Pose2D& frame, const Scan2D& scan, int beam_step, const locale_core::SonarModel& model,
                locale_core::HimmGrid* grid)
{
  const Pose2D in_frame = relativeTo(frame, scan.laser);
  for (std::size_t i = 0; i < scan.ranges.size(); i += static_cast<std::size_t>(beam_step))
  {
    const double range = scan.ranges[i];
    if (!(range >= 0))  // NaN or negative: nothing to insert
      continue;
    const Pose2D beam{ in_frame.x, in_frame.y,
                       in_frame.theta + scan.start_angle + static_cast<double>(i) * scan.angular_resolution };
    model.insert(locale_core::RangeReading{ beam, range, scan.max_range }, grid);
  }
}

ReplayResult replayScans(const CarmenLog& log, const ReplayOptions& options, const locale_core::SonarModel& model,
                         locale_core::HimmGrid* grid)
{
  if (options.beam_step < 1)
    throw std::invalid_argument("beam_step must be >= 1, got " + std::to_string(options.beam_step));
  if (!(options.default_max_range > 0))
    throw std::invalid_argument("the default max range must be > 0 m, got " +
                                std::to_string(options.default_max_range));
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
    const std::optional<Pose2D> laser = laserPose(log, scan, options.poses, odometry, corrected);
    if (!laser)
    {
      ++result.scans_without_pose;
      continue;
    }
    if (!frame)
      frame = *laser;
    const double max_range = scan.max_range > 0 ? scan.max_range : options.default_max_range;
    insertScan(*frame, Scan2D{ *laser, scan.start_angle, scan.angular_resolution, max_range, scan.ranges },
               options.beam_step, model, grid);
    ++result.scans_used;
  }
  result.frame = frame.value_or(Pose2D{});
  return result;
}

}  // namespace locale_import
