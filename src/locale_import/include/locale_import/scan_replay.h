#pragma once
/**
 * @file scan_replay.h
 * @brief A log's laser scans replayed into a HIMM grid through locale_core's grid builder, as the mapper's
 * laser plugin inserts them live: one narrow range reading per beam, by the range (sonar) model.
 */
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "locale_core/grid_builder.h"
#include "locale_core/himm_grid.h"
#include "locale_import/carmen_log.h"

namespace locale_import
{
/// A time-ordered trajectory: (timestamp, pose).
using Trajectory = std::vector<std::pair<double, Pose2D>>;
/// The trajectory's pose at time t (linear between its neighbours, the heading the short way round);
/// nullopt before its first or after its last pose.
std::optional<Pose2D> poseAt(const Trajectory& trajectory, double t);

/// One planar scan, wherever it came from: the laser's pose and its beams (beam i along
/// start_angle + i * angular_resolution from the laser's axis; a NaN range is left out).
struct Scan2D
{
  Pose2D laser;
  double start_angle = 0.0;
  double angular_resolution = 0.0;
  double max_range = 0.0;
  std::vector<float> ranges;
};

/// A grid of range readings (a laser's beams, a sonar ring) named `name`: the range model with these rules
/// and limits.
locale_core::SensorGridSpec rangeGridSpec(const std::string& name, const locale_core::HimmUpdateRules& rules,
                                          const locale_core::RangeLimits& limits = {});

/**
 * @brief Inserts every beam_step-th beam of `scan` into `grid`, whose frame is `frame` (in the scan's
 * frame). A beam at or beyond the scan's max range only clears. Returns the beams the guard refused (a
 * pose or range that is not finite).
 */
std::size_t insertScan(const Pose2D& frame, const Scan2D& scan, int beam_step,
                       const locale_core::SensorGridInserter& laser, locale_core::HimmGrid* grid);

enum class PoseSource
{
  kLaser,      ///< each scan's own laser pose (FLASER, RLASER, ROBOTLASER1)
  kOdometry,   ///< the robot's odometry (the scan's own, else ODOM interpolated) and the laser's mount
  kCorrected,  ///< POS interpolated, and the laser's mount
};

struct ReplayOptions
{
  PoseSource poses = PoseSource::kLaser;
  int beam_step = 1;                 ///< every beam_step-th beam
  double default_max_range = 8.0;    ///< m, for scans that do not say (FLASER, RLASER): no return at or beyond
  double start_time = -std::numeric_limits<double>::infinity();  ///< scans before are left out
  double end_time = std::numeric_limits<double>::infinity();     ///< and after
  /// The locale frame in the log's frame; unset: the pose of the first scan's laser.
  std::optional<Pose2D> frame;
  locale_core::HimmUpdateRules rules;  ///< of the laser grid
  locale_core::RangeLimits limits;     ///< of the laser grid: every scan's range limit and no-return rule
};

struct ReplayResult
{
  std::size_t scans_used = 0;
  std::size_t scans_outside = 0;       ///< outside [start_time, end_time]
  std::size_t scans_without_pose = 0;  ///< no pose of the chosen source at their time
  std::size_t beams_refused = 0;       ///< beams with a pose or range that is not finite
  Pose2D frame;                        ///< the locale frame used
};

/**
 * @brief Where the laser of `scan` was, in the log's frame, by `source`. The mount on the robot:
 * ROBOTLASER1's own two poses; else PARAM robot_frontlaser_offset (FLASER, RAWLASER1) or
 * robot_rearlaser_offset facing backwards (RLASER) along the robot's x, 0 when absent.
 */
std::optional<Pose2D> laserPose(const CarmenLog& log, const CarmenScan& scan, PoseSource source,
                                const Trajectory& odometry, const Trajectory& corrected);

/// The robot's (kOdometry: ODOM; kCorrected: POS) or the laser's (kLaser: each scan's) poses in time order.
Trajectory carmenTrajectory(const CarmenLog& log, PoseSource source);

/// Inserts every scan of `log` within the options' window into `grid` (in the options' frame).
/// @throws std::invalid_argument for beam_step < 1, a non-positive default_max_range or bad rules.
ReplayResult replayScans(const CarmenLog& log, const ReplayOptions& options, locale_core::HimmGrid* grid);

}  // namespace locale_import
