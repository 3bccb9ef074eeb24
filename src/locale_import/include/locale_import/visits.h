#pragma once
/**
 * @file visits.h
 * @brief Locale extraction from a long drive: locales given as polygons in the log's frame, each with
 * its own frame; the trajectory cut into visits (every stay inside a locale long enough), each to be
 * mapped in that locale's frame.
 */
#include <istream>
#include <string>
#include <functional>
#include <vector>

#include "locale_core/dataset_index.h"
#include "locale_core/himm_grid.h"
#include "locale_core/locale_map_io.h"
#include "locale_world/geometry.h"
#include "locale_import/scan_replay.h"

namespace locale_import
{
struct LocaleRegion
{
  std::string id, name, type;  ///< type: room or door
  Pose2D frame;                ///< the locale frame in the log's frame (a door's: its midpoint, y into the room)
  std::vector<locale_core::Vec2> polygon;  ///< in the log's frame
  double radius = 0.0;  ///< > 0: the region is the disc of this radius round the frame's origin instead

  bool contains(double x, double y) const;
};

/**
 * @brief Reads `locales: [{id, name, type, frame: [x, y, yaw], polygon: [[x, y], ...]}, ...]`.
 * @throws std::runtime_error naming the entry and field that is missing or wrong.
 */
std::vector<LocaleRegion> readLocaleRegions(std::istream& in, const std::string& what);
/// The same from a file. @throws std::runtime_error naming the file when it cannot be read, or as above.
std::vector<LocaleRegion> loadLocaleRegions(const std::string& path);

/// The regions moved into the log's frame, given where their own frame lies in it (`align`): their
/// polygons, centres and locale frames are composed with it.
std::vector<LocaleRegion> aligned(const std::vector<LocaleRegion>& regions, const Pose2D& align);

/**
 * @brief The locales of a world file (locale_world's format; also what `image_to_world` makes of a floor
 * plan and its ground-truth room label image): rooms by their polygons in their first door's frame,
 * doors as the disc of the world's door locale radius round the doorway.
 */
std::vector<LocaleRegion> regionsOfWorld(const std::string& world_path);
/// The same from a plan and its room label image (`locale_world::loadWorldFromImages`).
std::vector<LocaleRegion> regionsOfImages(const std::string& plan_path, const std::string& labels_path,
                                          double resolution, double origin_x, double origin_y);

struct Visit
{
  std::size_t locale = 0;  ///< index into the regions
  double start = 0.0, end = 0.0;  ///< s
  double path_length = 0.0;       ///< m driven inside
};

/// Per region on its own, every maximal stretch of the trajectory inside it lasting at least min_duration
/// seconds; all in order of their start (a door's and its room's regions overlap: a pose inside both
/// counts for both, and each visit is mapped in its own locale's frame).
std::vector<Visit> findVisits(const Trajectory& trajectory, const std::vector<LocaleRegion>& regions,
                              double min_duration);

/// The maps of one stretch [start, end] (s) of a recording, in `frame` (a pose of the recording's frame)
/// with `geometry`: what a log replay or a bag replay gives. Empty: nothing to map.
using WindowMapper = std::function<std::vector<locale_core::SensorGrid>(
    double start, double end, const Pose2D& frame, const locale_core::GridGeometry& geometry)>;

/**
 * @brief A dataset of a recording's visits: every visit (findVisits) mapped by `map_window` in its locale's
 * frame (a room's grid from (-10, -2), 18 m into the room, as the simulator's datasets), saved as
 * `<out_dir>/<locale id>/<id>_visitN`, and `<out_dir>/index.csv` (written last, atomically) with the cells
 * sensed by each of `sensors`. Prints a line per visit. Returns the rows.
 * @throws std::runtime_error when no visit maps anything (no index is written then).
 */
std::vector<locale_core::DatasetIndexRow> writeVisitDataset(const Trajectory& trajectory,
                                                            const std::vector<LocaleRegion>& regions, double min_visit,
                                                            const std::string& out_dir,
                                                            const std::vector<std::string>& sensors,
                                                            const WindowMapper& map_window);

}  // namespace locale_import
