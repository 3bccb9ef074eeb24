#pragma once
/**
 * @file trajectory_file.h
 * @brief A corrected trajectory (a SLAM back end's output) as a text file, to replay a log by instead of
 * its odometry: one pose per line, `t x y theta` (MRPT's and most 2-D SLAM tools' path files) or TUM's
 * `t x y z qx qy qz qw` (the heading from the quaternion's yaw). Blank lines and `#` comments are
 * ignored; a malformed line, or one going back in time, is reported with its number and skipped.
 */
#include <cstddef>
#include <istream>
#include <string>
#include <vector>

#include "locale_import/scan_replay.h"

namespace locale_import
{
struct TrajectoryFile
{
  Trajectory poses;  ///< in time order
  std::size_t lines = 0;
  std::size_t skipped = 0;
  std::vector<std::string> problems;  ///< "line N: what", the first max_problems of them
};

TrajectoryFile readTrajectoryFile(std::istream& in, std::size_t max_problems = 50);

}  // namespace locale_import
