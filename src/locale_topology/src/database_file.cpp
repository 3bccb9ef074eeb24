#include "locale_topology/database_file.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

#include "locale_core/atomic_file.h"

namespace locale_topology
{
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
