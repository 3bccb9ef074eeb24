#include "locale_sim/exploration.h"

#include <algorithm>
#include <deque>
#include <functional>
#include <random>
#include <stdexcept>

namespace locale_sim
{
namespace
{
constexpr double kFurnitureHeight = 0.05;  // the robot avoids everything taller than this

bool freeAt(const World& world, const Vec2& p, double clearance)
{
  return world.clearance(p, kFurnitureHeight, clearance + 0.1) >= clearance;
}

bool freeLeg(const World& world, const Vec2& a, const Vec2& b, double clearance)
{
  const double length = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / 0.1)));
  for (int i = 0; i <= steps; ++i)
    if (!freeAt(world, a + (b - a) * (static_cast<double>(i) / steps), clearance))
      return false;
  return true;
}

/// FNV-1a: a string hash that is the same on every platform (std::hash need not be).
uint32_t stableHash(const std::string& text)
{
  uint32_t h = 2166136261u;
  for (unsigned char ch : text)
    h = (h ^ ch) * 16777619u;
  return h;
}

double uniform(std::mt19937_64& rng, double lo, double hi)
{
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/**
 * Free points 0.4 m apart over a locale and its surroundings, joined where the straight leg between
 * neighbours is free: shortest lattice paths get the robot around furniture to every waypoint.
 */
class Lattice
{
public:
  Lattice(const World& world, const Vec2& lo, const Vec2& hi, double clearance,
          const std::function<bool(const Vec2&)>& inside)
    : world_(world), lo_(lo), clearance_(clearance)
  {
    nx_ = std::max(1, static_cast<int>((hi.x - lo.x) / kSpacing) + 1);
    ny_ = std::max(1, static_cast<int>((hi.y - lo.y) / kSpacing) + 1);
    free_.assign(static_cast<size_t>(nx_) * ny_, false);
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i)
      {
        const Vec2 p = point(i, j);
        free_[index(i, j)] = inside(p) && freeAt(world_, p, clearance_);
      }
  }

  /// A drivable path from a to b (a excluded, b included), or empty if there is none.
  std::vector<Vec2> path(const Vec2& a, const Vec2& b) const
  {
    if (freeLeg(world_, a, b, clearance_))
      return { b };
    const int start = nearest(a), goal = nearest(b);
    if (start < 0 || goal < 0)
      return {};
    std::vector<int> parent(free_.size(), -1);
    std::deque<int> queue{ start };
    parent[start] = start;
    while (!queue.empty() && parent[goal] < 0)
    {
      const int c = queue.front();
      queue.pop_front();
      const int ci = c % nx_, cj = c / nx_;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di)
        {
          const int i = ci + di, j = cj + dj;
          if ((di || dj) && i >= 0 && j >= 0 && i < nx_ && j < ny_ && free_[index(i, j)] &&
              parent[index(i, j)] < 0 && freeLeg(world_, point(ci, cj), point(i, j), clearance_))
          {
            parent[index(i, j)] = c;
            queue.push_back(index(i, j));
          }
        }
    }
    if (parent[goal] < 0)
      return {};
    std::vector<Vec2> nodes;
    for (int c = goal; c != start; c = parent[c])
      nodes.push_back(point(c % nx_, c / nx_));
    nodes.push_back(point(start % nx_, start / nx_));
    std::reverse(nodes.begin(), nodes.end());
    if (freeLeg(world_, nodes.back(), b, clearance_))
      nodes.push_back(b);
    // String pulling: skip every node the robot can drive past in a straight line.
    std::vector<Vec2> out;
    Vec2 at = a;
    size_t k = 0;
    while (k < nodes.size())
    {
      size_t far = k;
      for (size_t m = nodes.size() - 1; m > k; --m)
        if (freeLeg(world_, at, nodes[m], clearance_))
        {
          far = m;
          break;
        }
      if (!freeLeg(world_, at, nodes[far], clearance_) && !out.empty())
        return {};
      out.push_back(nodes[far]);
      at = nodes[far];
      k = far + 1;
    }
    return out;
  }

private:
  static constexpr double kSpacing = 0.4;
  size_t index(int i, int j) const { return static_cast<size_t>(j) * nx_ + i; }
  Vec2 point(int i, int j) const { return { lo_.x + i * kSpacing, lo_.y + j * kSpacing }; }
  int nearest(const Vec2& p) const
  {
    int best = -1;
    double best_d = 1e9;
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i)
        if (free_[index(i, j)])
        {
          const double d = (point(i, j) - p).norm();
          if (d < best_d && freeLeg(world_, p, point(i, j), clearance_ * 0.9))
          {
            best_d = d;
            best = static_cast<int>(index(i, j));
          }
        }
    return best;
  }

  const World& world_;
  Vec2 lo_;
  double clearance_;
  int nx_ = 0, ny_ = 0;
  std::vector<bool> free_;
};

/// Joins the waypoints with lattice paths; waypoints the robot cannot reach are left out.
std::vector<Vec2> drivable(const World& world, const Lattice& lattice, const Vec2& start,
                           const std::vector<Vec2>& candidates, double clearance)
{
  std::vector<Vec2> route;
  Vec2 at = start;
  for (const Vec2& p : candidates)
  {
    if (!freeAt(world, p, clearance))
      continue;
    const std::vector<Vec2> leg = lattice.path(at, p);
    if (leg.empty())
      continue;
    route.insert(route.end(), leg.begin(), leg.end());
    at = p;
  }
  return route;
}

/// A lattice over the disc of radius r about a centre (a doorway's region and its surroundings).
Lattice discLattice(const World& world, const Vec2& centre, double r, double clearance)
{
  return Lattice(world, centre - Vec2{ r, r }, centre + Vec2{ r, r }, clearance,
                 [&](const Vec2& p) { return (p - centre).norm() <= r; });
}

/// The corners of the box around a set of points, grown to hold `lo` and `hi` as given.
void growBox(const std::vector<Vec2>& points, Vec2* lo, Vec2* hi)
{
  for (const Vec2& p : points)
  {
    *lo = { std::min(lo->x, p.x), std::min(lo->y, p.y) };
    *hi = { std::max(hi->x, p.x), std::max(hi->y, p.y) };
  }
}

std::vector<Vec2> roomLoop(const World& world, const Locale& locale, const Vec2& start, std::mt19937_64& rng,
                           double clearance)
{
  // Free points of the room on a 0.5 m lattice.
  Vec2 lo{ 1e9, 1e9 }, hi{ -1e9, -1e9 }, centre;
  growBox(locale.region, &lo, &hi);
  for (const Vec2& p : locale.region)
    centre = centre + p * (1.0 / locale.region.size());
  std::vector<Vec2> free;
  for (double x = lo.x + 0.25; x < hi.x; x += 0.5)
    for (double y = lo.y + 0.25; y < hi.y; y += 0.5)
      if (locale.contains({ x, y }) && freeAt(world, { x, y }, clearance))
        free.push_back({ x, y });
  if (free.size() < 3)
    throw std::runtime_error("locale '" + locale.id + "' has too little free space to explore");
  // One or two loops through a random handful of points, around the room's centre.
  const int loops = std::uniform_int_distribution<int>(1, 2)(rng);
  const bool clockwise = std::uniform_int_distribution<int>(0, 1)(rng) == 1;
  std::vector<Vec2> candidates;
  for (int loop = 0; loop < loops; ++loop)
  {
    std::vector<Vec2> pick = free;
    std::shuffle(pick.begin(), pick.end(), rng);
    pick.resize(std::min<size_t>(pick.size(), std::uniform_int_distribution<int>(5, 9)(rng)));
    const double phase = std::atan2(start.y - centre.y, start.x - centre.x);
    auto angle = [&](const Vec2& p) {
      double a = std::atan2(p.y - centre.y, p.x - centre.x) - phase;
      a = std::fmod(a + 4 * M_PI, 2 * M_PI);
      return clockwise ? 2 * M_PI - a : a;
    };
    std::sort(pick.begin(), pick.end(), [&](const Vec2& a, const Vec2& b) { return angle(a) < angle(b); });
    candidates.insert(candidates.end(), pick.begin(), pick.end());
  }
  candidates.push_back(start);  // back to the door
  const Lattice lattice(world, lo, hi, clearance, [&](const Vec2& p) { return locale.contains(p); });
  return drivable(world, lattice, start, candidates, clearance);
}
/// m from the doorway along -y (the corridor side) to the corridor's middle: where clearance peaks.
double corridorOffset(const World& world, const std::function<Vec2(double, double)>& at)
{
  double best_y = 1.2, best = -1.0;
  for (double y = 0.6; y <= 3.0 + 1e-9; y += 0.1)
  {
    const double c = world.clearance(at(0.0, -y), kFurnitureHeight, 3.0);
    if (c > best + 1e-6)
    {
      best = c;
      best_y = y;
    }
    else if (c < best - 0.3)
      break;  // past the middle, into the far wall
  }
  return best_y;
}

/// Inside the building (walls all around), free, and not inside furniture: where a route may go from the
/// corridor. A point beyond the outer walls is far from every surface, so clearance alone would take it.
bool indoorsFree(const World& world, const Vec2& p, double clearance)
{
  if (!freeAt(world, p, clearance))
    return false;
  for (int k = 0; k < 8; ++k)
  {
    locale_world::RayHit hit;
    if (!world.castRay(p, k * M_PI / 4, 100.0, kFurnitureHeight, &hit))
      return false;
  }
  return true;
}

/// Inside the footprint of a closed surface (a table, a cabinet): far from its edges, yet not free.
bool insideFurniture(const World& world, const Vec2& p)
{
  for (const auto& s : world.surfaces())
    if (s.closed && s.height >= kFurnitureHeight && locale_world::pointInPolygon(p, s.points))
      return true;
  return false;
}

/// Free points of a room (0.5 m lattice) from `near` to `far` metres deep into it (y in the room's frame).
std::vector<Vec2> roomPointsAt(const World& world, const Locale& locale, double near, double far, double clearance)
{
  Vec2 lo{ 1e9, 1e9 }, hi{ -1e9, -1e9 };
  growBox(locale.region, &lo, &hi);
  const Pose2D to_frame = locale.frame.inverse();
  std::vector<Vec2> points;
  for (double x = lo.x + 0.25; x < hi.x; x += 0.5)
    for (double y = lo.y + 0.25; y < hi.y; y += 0.5)
    {
      const Vec2 p{ x, y };
      const double depth = to_frame.compose(Pose2D{ x, y, 0.0 }).y;
      if (depth >= near && depth <= far && locale.contains(p) && freeAt(world, p, clearance) &&
          !insideFurniture(world, p))
        points.push_back(p);
    }
  return points;
}

/// The heading from a to b.
double headingTo(const Vec2& a, const Vec2& b)
{
  return std::atan2(b.y - a.y, b.x - a.x);
}

/// Where a route (start, then waypoints) passes nearest a point, and its direction of travel there.
Pose2D nearestOnRoute(const Vec2& start, const std::vector<Vec2>& waypoints, const Vec2& point)
{
  Pose2D best{ start.x, start.y, waypoints.empty() ? 0.0 : headingTo(start, waypoints.front()) };
  double best_d = (start - point).norm();
  Vec2 a = start;
  for (const Vec2& b : waypoints)
  {
    const Vec2 ab = b - a;
    const double length2 = ab.dot(ab);
    if (length2 > 1e-12)
    {
      const double t = std::clamp((point - a).dot(ab) / length2, 0.0, 1.0);
      const Vec2 q = a + ab * t;
      if ((q - point).norm() < best_d - 1e-9)
      {
        best_d = (q - point).norm();
        best = { q.x, q.y, headingTo(a, b) };
      }
    }
    a = b;
  }
  return best;
}
}  // namespace

const char* visitStyleName(VisitStyle style)
{
  switch (style)
  {
    case VisitStyle::kExplore:
      return "explore";
    case VisitStyle::kPartial:
      return "partial";
    case VisitStyle::kPass:
      return "pass";
    case VisitStyle::kCorridor:
      return "corridor";
  }
  return "?";
}

VisitStyle visitStyleFromName(const std::string& name)
{
  for (VisitStyle s : { VisitStyle::kExplore, VisitStyle::kPartial, VisitStyle::kPass, VisitStyle::kCorridor })
    if (name == visitStyleName(s))
      return s;
  throw std::invalid_argument("unknown visit style '" + name + "' (known: explore, partial, pass, corridor)");
}

void ExplorationOptions::validate() const
{
  if (room_visit != VisitStyle::kExplore && room_visit != VisitStyle::kPartial)
    throw std::invalid_argument(std::string("a room cannot be visited by '") + visitStyleName(room_visit) +
                                "' (explore or partial)");
  if (door_visit == VisitStyle::kPartial)
    throw std::invalid_argument("a doorway cannot be visited by 'partial' (explore, pass or corridor)");
  if (!(partial_depth_min > 0.0 && partial_depth_max >= partial_depth_min))
    throw std::invalid_argument("partial visits need 0 < partial_depth_min <= partial_depth_max");
  if (!(path_frame_offset >= 0.0 && path_frame_heading >= 0.0))
    throw std::invalid_argument("path_frame_offset and path_frame_heading must be >= 0");
}

ExplorationPlan planExploration(const World& world, const Locale& locale, int run, uint64_t seed,
                                const ExplorationOptions& options)
{
  // One stream per (seed, locale, run): runs are independent of the order they are built in.
  std::seed_seq seq{ static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32), static_cast<uint32_t>(run),
                     stableHash(locale.id) };
  std::mt19937_64 rng(seq);
  const Pose2D& frame = locale.frame;  // y into the room
  ExplorationPlan plan;
  plan.speed = uniform(rng, options.speed_min, options.speed_max);
  plan.turn_rate = uniform(rng, 0.5, 1.0);
  const double c = options.clearance;
  auto at = [&](double x, double y) { return frame.compose(Pose2D{ x, y, 0.0 }).position(); };

  options.validate();
  const bool even_run = run % 2 == 0;
  if (locale.type == LocaleType::kRoom && options.room_visit == VisitStyle::kPartial)
  {
    // In from the corridor, to one or two points a few metres in, and back out past the doorway.
    const double rc = std::max(c, options.room_clearance);
    const double side = std::uniform_int_distribution<int>(0, 1)(rng) ? 1.0 : -1.0;
    const double corridor = corridorOffset(world, at);
    Vec2 start = at(side * uniform(rng, 0.3, 1.5), -corridor);
    if (!indoorsFree(world, start, c))
      start = at(0.0, -corridor);
    const Vec2 entry = at(0.0, -0.7);
    plan.start = { start.x, start.y, headingTo(start, entry) };
    const double depth = uniform(rng, options.partial_depth_min, options.partial_depth_max);
    std::vector<Vec2> reach = roomPointsAt(world, locale, std::max(1.2, depth - 0.75), depth + 0.75, rc);
    if (reach.empty())
      reach = roomPointsAt(world, locale, 1.2, depth + 0.75, c);
    std::shuffle(reach.begin(), reach.end(), rng);
    reach.resize(std::min<size_t>(reach.size(), std::uniform_int_distribution<int>(1, 2)(rng)));
    const double out_side = std::uniform_int_distribution<int>(0, 1)(rng) ? 1.0 : -1.0;
    std::vector<Vec2> candidates{ entry, at(0.0, 0.7) };
    candidates.insert(candidates.end(), reach.begin(), reach.end());
    Vec2 exit = at(out_side * uniform(rng, 0.8, 2.2), -corridor);
    if (!indoorsFree(world, exit, c))
      exit = at(-out_side * 0.8, -corridor);
    candidates.insert(candidates.end(), { at(0.0, 0.7), entry, exit });
    Vec2 lo = frame.position() - Vec2{ 3.0, 3.0 }, hi = frame.position() + Vec2{ 3.0, 3.0 };
    growBox(locale.region, &lo, &hi);
    const Vec2 door = frame.position();
    const Lattice lattice(world, lo, hi, c,
                          [&](const Vec2& p) { return locale.contains(p) || (p - door).norm() <= 3.0; });
    plan.waypoints = drivable(world, lattice, start, candidates, c);
  }
  else if (locale.type == LocaleType::kDoor && options.door_visit == VisitStyle::kPass)
  {
    // Straight through the doorway: into the room on even runs, out of it on odd runs.
    const double corridor = corridorOffset(world, at);
    const double side = std::uniform_int_distribution<int>(0, 1)(rng) ? 1.0 : -1.0;
    Vec2 outside = at(side * uniform(rng, 0.5, 2.5), -corridor);
    if (!indoorsFree(world, outside, c))
      outside = at(0.0, -corridor);
    // A free point about door_depth into the room (the room of the doorway: Locale::room).
    const double depth = options.door_depth + uniform(rng, -0.4, 0.4);
    Vec2 inside = at(0.0, 0.9);
    const auto room = std::find_if(world.locales().begin(), world.locales().end(), [&](const Locale& l) {
      return l.type == LocaleType::kRoom && l.room == locale.room;
    });
    if (room != world.locales().end())
    {
      // Within the doorway's region (its lattice's reach).
      const auto near_door = [&](double near, double far) {
        std::vector<Vec2> points = roomPointsAt(world, *room, near, far, c);
        points.erase(std::remove_if(points.begin(), points.end(),
                                    [&](const Vec2& p) { return (p - frame.position()).norm() > locale.radius; }),
                     points.end());
        return points;
      };
      std::vector<Vec2> reach = near_door(depth - 0.5, depth + 0.5);
      if (reach.empty())
        reach = near_door(1.2, depth + 0.5);
      // Nearest the doorway's axis first: a pass goes through, not sideways.
      const Pose2D to_frame = frame.inverse();
      const auto off_axis = [&](const Vec2& p) { return std::abs(to_frame.compose(Pose2D{ p.x, p.y, 0.0 }).x); };
      std::sort(reach.begin(), reach.end(), [&](const Vec2& a, const Vec2& b) { return off_axis(a) < off_axis(b); });
      if (!reach.empty())
        inside = reach[std::uniform_int_distribution<size_t>(0, std::min<size_t>(reach.size(), 3) - 1)(rng)];
    }
    const Vec2 from = even_run ? outside : inside, to = even_run ? inside : outside;
    const Vec2 near = even_run ? at(0.0, -0.7) : at(0.0, 0.7), far = even_run ? at(0.0, 0.7) : at(0.0, -0.7);
    plan.start = { from.x, from.y, headingTo(from, near) };
    const Lattice lattice = discLattice(world, frame.position(), locale.radius + 0.5, c);
    plan.waypoints = drivable(world, lattice, from, { near, far, to }, c);
  }
  else if (locale.type == LocaleType::kDoor && options.door_visit == VisitStyle::kCorridor)
  {
    // Along the corridor past the doorway, eastward in the frame on even runs, westward on odd ones.
    const double corridor = corridorOffset(world, at);
    const double way = even_run ? 1.0 : -1.0;
    const double reach = locale.radius + uniform(rng, -0.5, 0.0);
    const double lane = corridor + uniform(rng, -0.2, 0.2);
    // Ends beyond the building's end or in the way are brought nearer the doorway.
    double from_reach = reach, to_reach = reach;
    while (from_reach > 1.0 && !indoorsFree(world, at(-way * from_reach, -lane), c))
      from_reach -= 0.25;
    while (to_reach > 1.0 && !indoorsFree(world, at(way * to_reach, -lane), c))
      to_reach -= 0.25;
    const Vec2 from = at(-way * from_reach, -lane), to = at(way * to_reach, -lane);
    plan.start = { from.x, from.y, headingTo(from, at(0.0, -lane)) };
    const Lattice lattice = discLattice(world, frame.position(), locale.radius + 1.0, c);
    plan.waypoints = drivable(world, lattice, from, { at(0.0, -lane), to }, c);
  }
  else if (locale.type == LocaleType::kRoom)
  {
    Vec2 start = at(uniform(rng, -0.15, 0.15), uniform(rng, 0.6, 0.9));
    if (!freeAt(world, start, c))
      start = at(0.0, 0.75);
    plan.start = { start.x, start.y, locale_core::normalizeAngle(frame.theta + M_PI / 2 + uniform(rng, -0.35, 0.35)) };
    try
    {
      plan.waypoints = roomLoop(world, locale, start, rng, std::max(c, options.room_clearance));
    }
    catch (const std::runtime_error&)
    {
      plan.waypoints.clear();
    }
    if (plan.waypoints.size() < 2)  // too cramped for the wider clearance
      plan.waypoints = roomLoop(world, locale, start, rng, c);
  }
  else
  {
    // From the corridor, through the doorway, door_depth into the room, back out elsewhere.
    const double side = std::uniform_int_distribution<int>(0, 1)(rng) ? 1.0 : -1.0;
    Vec2 start = at(side * uniform(rng, 1.0, 2.2), -uniform(rng, 0.9, 1.4));
    if (!freeAt(world, start, c))
      start = at(side * 1.0, -1.2);
    plan.start = { start.x, start.y, locale_core::normalizeAngle(frame.theta + (side > 0 ? M_PI : 0.0) +
                                                          uniform(rng, -0.3, 0.3)) };
    double depth = options.door_depth + uniform(rng, -0.2, 0.2);
    Vec2 inside = at(uniform(rng, -0.5, 0.5), depth);
    while (depth > 0.9 && !freeAt(world, inside, c))
      inside = at(0.0, depth -= 0.2);
    const double out_side = std::uniform_int_distribution<int>(0, 1)(rng) ? 1.0 : -1.0;
    const std::vector<Vec2> candidates{ at(side * 0.3, -1.1), at(0.0, -0.7), at(0.0, 0.7), inside,
                                        at(uniform(rng, -0.4, 0.4), std::min(depth, 1.4)), at(0.0, 0.7),
                                        at(0.0, -0.7), at(out_side * uniform(rng, 0.8, 2.2), -uniform(rng, 0.9, 1.4)) };
    const Lattice lattice = discLattice(world, frame.position(), locale.radius + 0.5, c);
    plan.waypoints = drivable(world, lattice, start, candidates, c);
  }
  if (plan.waypoints.size() < 2)
    throw std::runtime_error("locale '" + locale.id + "' run " + std::to_string(run) +
                             ": no collision-free path (clearance " + std::to_string(c) + " m)");
  if (options.frame_from_path)
  {
    const Pose2D passing = nearestOnRoute(plan.start.position(), plan.waypoints, frame.position());
    const auto noise = [&](double sigma) {
      return sigma > 0.0 ? std::normal_distribution<double>(0.0, sigma)(rng) : 0.0;
    };
    const double dx = noise(options.path_frame_offset), dy = noise(options.path_frame_offset);
    plan.map_frame = { passing.x + dx, passing.y + dy,
                       locale_core::normalizeAngle(passing.theta - M_PI / 2 + noise(options.path_frame_heading)) };
    plan.map_error = frame.inverse().compose(plan.map_frame);
    return plan;
  }
  // The run's map frame: the locale frame as the robot perceived the doorway this time.
  const double radius = options.map_offset_max * std::sqrt(uniform(rng, 0.0, 1.0));
  const double bearing = uniform(rng, -M_PI, M_PI);
  plan.map_error = { radius * std::cos(bearing), radius * std::sin(bearing),
                     uniform(rng, -options.map_heading_max, options.map_heading_max) };
  plan.map_frame = frame.compose(plan.map_error);
  return plan;
}

WaypointFollower::WaypointFollower(const ExplorationPlan& plan, double max_duration)
  : plan_(plan), max_duration_(max_duration)
{
}

void WaypointFollower::command(double time, const Pose2D& truth, bool blocked, double* speed, double* turn_rate)
{
  *speed = *turn_rate = 0.0;
  if (started_)
    path_length_ += (truth.position() - last_.position()).norm();
  started_ = true;
  last_ = truth;
  if (done_)
    return;
  if (time > max_duration_)
  {
    done_ = true;
    done_time_ = time;
    return;
  }
  // A waypoint the robot cannot reach (pressed against something for 2 s) is given up.
  if (blocked)
  {
    if (blocked_since_ < 0)
      blocked_since_ = time;
    else if (time - blocked_since_ > 2.0)
    {
      ++next_;
      blocked_since_ = -1.0;
    }
  }
  else
    blocked_since_ = -1.0;
  while (next_ < plan_.waypoints.size() && (plan_.waypoints[next_] - truth.position()).norm() < 0.15)
    ++next_;
  if (next_ >= plan_.waypoints.size())
  {
    done_ = true;
    done_time_ = time;
    return;
  }
  const Vec2 to = plan_.waypoints[next_] - truth.position();
  const double error = locale_core::normalizeAngle(std::atan2(to.y, to.x) - truth.theta);
  *turn_rate = std::clamp(2.0 * error, -plan_.turn_rate, plan_.turn_rate);
  if (std::abs(error) < 0.3)
    *speed = std::min(plan_.speed, 0.8 * to.norm() + 0.05) * (1.0 - std::abs(error) / 0.6);
}

}  // namespace locale_sim
