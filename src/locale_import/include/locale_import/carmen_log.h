#pragma once
/**
 * @file carmen_log.h
 * @brief CARMEN log files (carmen's logger, the Radish data sets): odometry (`ODOM`), laser scans
 * (`FLASER`, `RLASER`, `ROBOTLASER1`, `RAWLASER1`), corrected poses (`POS`) and parameters (`PARAM`),
 * read into plain records for replay through the sensor models. A malformed or truncated line is
 * reported with its line number and skipped; the rest of the log is read.
 */
#include <cstddef>
#include <istream>
#include <map>
#include <string>
#include <vector>

#include "locale_core/himm_grid.h"

namespace locale_import
{
using locale_core::Pose2D;

/// `ODOM x y theta tv rv accel timestamp host logger_timestamp`: the pose odometry integrated.
struct CarmenOdometry
{
  Pose2D pose;
  double timestamp = 0.0;
};

/// `POS x y theta ... timestamp host logger_timestamp` (a corrected pose, where the log has them).
struct CarmenPosition
{
  Pose2D pose;
  double timestamp = 0.0;
};

/// One laser scan. FLASER/RLASER (old format): n readings over 180 degrees from -90 (181 or 361
/// readings: both ends included), then the laser's pose and the robot's odometry pose. ROBOTLASER1:
/// its own start angle, field of view and resolution, then the laser's and the robot's pose.
/// RAWLASER1: the geometry and no pose.
struct CarmenScan
{
  std::string kind;               ///< FLASER, RLASER, ROBOTLASER1 or RAWLASER1
  double start_angle = 0.0;       ///< rad of the first beam from the laser's axis, counter-clockwise
  double angular_resolution = 0.0;///< rad between beams
  double max_range = 0.0;         ///< m; 0 when the line does not say (FLASER/RLASER)
  std::vector<float> ranges;      ///< m
  bool has_poses = false;
  Pose2D laser_pose;              ///< where the laser was (the log's corrected frame for FLASER)
  Pose2D robot_pose;              ///< FLASER/RLASER: odometry; ROBOTLASER1: the robot's pose
  double timestamp = 0.0;
};

struct CarmenLog
{
  std::vector<CarmenOdometry> odometry;
  std::vector<CarmenPosition> positions;
  std::vector<CarmenScan> scans;
  std::map<std::string, std::string> params;  ///< PARAM name value
  std::size_t lines = 0;     ///< lines read
  std::size_t ignored = 0;   ///< comments, blank lines and tags not read here (SONAR, TRUEPOS, NMEA...)
  std::size_t skipped = 0;   ///< malformed or truncated lines
  std::vector<std::string> problems;  ///< "line N: what", the first max_problems of them
};

/**
 * @brief Reads a whole CARMEN log.
 * @param max_problems how many problems to keep the text of (all are counted in `skipped`).
 */
CarmenLog readCarmenLog(std::istream& in, std::size_t max_problems = 50);

}  // namespace locale_import
