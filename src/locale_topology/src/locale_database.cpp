#include "locale_topology/locale_database.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace locale_topology
{
std::string toString(LocaleType type)
{
  return type == LocaleType::kDoor ? "door" : "room";
}

LocaleType localeTypeOf(const std::string& name)
{
  if (name == "door")
    return LocaleType::kDoor;
  if (name == "room")
    return LocaleType::kRoom;
  throw std::invalid_argument("a locale type is 'door' or 'room', not '" + name + "'");
}

std::string toString(RelationKind kind)
{
  return kind == RelationKind::kCorridor ? "corridor" : "entered_through";
}

RelationKind relationKindOf(const std::string& name)
{
  if (name == "corridor")
    return RelationKind::kCorridor;
  if (name == "entered_through")
    return RelationKind::kEnteredThrough;
  throw std::invalid_argument("a relation kind is 'corridor' or 'entered_through', not '" + name + "'");
}

std::string compassDirection(double dx, double dy)
{
  if (std::abs(dx) >= std::abs(dy))
    return dx >= 0.0 ? "east" : "west";
  return dy >= 0.0 ? "north" : "south";
}

UnknownLocale::UnknownLocale(const std::string& id) : std::invalid_argument("unknown locale '" + id + "'")
{
}

namespace
{
void checkRoute(const std::string& id, const std::vector<std::pair<double, double>>& route)
{
  for (const auto& p : route)
    if (!std::isfinite(p.first) || !std::isfinite(p.second))
      throw std::invalid_argument("locale '" + id + "': a route point must be two finite numbers");
}
}  // namespace

void LocaleDatabase::addLocale(Locale locale)
{
  if (locale.id.empty())
    throw std::invalid_argument("a locale needs an id");
  if (contains(locale.id))
    throw std::invalid_argument("locale '" + locale.id + "' already exists");
  if (locale.name.empty())
    locale.name = locale.id;
  if (locale.type == LocaleType::kDoor)
    locale.entered_through.clear();
  checkRoute(locale.id, locale.route);
  locales_.push_back(std::move(locale));
  reindex();
  const Locale& added = locales_.back();
  if (!added.entered_through.empty())
  {
    const std::string door = added.entered_through;
    try
    {
      relate(added.id, door, RelationKind::kEnteredThrough);
    }
    catch (const std::exception&)
    {
      locales_.pop_back();  // all or nothing
      reindex();
      throw std::invalid_argument("room '" + added.id + "' is entered through '" + door + "', which is not a door");
    }
  }
}

void LocaleDatabase::removeLocale(const std::string& id)
{
  const int i = indexOf(id);
  locales_.erase(locales_.begin() + i);
  relations_.erase(std::remove_if(relations_.begin(), relations_.end(),
                                  [&](const Relation& r) { return r.from == id || r.to == id; }),
                   relations_.end());
  for (Locale& l : locales_)
    if (l.entered_through == id)
      l.entered_through.clear();
  reindex();
}

void LocaleDatabase::renameLocale(const std::string& id, const std::string& new_name)
{
  if (new_name.empty())
    throw std::invalid_argument("locale '" + id + "': a name must not be empty");
  locales_[indexOf(id)].name = new_name;
}

void LocaleDatabase::setRoute(const std::string& id, std::vector<std::pair<double, double>> route)
{
  checkRoute(id, route);
  locales_[indexOf(id)].route = std::move(route);
}

void LocaleDatabase::retrainLocale(const std::string& id, std::vector<std::string> patterns, double rejection_distance)
{
  if (!(rejection_distance >= 0.0) || !std::isfinite(rejection_distance))
    throw std::invalid_argument("locale '" + id + "': the rejection distance must be finite and >= 0");
  Locale& l = locales_[indexOf(id)];
  l.patterns = std::move(patterns);
  l.rejection_distance = rejection_distance;
}

void LocaleDatabase::relate(const std::string& from, const std::string& to, RelationKind kind)
{
  const int a = indexOf(from), b = indexOf(to);
  if (a == b)
    throw std::invalid_argument("locale '" + from + "' cannot be related to itself");
  const Locale& la = locales_[a];
  const Locale& lb = locales_[b];
  if (kind == RelationKind::kCorridor && (la.type != LocaleType::kDoor || lb.type != LocaleType::kDoor))
    throw std::invalid_argument("a corridor relates two doors: '" + from + "' and '" + to + "' are not both doors");
  if (kind == RelationKind::kEnteredThrough && (la.type != LocaleType::kRoom || lb.type != LocaleType::kDoor))
    throw std::invalid_argument("'entered_through' relates a room to a door: '" + from + "' -> '" + to + "'");
  if (kind == RelationKind::kEnteredThrough)
  {
    locales_[a].entered_through = to;
    locales_[a].frame = lb.frame;  // a room uses the frame of the door it is entered through
  }
  Relation r{ from, to, kind, "", 0.0 };
  const double dx = locales_[b].frame.x - locales_[a].frame.x, dy = locales_[b].frame.y - locales_[a].frame.y;
  r.distance = std::hypot(dx, dy);
  if (kind == RelationKind::kCorridor)
  {  // along the corridor: the displacement projected on the wall, which the door frame's x axis follows
    const double ax = std::cos(la.frame.theta), ay = std::sin(la.frame.theta);
    const double along = dx * ax + dy * ay;
    r.direction = compassDirection(along * ax, along * ay);
  }
  relations_.erase(std::remove_if(relations_.begin(), relations_.end(),
                                  [&](const Relation& o) {
                                    return (o.from == from && o.to == to) || (o.from == to && o.to == from);
                                  }),
                   relations_.end());
  relations_.push_back(r);
}

const Locale& LocaleDatabase::locale(const std::string& id) const
{
  return locales_[indexOf(id)];
}

int LocaleDatabase::indexOf(const std::string& id) const
{
  const auto it = index_.find(id);
  if (it == index_.end())
    throw UnknownLocale(id);
  return it->second;
}

std::vector<std::string> LocaleDatabase::neighbours(const std::string& id) const
{
  indexOf(id);
  std::vector<std::string> out;
  for (const Relation& r : relations_)
  {
    if (r.from == id)
      out.push_back(r.to);
    else if (r.to == id)
      out.push_back(r.from);
  }
  return out;
}

std::string LocaleDatabase::roomOf(const std::string& door) const
{
  indexOf(door);
  for (const Relation& r : relations_)
    if (r.kind == RelationKind::kEnteredThrough && r.to == door)
      return r.from;
  return "";
}

void LocaleDatabase::reindex()
{
  index_.clear();
  for (size_t i = 0; i < locales_.size(); ++i)
    index_[locales_[i].id] = static_cast<int>(i);
}

std::vector<std::pair<int, int>> nearestDoorTree(const std::vector<std::pair<double, double>>& positions)
{
  const int n = static_cast<int>(positions.size());
  std::vector<std::pair<int, int>> edges;
  if (n < 2)
    return edges;
  std::vector<bool> in_tree(n, false);
  std::vector<double> best(n, std::numeric_limits<double>::infinity());
  std::vector<int> from(n, -1);
  best[0] = 0.0;
  for (int step = 0; step < n; ++step)
  {
    int next = -1;
    for (int i = 0; i < n; ++i)
      if (!in_tree[i] && (next < 0 || best[i] < best[next]))
        next = i;
    in_tree[next] = true;
    if (from[next] >= 0)
      edges.emplace_back(std::min(from[next], next), std::max(from[next], next));
    for (int i = 0; i < n; ++i)
    {
      const double d = std::hypot(positions[i].first - positions[next].first, positions[i].second - positions[next].second);
      if (!in_tree[i] && d < best[i])
      {
        best[i] = d;
        from[i] = next;
      }
    }
  }
  return edges;
}

}  // namespace locale_topology
