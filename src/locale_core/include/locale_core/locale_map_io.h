/**
 * @file locale_map_io.h
 * @brief Saving and loading the sensor maps of one locale.
 *
 * A save of locale `NAME` with sensors s1..sn into a directory writes
 *  - `NAME.tiff`: one multi-frame 8-bit image, frame k = sensor k, raw certainty values 0..15
 *    (the thesis stored its 3-frame byte images the same way);
 *  - `NAME_<sensor>.pgm` + `NAME_<sensor>.yaml`: one map_server map per frame (`mode: raw`, pixel =
 *    occupancy value 0..100 of occupancy_values.h, 255 = never sensed, which map_server reads as -1);
 *  - `NAME.yaml`: the manifest (format version, frame order, geometry, file names), written last.
 * Images put row 0 at the top (largest y), as map_server does. Every file is written to a temporary
 * name in the same directory, flushed and renamed, so a crash never leaves a half-written map and an
 * earlier save of the same name stays whole until the new file replaces it.
 */
#pragma once

#include <map>
#include <string>
#include <vector>

#include "locale_core/himm_grid.h"

namespace locale_core
{
/// The grid of one sensor, with the sensor's name (a frame of the locale's map file).
struct SensorGrid
{
  std::string sensor;
  HimmGrid grid;
};

/// The version written into manifests; loading refuses other versions.
constexpr int kLocaleMapFormatVersion = 1;

/// @throws std::invalid_argument if `name` is empty or holds characters other than [A-Za-z0-9_.-].
void validateMapName(const std::string& name, const char* what);

/**
 * @brief Saves a locale's sensor grids (all of one geometry) under `directory`, creating it if needed.
 * @return the paths written, manifest last.
 * @throws std::invalid_argument for a bad name, no grids or mixed geometries;
 *         std::runtime_error naming the file that could not be written.
 */
std::vector<std::string> saveLocaleMaps(const std::string& directory, const std::string& name,
                                        const std::vector<SensorGrid>& grids);

/**
 * @brief Loads what saveLocaleMaps wrote, from the manifest and the multi-frame image.
 * @throws std::runtime_error naming the file that is missing, corrupt or inconsistent.
 */
std::vector<SensorGrid> loadLocaleMaps(const std::string& directory, const std::string& name);

/// loadLocaleMaps() of a map set given as one path, `directory/name` (as a dataset's index names them),
/// as {sensor: grid}.
std::map<std::string, HimmGrid> loadLocaleMapSet(const std::string& path);

/**
 * @brief Loads one frame from its map_server YAML (as written by saveLocaleMaps).
 * @throws std::runtime_error naming the file that is missing, corrupt or not in raw mode.
 */
HimmGrid loadMapServerFrame(const std::string& yaml_path);

}  // namespace locale_core
