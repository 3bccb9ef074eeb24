#pragma once
/**
 * @file rawlog_replay.h
 * @brief MRPT rawlogs (both formats: actions and sensory frames, or observations only) replayed into
 * HIMM grids through locale_core's grid builder, as the mapper's plugins insert live: 2-D laser scans
 * (`CObservation2DRangeScan`) beam by beam like the laser plugin, range sensors (`CObservationRange`,
 * sonar and IR rings) like the sonar plugin; the robot's pose from odometry (`CObservationOdometry`,
 * or the odometry actions' increments, `CActionRobotMovement2D`).
 */
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "locale_core/himm_grid.h"
#include "locale_import/scan_replay.h"

namespace locale_import
{
struct RawlogReplayOptions
{
  int beam_step = 1;  ///< every beam_step-th beam of a laser scan
  double start_time = -std::numeric_limits<double>::infinity();  ///< observations before are left out (s)
  double end_time = std::numeric_limits<double>::infinity();
  /// The locale frame in the odometry frame; unset: the first laser scan's pose (else the robot's first).
  std::optional<Pose2D> frame;
  /// The robot's corrected poses (a SLAM trajectory), interpolated at each observation's time, instead
  /// of its odometry; an observation outside their span is left out (`without_pose`).
  std::optional<Trajectory> trajectory;
  locale_core::GridGeometry geometry;  ///< of both grids, in the locale frame
  locale_core::HimmUpdateRules rules;  ///< of both grids
  /// Of the laser grid: the scans' range limit and no-return rule. MRPT marks a beam with no return
  /// invalid without saying why, so an invalid beam is left out, whatever the rule.
  locale_core::RangeLimits limits;
};

/// What a rawlog holds for the replay, read once (a dataset cuts one log into many windows): its
/// odometry, laser scans and range readings in the file's order, without the objects themselves.
struct Rawlog
{
  struct Event
  {
    enum class Kind
    {
      kOdometry,  ///< CObservationOdometry: `pose` is the odometry pose
      kMotion,    ///< an odometry action: `pose` is the increment
      kScan,      ///< CObservation2DRangeScan: `scan`, its laser pose relative to the robot
      kRanges,    ///< CObservationRange: `ranges`, each sensor pose relative to the robot
      kOther      ///< an observation or object of another class (images, IMU, ...)
    };
    Kind kind = Kind::kOther;
    double time = 0.0;  ///< s, of an observation
    Pose2D pose;
    Scan2D scan;
    std::vector<std::pair<Pose2D, double>> ranges;  ///< (sensor pose, distance), sensed ones only
    double max_range = 0.0;                          ///< of `ranges`
  };
  std::vector<Event> events;
  std::size_t records = 0;  ///< objects read (actions, sensory frames, observations)
  /// Empty when the whole file was read; else where and why reading stopped (a truncated or corrupt
  /// record cannot be skipped in a binary stream: what came before it is kept).
  std::string problem;
};

/// @throws std::runtime_error naming the file when it cannot be opened.
Rawlog readRawlog(const std::string& path);

struct RawlogReplay
{
  locale_core::HimmGrid laser;  ///< from CObservation2DRangeScan
  locale_core::HimmGrid sonar;  ///< from CObservationRange
  std::size_t records = 0;      ///< objects read (actions, sensory frames, observations)
  std::size_t scans = 0, range_readings = 0, odometry = 0;
  std::size_t outside = 0;      ///< observations outside [start_time, end_time]
  std::size_t without_pose = 0; ///< observations outside the given trajectory's span
  std::size_t other = 0;        ///< observations and objects of other classes (images, IMU, ...), not mapped
  std::size_t refused = 0;      ///< beams and range readings with a pose or range that is not finite
  /// Empty when the whole file was read; else where and why reading stopped (a truncated or corrupt
  /// record cannot be skipped in a binary stream: what came before it is kept).
  std::string problem;
  Pose2D frame;
  /// The robot's pose (odometry, or the given trajectory) at each observation's time (in the window or not).
  Trajectory trajectory;
};

/// @throws std::invalid_argument for a beam_step below 1 or bad rules.
RawlogReplay replayRawlog(const Rawlog& log, const RawlogReplayOptions& options);

/// readRawlog, then replayRawlog. @throws as both.
RawlogReplay replayRawlog(const std::string& path, const RawlogReplayOptions& options);

}  // namespace locale_import
