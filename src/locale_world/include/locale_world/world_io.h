/**
 * @file world_io.h
 * @brief Loading and saving worlds: the versioned YAML world format, and map_server-style
 * occupancy images with an optional ground-truth room label image.
 *
 * World YAML, format_version 1 (units: metres, degrees where a key says _deg):
 * @code
 * format_version: 1
 * name: EB floor 3
 * defaults: {rough_specular_threshold_deg: 70, smooth_specular_threshold_deg: 15,
 *            door_height: 2.1, door_locale_radius: 3.0}      # all optional
 * surfaces:
 *   - id: w1                # unique
 *     kind: wall            # wall, table, cabinet, whiteboard, poster, ac_unit, ...
 *     points: [[0, 0], [10, 0]]
 *     closed: false         # true: a footprint polygon (furniture)
 *     height: 2.5           # m; sensors above it do not see it
 *     smooth: false         # acoustically smooth (whiteboards, glass)
 *     specular_threshold_deg: 0   # optional override of the default for smooth/rough
 *     intensity: 0.55       # brightness 0..1 for the cameras
 *     bands: [[1.0, 1.6, 0.9]]    # [from m, to m, intensity] along the surface
 * rooms:
 *   - {id: eb312, name: "EB 312", polygon: [[x, y], ...], doors: [d312]}
 * doorways:
 *   - {id: d312, a: [x, y], b: [x, y], room: eb312, open: true}
 * @endcode
 */
#pragma once

#include <string>

#include "locale_world/world.h"

namespace locale_world
{
constexpr int kWorldFormatVersion = 1;

/// @throws std::runtime_error naming the file and the key or item that is wrong.
World loadWorld(const std::string& path);
/// The same from YAML text; `source` names it in errors.
World parseWorld(const std::string& yaml_text, const std::string& source);
/// Writes the world atomically (write, then rename). @throws std::runtime_error
void saveWorld(const World& world, const std::string& path);

/// How an occupancy image becomes a world.
struct ImageWorldOptions
{
  double resolution = 0.05;        ///< metres per pixel
  double origin_x = 0.0;           ///< metres, the lower-left corner of the image
  double origin_y = 0.0;
  int occupied_below = 128;        ///< grey values below this are walls
  double wall_height = 2.5;
  int min_room_pixels = 101;       ///< smaller label regions are noise (Bormann's evaluation)
  /// What the cameras see on the walls: 0 plain walls of one shade (0.55); otherwise each room's walls
  /// painted a shade of its own (0.35..0.75) with posters (bands 0.4-1.0 m wide, dark or bright), the
  /// space outside every room one shade with notice boards, a dark frame beside every doorway. The
  /// draws depend on this seed, the room and the wall's end points only.
  unsigned texture_seed = 1;
};

/**
 * @brief A world from a map_server-style occupancy image: every boundary between a wall pixel and a
 * free one becomes a wall surface, textured as ImageWorldOptions::texture_seed says. With a
 * ground-truth label image (rooms white, doorways closed by thin dark lines), rooms and their doorways
 * are added; rooms over 20 m across or without a doorway are left out and noted in World::warnings().
 * @throws std::runtime_error naming an unreadable image or mismatched sizes.
 */
World loadWorldFromImages(const std::string& occupancy_path, const std::string& label_path,
                          const ImageWorldOptions& options);

}  // namespace locale_world
