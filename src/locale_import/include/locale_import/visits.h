#pragma once
/**
 * @file visits.h
 * @brief Locale extraction from a long drive: locales given as polygons in the log's frame, each with
 * its own frame; the trajectory cut into visits (every stay inside a locale long enough), each to be
 * mapped in that locale's frame.
 */
#include <istream>
#include <string>
#include <vector>

#include "locale_core/himm_grid.h"
#include "locale_import/scan_replay.h"

namespace locale_import
{
struct LocaleRegion
{
  std::string id, name, type;  ///< type: room or door
  Pose2D frame;                ///< the locale frame in the log's frame (a door's: its midpoint, y into the room)
  std::vector<std::pair<double, double>> polygon;  ///< in the log's frame
};

/**
 * @brief Reads `locales: [{id, name, type, frame: [x, y, yaw], polygon: [[x, y], ...]}, ...]`.
 * @throws std::runtime_error naming the entry and field that is missing or wrong.
 */
std::vector<LocaleRegion> readLocaleRegions(std::istream& in, const std::string& what);

bool insidePolygon(const std::vector<std::pair<double, double>>& polygon, double x, double y);

struct Visit
{
  std::size_t locale = 0;  ///< index into the regions
  double start = 0.0, end = 0.0;  ///< s
  double path_length = 0.0;       ///< m driven inside
};

/// Every maximal stretch of the trajectory inside one region lasting at least min_duration seconds, in
/// time order (a pose inside two overlapping regions counts for the first).
std::vector<Visit> findVisits(const Trajectory& trajectory, const std::vector<LocaleRegion>& regions,
                              double min_duration);

}  // namespace locale_import
