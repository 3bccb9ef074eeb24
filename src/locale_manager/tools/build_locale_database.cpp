// Builds a locale database from a simulator world, or from a building's locales file (log_to_maps's
// --locales: a real building, no world), and optionally the dataset that trains it (the simulator's, or
// log_to_maps's visits of a log). Locales and frames come from the world or the file; the corridor
// relations from the world's geometry (locale_world::neighbouringDoors: the doorways next to each other
// on a region they open onto) or, without a world, the shortest tree over the doors; a file's room is
// entered through the door at its frame; patterns and each locale's route (how its first training run
// drove it) from the dataset's index.csv.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "locale_core/command_line.h"
#include "locale_core/dataset_index.h"
#include "locale_core/pose2d.h"
#include "locale_import/visits.h"
#include "locale_world/door_graph.h"
#include "locale_world/world_io.h"
#include "locale_topology/database_file.h"

namespace fs = std::filesystem;

namespace
{
const char* kUsage =
    "usage: build_locale_database (--world WORLD.yaml | --locales LOCALES.yaml) --out DATABASE.yaml [--dataset DIR]\n"
    "  --world    a simulator world: its locales and frames, doors related to the doors next to them on a\n"
    "             room or corridor they open onto\n"
    "  --locales  a building's locales file (log_to_maps --locales: id, name, type, frame, polygon): rooms\n"
    "             entered through the door at their frame (within 1 m), doors related by the shortest tree\n"
    "  --dataset  a dataset (index.csv) whose map sets become the locales' training patterns; a locale the\n"
    "             building does not have is refused by name\n";

int usage()
{
  std::cerr << kUsage;
  return 2;
}

struct Trained
{
  std::vector<std::string> patterns;                ///< map sets, relative to the database's directory
  std::vector<std::pair<double, double>> route;     ///< the first run's route (index column `route`)
};

/// locale id -> its map sets and route.
std::map<std::string, Trained> datasetLocales(const fs::path& dataset, const fs::path& out_dir)
{
  const locale_core::DatasetIndex index = locale_core::readDatasetIndex((dataset / "index.csv").string());
  for (const std::string& problem : index.problems)
    std::cerr << "build_locale_database: index.csv " << problem << "\n";
  std::map<std::string, Trained> out;
  for (const locale_core::DatasetIndexRow& row : index.rows)
  {
    Trained& t = out[row.locale_id];
    t.patterns.push_back(fs::relative(fs::absolute(dataset / row.map_name), out_dir).string());
    if (t.route.empty())  // older datasets have no routes: the database then has none either
      for (const locale_core::Vec2& p : row.route)
        t.route.emplace_back(p.x, p.y);
  }
  return out;
}
/// The database of a building's locales file: rooms entered through the door at their frame, the doors
/// related by the shortest tree over their positions.
locale_topology::LocaleDatabase fromLocalesFile(const std::string& path)
{
  const std::vector<locale_import::LocaleRegion> regions = locale_import::loadLocaleRegions(path);
  locale_topology::LocaleDatabase db;
  const std::string file = fs::path(path).filename().string();
  db.name = file.substr(0, file.find('.'));  // building.locales.yaml: "building"
  std::vector<const locale_import::LocaleRegion*> doors;
  for (const auto& r : regions)
    if (r.type == "door")
      doors.push_back(&r);
  std::vector<std::pair<double, double>> positions;
  for (const auto* d : doors)
  {
    locale_topology::Locale l;
    l.id = d->id;
    l.name = d->name;
    l.type = locale_topology::LocaleType::kDoor;
    l.frame = d->frame;
    db.addLocale(l);
    positions.emplace_back(d->frame.x, d->frame.y);
  }
  for (const auto& [a, b] : locale_topology::nearestDoorTree(positions))
    db.relate(doors[a]->id, doors[b]->id, locale_topology::RelationKind::kCorridor);
  for (const auto& r : regions)
  {
    if (r.type != "room")
      continue;
    const locale_import::LocaleRegion* door = nullptr;
    double nearest = 1.0;  // m: a room's frame is its door's
    for (const auto* d : doors)
    {
      const double distance = std::hypot(d->frame.x - r.frame.x, d->frame.y - r.frame.y);
      if (distance <= nearest)
      {
        nearest = distance;
        door = d;
      }
    }
    if (!door)
      throw std::runtime_error(path + ": room '" + r.id + "' has no door within 1 m of its frame (a room's frame is " +
                               "its door's: the doorway's midpoint, y into the room)");
    locale_topology::Locale l;
    l.id = r.id;
    l.name = r.name;
    l.type = locale_topology::LocaleType::kRoom;
    l.frame = r.frame;
    l.entered_through = door->id;
    db.addLocale(l);
  }
  return db;
}

/// West to east, and south to north where two frames lie above each other: the order a straight
/// corridor's doors are toured in.
bool westOf(const locale_core::Pose2D& a, const locale_core::Pose2D& b)
{
  return a.x != b.x ? a.x < b.x : a.y < b.y;
}

locale_topology::LocaleDatabase fromWorld(const std::string& path)
{
  const locale_world::World world = locale_world::loadWorld(path);
  locale_topology::LocaleDatabase db;
  db.name = world.name;
  std::vector<const locale_world::Locale*> doors;
  for (const auto& l : world.locales())
    if (l.type == locale_world::LocaleType::kDoor)
      doors.push_back(&l);
  std::sort(doors.begin(), doors.end(), [](auto* a, auto* b) { return westOf(a->frame, b->frame); });
  auto add = [&](const locale_world::Locale& l, const std::string& entered_through) {
    locale_topology::Locale t;
    t.id = l.id;
    t.name = l.name;
    t.type = l.type == locale_world::LocaleType::kDoor ? locale_topology::LocaleType::kDoor
                                                     : locale_topology::LocaleType::kRoom;
    t.frame = l.frame;
    t.entered_through = entered_through;
    db.addLocale(t);
  };
  for (const auto* door : doors)  // west to east: a stable order for the database's readers
    add(*door, "");
  // Each relation from its western door, listed west to east, so that a straight corridor's read as a
  // tour along it.
  auto west_of = [&](const std::string& a, const std::string& b) {
    return westOf(world.locale(a).frame, world.locale(b).frame);
  };
  std::vector<std::pair<std::string, std::string>> pairs;
  for (auto [a, b] : locale_world::neighbouringDoors(world))
    pairs.push_back(west_of(a, b) ? std::make_pair(a, b) : std::make_pair(b, a));
  std::sort(pairs.begin(), pairs.end(), [&](const auto& p, const auto& q) {
    return p.first != q.first ? west_of(p.first, q.first) : west_of(p.second, q.second);
  });
  for (const auto& [from, to] : pairs)
    db.relate(from, to, locale_topology::RelationKind::kCorridor);
  for (const auto& l : world.locales())
    if (l.type == locale_world::LocaleType::kRoom)
      add(l, "door_" + l.doorway);
  return db;
}
}  // namespace

int main(int argc, char** argv)
{
  if (locale_core::answeredHelp(argc, argv, kUsage))
    return 0;
  std::string world_path, locales_path, out_path, dataset;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (i + 1 >= argc)
      return usage();
    if (a == "--world")
      world_path = argv[++i];
    else if (a == "--locales")
      locales_path = argv[++i];
    else if (a == "--out")
      out_path = argv[++i];
    else if (a == "--dataset")
      dataset = argv[++i];
    else
      return usage();
  }
  if (world_path.empty() == locales_path.empty() || out_path.empty())
    return usage();
  try
  {
    locale_topology::LocaleDatabase db = world_path.empty() ? fromLocalesFile(locales_path) : fromWorld(world_path);
    const fs::path out_dir = fs::absolute(fs::path(out_path)).parent_path();
    fs::create_directories(out_dir);  // the database's directory, made if missing
    if (!dataset.empty())
    {
      std::size_t trained_locales = 0;
      for (const auto& [id, trained] : datasetLocales(fs::path(dataset), out_dir))
      {
        if (!db.contains(id))
          throw std::runtime_error("the dataset " + dataset + " has visits of locale '" + id +
                                   "', which the building does not have");
        db.retrainLocale(id, trained.patterns, 0.0);
        db.setRoute(id, trained.route);
        ++trained_locales;
      }
      std::cout << "build_locale_database: " << trained_locales << " of " << db.locales().size()
                << " locales have training map sets\n";
    }
    locale_topology::saveDatabase(db, out_path);
    std::cout << "build_locale_database: " << db.locales().size() << " locales, " << db.relations().size()
              << " relations -> " << out_path << "\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "build_locale_database: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
