/**
 * @file world.h
 * @brief A building for the simulator: surfaces with the attributes the sensors need, rooms,
 * doorways and the thesis's locales, each with its local frame.
 *
 * Surfaces are vertical: a polyline (or closed polygon) standing from the floor to `height`.
 * A sensor at height h sees only surfaces at least h high, so a table (0.75 m) is invisible to a
 * sonar ring at 0.9 m but seen by IR detectors and bumpers lower down.
 */
#pragma once

#include <map>
#include <utility>
#include <stdexcept>
#include <string>
#include <vector>

#include "locale_world/geometry.h"

namespace locale_world
{
/// A stretch of a surface with its own brightness: posters, door frames, stripes.
struct IntensityBand
{
  double from = 0.0;  ///< metres along the surface from its first point
  double to = 0.0;
  double intensity = 0.5;  ///< 0 (black) .. 1 (white)
};

struct Surface
{
  std::string id;
  std::string kind = "wall";  ///< wall, door, table, cabinet, whiteboard, poster, ac_unit, ...
  std::vector<Vec2> points;   ///< at least two
  bool closed = false;        ///< the last point joins the first (furniture footprints)
  double height = 2.5;        ///< metres
  bool smooth = false;        ///< acoustically smooth: specular beyond a small incidence angle
  double specular_threshold = 0.0;  ///< radians from the normal beyond which no echo returns; 0: world default
  double intensity = 0.55;          ///< base brightness 0..1
  std::vector<IntensityBand> bands;
  /// Glass stretches (metres along the surface, from and to): a laser's beam passes through them, while
  /// sonar and cameras see the surface (a sonar pulse reflects off glass; the cameras see its frame).
  std::vector<std::pair<double, double>> windows;

  double intensityAt(double s) const;
  bool glassAt(double s) const;
};

struct Doorway
{
  std::string id;
  Vec2 a, b;         ///< the two jambs
  std::string room;  ///< the room it opens into
  bool open = true;
  Vec2 centre() const { return (a + b) * 0.5; }
  double width() const { return (b - a).norm(); }
};

struct Room
{
  std::string id;
  std::string name;  ///< as people say it, e.g. "EB 312"
  std::vector<Vec2> polygon;
  std::vector<std::string> doors;  ///< doorway ids; the first gives the room's frame
};

enum class LocaleType
{
  kDoor,
  kRoom
};

/// A locale of the thesis: a room, or the region around a doorway.
struct Locale
{
  std::string id;    ///< "room_<room id>" or "door_<doorway id>"
  std::string name;  ///< "EB 312" or "EB 312 door"
  LocaleType type = LocaleType::kRoom;
  std::string room, doorway;
  /// Origin at the doorway midpoint, y axis into the room (a room uses its first door's frame).
  Pose2D frame;
  std::vector<Vec2> region;  ///< rooms: the enclosed polygon
  double radius = 0.0;       ///< doors: the region within this distance of the doorway centre

  bool contains(const Vec2& p) const;
};

/// What a ray met.
struct RayHit
{
  double distance = 0.0;
  int surface = -1;          ///< index into World::surfaces()
  double along = 0.0;        ///< metres along that surface from its first point
  double incidence = 0.0;    ///< radians between the ray and the surface normal
  Vec2 point, normal;        ///< normal faces the ray's origin
};

/// World-wide defaults of the surface attributes.
struct WorldDefaults
{
  double rough_specular_threshold = 1.2;   ///< rad (~70 deg): rough walls echo at almost any angle
  double smooth_specular_threshold = 0.26; ///< rad (~15 deg): a whiteboard echoes only near-normal beams
  double door_height = 2.1;
};

class World
{
public:
  std::string name;
  WorldDefaults defaults;

  /**
   * @brief Adds the parts, checks them and builds the segment index and the locales.
   * @throws std::invalid_argument naming the surface, room or doorway that is inconsistent.
   */
  World(std::string name, std::vector<Surface> surfaces, std::vector<Room> rooms, std::vector<Doorway> doorways,
        const WorldDefaults& defaults = WorldDefaults(), double door_locale_radius = 3.0);

  const std::vector<Surface>& surfaces() const { return surfaces_; }
  const std::vector<Room>& rooms() const { return rooms_; }
  const std::vector<Doorway>& doorways() const { return doorways_; }
  const std::vector<Locale>& locales() const { return locales_; }
  /// @throws std::out_of_range naming the unknown id and listing the known ones.
  const Locale& locale(const std::string& id) const;
  const Room& room(const std::string& id) const;
  const Doorway& doorway(const std::string& id) const;
  /// Opens or closes a door (a closed door is a surface across the opening). @throws std::out_of_range
  void setDoorOpen(const std::string& id, bool open);

  /// The specular threshold in force for a surface.
  double specularThreshold(const Surface& s) const;

  /**
   * @brief The nearest surface at least `sensor_height` high along a ray, within max_range.
   * Const and free of shared state: threads may cast rays into one world at once.
   * @param skip_surface a surface to ignore (the one a reflected ray leaves from), or -1.
   * @param through_windows a laser's ray: surfaces' glass stretches do not stop it.
   */
  bool castRay(const Vec2& origin, double angle, double max_range, double sensor_height, RayHit* hit,
               int skip_surface = -1, bool through_windows = false) const;

  /// Distance from p to the nearest surface at least `min_height` high (capped at `cap`).
  double clearance(const Vec2& p, double min_height, double cap = 5.0) const;

  /// Lower-left and upper-right corners of everything in the world.
  Vec2 boundsMin() const { return bounds_min_; }
  Vec2 boundsMax() const { return bounds_max_; }
  /// Human-readable notes about parts that were left out or accepted with a caveat.
  const std::vector<std::string>& warnings() const { return warnings_; }
  void addWarning(const std::string& note) { warnings_.push_back(note); }

private:
  struct Segment
  {
    Vec2 a, b;
    int surface;
    double along_at_a;
  };
  void build();
  void indexSegment(int k);

  std::vector<Surface> surfaces_;
  std::vector<Room> rooms_;
  std::vector<Doorway> doorways_;
  double door_locale_radius_;
  std::vector<Segment> segments_;
  std::vector<Locale> locales_;
  std::vector<std::string> warnings_;
  Vec2 bounds_min_, bounds_max_;
  // Uniform grid over the bounds: the segments touching each cell.
  double cell_ = 1.0;
  int cells_x_ = 0, cells_y_ = 0;
  std::vector<std::vector<int>> cell_segments_;
};

}  // namespace locale_world
