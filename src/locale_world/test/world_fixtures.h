// Small worlds built in code for the simulator tests.
#pragma once

#include "locale_world/world.h"

#include <utility>

namespace locale_world
{
namespace fixtures
{
/// A rectangular wall loop from (x0, y0) to (x1, y1).
inline Surface box(const std::string& id, double x0, double y0, double x1, double y1, double height = 2.5,
                   const std::string& kind = "wall")
{
  Surface s;
  s.id = id;
  s.kind = kind;
  s.points = { { x0, y0 }, { x1, y0 }, { x1, y1 }, { x0, y1 } };
  s.closed = true;
  s.height = height;
  return s;
}

/// An open wall polyline through `points`.
inline Surface wall(const std::string& id, std::vector<Vec2> points)
{
  Surface s;
  s.id = id;
  s.points = std::move(points);
  return s;
}

/// A 10 m x 6 m room with one doorway in its south wall, nothing else.
inline World emptyRoom(std::vector<Surface> extra = {})
{
  std::vector<Surface> surfaces{ wall("south_west", { { 0, 0 }, { 4.5, 0 } }),
                                 wall("south_east", { { 5.5, 0 }, { 10, 0 } }),
                                 wall("rest", { { 10, 0 }, { 10, 6 }, { 0, 6 }, { 0, 0 } }) };
  surfaces.insert(surfaces.end(), extra.begin(), extra.end());
  Room room{ "r1", "Room 1", { { 0, 0 }, { 10, 0 }, { 10, 6 }, { 0, 6 } }, { "d1" } };
  Doorway door{ "d1", { 4.5, 0 }, { 5.5, 0 }, "r1", true };
  return World("test room", surfaces, { room }, { door });
}
}  // namespace fixtures
}  // namespace locale_world
