#pragma once
/**
 * @file dataset_index.h
 * @brief A dataset's `index.csv`: one row per map set (one visit of a locale), written by the simulator's
 * dataset builder and by log_to_maps, read by the feature table, the locale database builder and the lab.
 *
 * Columns, in order: locale_id, locale_name, locale_type (room or door), run, seed, path_length_m,
 * duration_s, map_error_x_m, map_error_y_m, map_error_yaw_deg, map_name (the map set under the dataset
 * directory, `<locale id>/<name>`), one `cells_<sensor>` per sensor, route (`x y;x y;...` in m, the
 * locale frame). seed and the map errors are empty for a log's visits. RFC 4180 quoting (csv.h).
 */
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "locale_core/pose2d.h"

namespace locale_core
{
struct DatasetIndexRow
{
  std::string locale_id, locale_name;
  std::string locale_type;  ///< room or door
  int run = 0;
  std::optional<uint64_t> seed;      ///< the simulated run's noise seed
  double path_length = 0.0;          ///< m
  double duration = 0.0;             ///< s
  std::optional<Pose2D> map_error;   ///< the simulated run's map frame off the locale frame (evaluation only)
  std::string map_name;              ///< `<locale id>/<map set name>`, relative to the dataset directory
  std::vector<std::pair<std::string, int>> cells;  ///< per sensor: cells sensed, in the saved frames' order
  std::vector<Vec2> route;           ///< what the run drove, start first, in the locale frame; empty: unknown
};

/// The route as the index writes it: "x y;x y;..." (cm).
std::string routeField(const std::vector<Vec2>& route);
/// The inverse; false (and `route` empty) unless the text is such a list of finite points.
bool parseRouteField(const std::string& text, std::vector<Vec2>* route);

/**
 * @brief Writes the index atomically (the last file of a dataset: a crashed build leaves no index naming
 * missing maps). The cells columns are the first row's sensors. @throws std::runtime_error naming the file.
 */
void writeDatasetIndex(const std::string& path, const std::vector<DatasetIndexRow>& rows);

struct DatasetIndex
{
  std::vector<DatasetIndexRow> rows;
  std::vector<std::string> sensors;   ///< the cells_ columns' sensors
  std::vector<std::string> problems;  ///< "line N: why", rows left out
};

/**
 * @brief Reads an index. Only locale_id, locale_name, locale_type, run and map_name are required (an older
 * index without routes reads); a row short of them, of another locale type or with a bad number is left out
 * and named in `problems`, a bad route is dropped (the row kept) and named.
 * @throws std::runtime_error naming the file when it is missing, empty or lacks a required column.
 */
DatasetIndex readDatasetIndex(const std::string& path);

}  // namespace locale_core
