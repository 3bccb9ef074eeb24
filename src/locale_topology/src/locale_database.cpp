#include "locale_topology/locale_database.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

#include "locale_core/atomic_file.h"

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

namespace
{
RelationKind relationKindOf(const std::string& name)
{
  if (name == "corridor")
    return RelationKind::kCorridor;
  if (name == "entered_through")
    return RelationKind::kEnteredThrough;
  throw std::invalid_argument("a relation kind is 'corridor' or 'entered_through', not '" + name + "'");
}
}  // namespace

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

namespace
{
template <typename T>
T field(const YAML::Node& node, const std::string& key, const std::string& where)
{
  const YAML::Node value = node[key];
  if (!value)
    throw DatabaseError(where + ": missing '" + key + "'");
  try
  {
    return value.as<T>();
  }
  catch (const YAML::Exception&)
  {
    throw DatabaseError(where + ": '" + key + "' (line " + std::to_string(value.Mark().line + 1) +
                        ") has the wrong type");
  }
}

bool fileExists(const std::string& path)
{
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}
}  // namespace

LocaleDatabase loadDatabase(const std::string& path)
{
  if (!fileExists(path))
    throw DatabaseError("locale database " + path + ": no such file");
  YAML::Node root;
  try
  {
    root = YAML::LoadFile(path);
  }
  catch (const YAML::Exception& e)
  {
    throw DatabaseError("locale database " + path + ": not valid YAML at line " + std::to_string(e.mark.line + 1) +
                        ": " + e.msg);
  }
  const std::string where = "locale database " + path;
  if (!root.IsMap())
    throw DatabaseError(where + ": the top level must be a map");
  const int version = field<int>(root, "format_version", where);
  if (version > LocaleDatabase::kFormatVersion)
    throw DatabaseError(where + ": format_version " + std::to_string(version) + " is newer than this software's " +
                        std::to_string(LocaleDatabase::kFormatVersion) + "; refusing to read it");
  if (version < 1)
    throw DatabaseError(where + ": format_version " + std::to_string(version) + " is not valid");
  LocaleDatabase db;
  db.name = root["name"] ? field<std::string>(root, "name", where) : "";
  const YAML::Node locales = root["locales"];
  if (!locales || !locales.IsSequence())
    throw DatabaseError(where + ": 'locales' must be a list");
  std::vector<std::pair<std::string, std::string>> entered;  // related after all locales exist
  for (size_t i = 0; i < locales.size(); ++i)
  {
    const YAML::Node n = locales[i];
    const std::string at = where + ", locale " + std::to_string(i + 1) + " (line " +
                           std::to_string(n.Mark().line + 1) + ")";
    Locale l;
    l.id = field<std::string>(n, "id", at);
    l.name = n["name"] ? field<std::string>(n, "name", at) : l.id;
    try
    {
      l.type = localeTypeOf(field<std::string>(n, "type", at));
    }
    catch (const std::invalid_argument& e)
    {
      throw DatabaseError(at + ": " + e.what());
    }
    const auto frame = field<std::vector<double>>(n, "frame", at);
    if (frame.size() != 3 || !std::all_of(frame.begin(), frame.end(), [](double v) { return std::isfinite(v); }))
      throw DatabaseError(at + ": 'frame' must be [x, y, yaw], three finite numbers");
    l.frame = Pose2D{ frame[0], frame[1], frame[2] };
    if (n["patterns"])
      l.patterns = field<std::vector<std::string>>(n, "patterns", at);
    if (n["rejection_distance"])
      l.rejection_distance = field<double>(n, "rejection_distance", at);
    if (!(l.rejection_distance >= 0.0) || !std::isfinite(l.rejection_distance))
      throw DatabaseError(at + ": 'rejection_distance' must be finite and >= 0");
    if (n["route"])
    {
      for (const auto& p : field<std::vector<std::vector<double>>>(n, "route", at))
      {
        if (p.size() != 2 || !std::isfinite(p[0]) || !std::isfinite(p[1]))
          throw DatabaseError(at + ": 'route' must be a list of [x, y], two finite numbers each");
        l.route.emplace_back(p[0], p[1]);
      }
    }
    if (n["entered_through"] && l.type == LocaleType::kRoom)
      entered.emplace_back(l.id, field<std::string>(n, "entered_through", at));
    try
    {
      db.addLocale(l);
    }
    catch (const std::invalid_argument& e)
    {
      throw DatabaseError(at + ": " + e.what());
    }
  }
  const YAML::Node relations = root["relations"];
  if (relations && !relations.IsSequence())
    throw DatabaseError(where + ": 'relations' must be a list");
  try
  {
    for (const auto& [room, door] : entered)
      if (!door.empty())
        db.relate(room, door, RelationKind::kEnteredThrough);
    for (size_t i = 0; relations && i < relations.size(); ++i)
    {
      const YAML::Node n = relations[i];
      const std::string at = where + ", relation " + std::to_string(i + 1) + " (line " +
                             std::to_string(n.Mark().line + 1) + ")";
      try
      {
        db.relate(field<std::string>(n, "from", at), field<std::string>(n, "to", at),
                  relationKindOf(field<std::string>(n, "kind", at)));
      }
      catch (const std::invalid_argument& e)
      {
        throw DatabaseError(at + ": " + e.what());
      }
    }
  }
  catch (const std::invalid_argument& e)
  {
    throw DatabaseError(where + ": " + e.what());
  }
  return db;
}

std::string databaseToYaml(const LocaleDatabase& db)
{
  YAML::Emitter out;
  out.SetDoublePrecision(9);
  out << YAML::Comment("Locale database of locale_topology; the format: src/locale_topology/README.md");
  out << YAML::BeginMap;
  out << YAML::Key << "format_version" << YAML::Value << LocaleDatabase::kFormatVersion;
  out << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << db.name;
  out << YAML::Key << "locales" << YAML::Value << YAML::BeginSeq;
  for (const Locale& l : db.locales())
  {
    out << YAML::BeginMap;
    out << YAML::Key << "id" << YAML::Value << l.id;
    out << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << l.name;
    out << YAML::Key << "type" << YAML::Value << toString(l.type);
    out << YAML::Key << "frame" << YAML::Value << YAML::Flow << YAML::BeginSeq << l.frame.x << l.frame.y << l.frame.theta
        << YAML::EndSeq;
    if (!l.entered_through.empty())
      out << YAML::Key << "entered_through" << YAML::Value << l.entered_through;
    out << YAML::Key << "rejection_distance" << YAML::Value << l.rejection_distance;
    out << YAML::Key << "patterns" << YAML::Value << (l.patterns.empty() ? YAML::Flow : YAML::Block) << YAML::BeginSeq;
    for (const std::string& p : l.patterns)
      out << p;
    out << YAML::EndSeq;
    if (!l.route.empty())
    {
      out << YAML::Key << "route" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (const auto& p : l.route)
        out << YAML::Flow << YAML::BeginSeq << p.first << p.second << YAML::EndSeq;
      out << YAML::EndSeq;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "relations" << YAML::Value << YAML::BeginSeq;
  for (const Relation& r : db.relations())
  {
    if (r.kind == RelationKind::kEnteredThrough)
      continue;  // written as the room's entered_through
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "from" << YAML::Value << r.from << YAML::Key << "to"
        << YAML::Value << r.to << YAML::Key << "kind" << YAML::Value << toString(r.kind);
    out << YAML::Key << "direction" << YAML::Value << r.direction;  // derived from the frames: for people
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void saveDatabase(const LocaleDatabase& db, const std::string& path)
{
  const std::string text = databaseToYaml(db);
  if (fileExists(path))
  {
    std::ifstream in(path, std::ios::binary);
    std::stringstream old;
    old << in.rdbuf();
    bool usable = true;
    try
    {
      loadDatabase(path);
    }
    catch (const DatabaseError&)
    {
      usable = false;
    }
    // A good file becomes the previous one; a refused one is set aside, never lost, and never
    // replaces a good previous database.
    locale_core::writeTextFileAtomically(path + (usable ? ".previous" : ".refused"), old.str());
  }
  locale_core::writeTextFileAtomically(path, text);
}

LocaleDatabase loadDatabaseOrPrevious(const std::string& path, std::string* problem, bool* from_previous)
{
  if (problem)
    problem->clear();
  if (from_previous)
    *from_previous = false;
  try
  {
    return loadDatabase(path);
  }
  catch (const DatabaseError& first)
  {
    if (problem)
      *problem = first.what();
    try
    {
      LocaleDatabase db = loadDatabase(path + ".previous");
      if (from_previous)
        *from_previous = true;
      return db;
    }
    catch (const DatabaseError& second)
    {
      throw DatabaseError(std::string(first.what()) + "; and the previous database: " + second.what());
    }
  }
}

}  // namespace locale_topology
