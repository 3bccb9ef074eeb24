#include "locale_world/world.h"

#include <algorithm>
#include <limits>
#include <set>
#include <sstream>

namespace locale_world
{
double Surface::intensityAt(double s) const
{
  for (const IntensityBand& band : bands)
    if (s >= band.from && s < band.to)
      return band.intensity;
  return intensity;
}

bool Surface::glassAt(double s) const
{
  for (const auto& w : windows)
    if (s >= w.first && s < w.second)
      return true;
  return false;
}

bool Locale::contains(const Vec2& p) const
{
  if (type == LocaleType::kDoor)
    return (p - frame.position()).norm() <= radius;
  return pointInPolygon(p, region);
}

World::World(std::string world_name, std::vector<Surface> surfaces, std::vector<Room> rooms,
             std::vector<Doorway> doorways, const WorldDefaults& world_defaults, double door_locale_radius)
  : name(std::move(world_name))
  , defaults(world_defaults)
  , surfaces_(std::move(surfaces))
  , rooms_(std::move(rooms))
  , doorways_(std::move(doorways))
  , door_locale_radius_(door_locale_radius)
{
  std::set<std::string> ids;
  for (const Surface& s : surfaces_)
  {
    if (s.points.size() < 2)
      throw std::invalid_argument("surface '" + s.id + "' needs at least two points");
    if (!(s.height > 0.0))
      throw std::invalid_argument("surface '" + s.id + "' needs a positive height");
    if (s.intensity < 0.0 || s.intensity > 1.0)
      throw std::invalid_argument("surface '" + s.id + "' intensity must be within 0..1");
    if (!s.id.empty() && !ids.insert("surface " + s.id).second)
      throw std::invalid_argument("surface id '" + s.id + "' is used twice");
  }
  for (const Room& r : rooms_)
  {
    if (!ids.insert("room " + r.id).second)
      throw std::invalid_argument("room id '" + r.id + "' is used twice");
    if (r.polygon.size() < 3)
      throw std::invalid_argument("room '" + r.id + "' needs a polygon of at least three points");
    if (polygonDiameter(r.polygon) > 20.0 + 1e-9)
      throw std::invalid_argument("room '" + r.id + "' is more than 20 m across: a locale must fit a 20 m grid");
    for (const std::string& d : r.doors)
      if (std::none_of(doorways_.begin(), doorways_.end(), [&](const Doorway& w) { return w.id == d; }))
        throw std::invalid_argument("room '" + r.id + "' lists unknown doorway '" + d + "'");
  }
  for (const Doorway& d : doorways_)
  {
    if (!ids.insert("doorway " + d.id).second)
      throw std::invalid_argument("doorway id '" + d.id + "' is used twice");
    if (!(d.width() > 0.3))
      throw std::invalid_argument("doorway '" + d.id + "' is narrower than 0.3 m");
    if (std::none_of(rooms_.begin(), rooms_.end(), [&](const Room& r) { return r.id == d.room; }))
      throw std::invalid_argument("doorway '" + d.id + "' opens into unknown room '" + d.room + "'");
  }
  build();
}

void World::build()
{
  // Closed doors stand in their opening as surfaces of their own.
  std::vector<Surface> all = surfaces_;
  for (const Doorway& d : doorways_)
    if (!d.open)
    {
      Surface door;
      door.id = "door_leaf_" + d.id;
      door.kind = "door";
      door.points = { d.a, d.b };
      door.height = defaults.door_height;
      door.intensity = 0.35;
      all.push_back(door);
    }
  surfaces_ = all;

  segments_.clear();
  bounds_min_ = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max() };
  bounds_max_ = { -std::numeric_limits<double>::max(), -std::numeric_limits<double>::max() };
  for (size_t k = 0; k < surfaces_.size(); ++k)
  {
    const Surface& s = surfaces_[k];
    double along = 0.0;
    const size_t n = s.points.size();
    for (size_t i = 0; i + 1 < n + (s.closed ? 1 : 0); ++i)
    {
      const Vec2& a = s.points[i];
      const Vec2& b = s.points[(i + 1) % n];
      segments_.push_back(Segment{ a, b, static_cast<int>(k), along });
      along += (b - a).norm();
    }
    for (const Vec2& p : s.points)
    {
      bounds_min_ = { std::min(bounds_min_.x, p.x), std::min(bounds_min_.y, p.y) };
      bounds_max_ = { std::max(bounds_max_.x, p.x), std::max(bounds_max_.y, p.y) };
    }
  }
  if (segments_.empty())
    bounds_min_ = bounds_max_ = Vec2{};
  bounds_min_ = bounds_min_ - Vec2{ 1.0, 1.0 };
  bounds_max_ = bounds_max_ + Vec2{ 1.0, 1.0 };
  cells_x_ = std::max(1, static_cast<int>(std::ceil((bounds_max_.x - bounds_min_.x) / cell_)));
  cells_y_ = std::max(1, static_cast<int>(std::ceil((bounds_max_.y - bounds_min_.y) / cell_)));
  cell_segments_.assign(static_cast<size_t>(cells_x_) * cells_y_, {});
  for (size_t k = 0; k < segments_.size(); ++k)
    indexSegment(static_cast<int>(k));

  locales_.clear();
  for (const Room& r : rooms_)
    for (const std::string& door_id : r.doors)
    {
      const Doorway& d = doorway(door_id);
      const Vec2 c = d.centre();
      Vec2 along = (d.b - d.a) * (1.0 / d.width());
      Vec2 into{ -along.y, along.x };
      if (!pointInPolygon(c + into * 0.3, r.polygon))
      {
        into = into * -1.0;
        along = along * -1.0;
      }
      if (!pointInPolygon(c + into * 0.3, r.polygon))
        throw std::invalid_argument("doorway '" + d.id + "' does not lie on the border of room '" + r.id + "'");
      // The frame's y axis points into the room, x along the doorway (right-handed).
      const Pose2D frame{ c.x, c.y, std::atan2(along.y, along.x) };
      // One doorway, one door locale, whichever rooms list it: the one it opens into (d.room) gives it.
      if (d.room == r.id)
      {
        Locale door_locale;
        door_locale.id = "door_" + d.id;
        door_locale.name = r.name + " door" + (r.doors.size() > 1 ? " " + d.id : "");
        door_locale.type = LocaleType::kDoor;
        door_locale.room = r.id;
        door_locale.doorway = d.id;
        door_locale.frame = frame;
        door_locale.radius = door_locale_radius_;
        locales_.push_back(door_locale);
      }
      if (door_id == r.doors.front())
      {
        Locale room_locale;
        room_locale.id = "room_" + r.id;
        room_locale.name = r.name;
        room_locale.type = LocaleType::kRoom;
        room_locale.room = r.id;
        room_locale.doorway = d.id;
        room_locale.frame = frame;
        room_locale.region = r.polygon;
        locales_.push_back(room_locale);
      }
    }
}

void World::indexSegment(int k)
{
  const Segment& s = segments_[k];
  // Walk the segment in steps shorter than a cell, marking every cell it passes (conservative).
  const double length = (s.b - s.a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / (cell_ * 0.25))));
  for (int i = 0; i <= steps; ++i)
  {
    const Vec2 p = s.a + (s.b - s.a) * (static_cast<double>(i) / steps);
    for (double dx : { -1e-6, 1e-6 })
      for (double dy : { -1e-6, 1e-6 })
      {
        const int cx = std::clamp(static_cast<int>((p.x + dx - bounds_min_.x) / cell_), 0, cells_x_ - 1);
        const int cy = std::clamp(static_cast<int>((p.y + dy - bounds_min_.y) / cell_), 0, cells_y_ - 1);
        auto& list = cell_segments_[static_cast<size_t>(cy) * cells_x_ + cx];
        if (list.empty() || list.back() != k)  // segments are indexed in order: no duplicates
          list.push_back(k);
      }
  }
}

double World::specularThreshold(const Surface& s) const
{
  if (s.specular_threshold > 0.0)
    return s.specular_threshold;
  return s.smooth ? defaults.smooth_specular_threshold : defaults.rough_specular_threshold;
}

bool World::castRay(const Vec2& origin, double angle, double max_range, double sensor_height, RayHit* hit,
                    int skip_surface, bool through_windows) const
{
  const Vec2 dir = direction(angle);
  double best = max_range;
  int best_segment = -1;
  auto test_cell = [&](int cx, int cy) {
    for (int k : cell_segments_[static_cast<size_t>(cy) * cells_x_ + cx])
    {
      const Segment& s = segments_[k];
      if (s.surface == skip_surface || surfaces_[s.surface].height < sensor_height)
        continue;
      const double t = raySegment(origin, dir, s.a, s.b);
      if (t >= 0.0 && t < best)
      {
        if (through_windows && !surfaces_[s.surface].windows.empty() &&
            surfaces_[s.surface].glassAt(s.along_at_a + (origin + dir * t - s.a).norm()))
          continue;
        best = t;
        best_segment = k;
      }
    }
  };
  // Amanatides-Woo walk through the cells the ray crosses, stopping once the best hit is closer
  // than the next cell boundary.
  double px = (origin.x - bounds_min_.x) / cell_, py = (origin.y - bounds_min_.y) / cell_;
  int cx = static_cast<int>(std::floor(px)), cy = static_cast<int>(std::floor(py));
  const int step_x = dir.x > 0 ? 1 : -1, step_y = dir.y > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double delta_x = dir.x != 0 ? std::abs(cell_ / dir.x) : inf;
  const double delta_y = dir.y != 0 ? std::abs(cell_ / dir.y) : inf;
  double next_x = dir.x != 0 ? ((dir.x > 0 ? (cx + 1 - px) : (px - cx)) * cell_) / std::abs(dir.x) : inf;
  double next_y = dir.y != 0 ? ((dir.y > 0 ? (cy + 1 - py) : (py - cy)) * cell_) / std::abs(dir.y) : inf;
  double travelled = 0.0;
  while (travelled <= best)
  {
    if (cx >= 0 && cy >= 0 && cx < cells_x_ && cy < cells_y_)
      test_cell(cx, cy);
    else if ((cx < 0 && step_x < 0) || (cy < 0 && step_y < 0) || (cx >= cells_x_ && step_x > 0) ||
             (cy >= cells_y_ && step_y > 0))
      break;  // left the world for good
    if (next_x < next_y)
    {
      travelled = next_x;
      next_x += delta_x;
      cx += step_x;
    }
    else
    {
      travelled = next_y;
      next_y += delta_y;
      cy += step_y;
    }
    if (travelled > max_range)
      break;
  }
  if (best_segment < 0)
    return false;
  const Segment& s = segments_[best_segment];
  const Vec2 e = (s.b - s.a) * (1.0 / (s.b - s.a).norm());
  Vec2 normal{ -e.y, e.x };
  if (normal.dot(dir) > 0)
    normal = normal * -1.0;
  hit->distance = best;
  hit->surface = s.surface;
  hit->point = origin + dir * best;
  hit->along = s.along_at_a + (hit->point - s.a).norm();
  hit->normal = normal;
  hit->incidence = std::acos(std::min(1.0, std::abs(dir.dot(normal))));
  return true;
}

double World::clearance(const Vec2& p, double min_height, double cap) const
{
  double best = cap;
  const int r = static_cast<int>(std::ceil(cap / cell_));
  const int cx = static_cast<int>(std::floor((p.x - bounds_min_.x) / cell_));
  const int cy = static_cast<int>(std::floor((p.y - bounds_min_.y) / cell_));
  for (int y = std::max(0, cy - r); y <= std::min(cells_y_ - 1, cy + r); ++y)
    for (int x = std::max(0, cx - r); x <= std::min(cells_x_ - 1, cx + r); ++x)
      for (int k : cell_segments_[static_cast<size_t>(y) * cells_x_ + x])
      {
        const Segment& s = segments_[k];
        if (surfaces_[s.surface].height >= min_height)
          best = std::min(best, pointSegmentDistance(p, s.a, s.b));
      }
  return best;
}

template <class T>
static const T& findById(const std::vector<T>& items, const std::string& id, const char* what)
{
  for (const T& item : items)
    if (item.id == id)
      return item;
  std::ostringstream known;
  for (size_t i = 0; i < items.size() && i < 40; ++i)
    known << (i ? ", " : "") << items[i].id;
  throw std::out_of_range(std::string("unknown ") + what + " '" + id + "' (known: " + known.str() + ")");
}

const Locale& World::locale(const std::string& id) const
{
  return findById(locales_, id, "locale");
}
const Room& World::room(const std::string& id) const
{
  return findById(rooms_, id, "room");
}
const Doorway& World::doorway(const std::string& id) const
{
  return findById(doorways_, id, "doorway");
}

void World::setDoorOpen(const std::string& id, bool open)
{
  for (Doorway& d : doorways_)
    if (d.id == id)
    {
      if (d.open == open)
        return;
      d.open = open;
      // Drop the door leaves the last build added, then rebuild.
      surfaces_.erase(std::remove_if(surfaces_.begin(), surfaces_.end(),
                                     [](const Surface& s) { return s.id.rfind("door_leaf_", 0) == 0; }),
                      surfaces_.end());
      build();
      return;
    }
  doorway(id);  // throws, naming the id
}

}  // namespace locale_world
