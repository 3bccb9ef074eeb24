// Builds a locale database from a simulator world (and, optionally, the dataset that trained it): the
// thesis's weekend experiment in one step. Locales and frames come from the world; the corridor
// relations from the exploration tour, which passes the doors in order along the corridor; patterns
// and each locale's route (how its first training run drove it) from the dataset's index.csv.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "locale_core/command_line.h"
#include "locale_core/dataset_index.h"
#include "locale_world/world_io.h"
#include "locale_topology/database_file.h"

namespace fs = std::filesystem;

namespace
{
const char* kUsage = "usage: build_locale_database --world WORLD.yaml --out DATABASE.yaml [--dataset DIR]\n";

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
}  // namespace

int main(int argc, char** argv)
{
  if (locale_core::answeredHelp(argc, argv, kUsage))
    return 0;
  std::string world_path, out_path, dataset;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (i + 1 >= argc)
      return usage();
    if (a == "--world")
      world_path = argv[++i];
    else if (a == "--out")
      out_path = argv[++i];
    else if (a == "--dataset")
      dataset = argv[++i];
    else
      return usage();
  }
  if (world_path.empty() || out_path.empty())
    return usage();
  try
  {
    const locale_world::World world = locale_world::loadWorld(world_path);
    const fs::path out_dir = fs::absolute(fs::path(out_path)).parent_path();
    const auto trained = dataset.empty() ? std::map<std::string, Trained>() : datasetLocales(fs::path(dataset), out_dir);
    locale_topology::LocaleDatabase db;
    db.name = world.name;
    std::vector<const locale_world::Locale*> doors;
    for (const auto& l : world.locales())
      if (l.type == locale_world::LocaleType::kDoor)
        doors.push_back(&l);
    std::sort(doors.begin(), doors.end(), [](auto* a, auto* b) { return a->frame.x < b->frame.x; });
    auto add = [&](const locale_world::Locale& l, const std::string& entered_through) {
      locale_topology::Locale t;
      t.id = l.id;
      t.name = l.name;
      t.type = l.type == locale_world::LocaleType::kDoor ? locale_topology::LocaleType::kDoor
                                                       : locale_topology::LocaleType::kRoom;
      t.frame = l.frame;
      t.entered_through = entered_through;
      const auto it = trained.find(l.id);
      if (it != trained.end())
      {
        t.patterns = it->second.patterns;
        t.route = it->second.route;
      }
      db.addLocale(t);
    };
    for (size_t k = 0; k < doors.size(); ++k)  // the tour along the corridor, west to east
    {
      add(*doors[k], "");
      if (k > 0)
        db.relate(doors[k - 1]->id, doors[k]->id, locale_topology::RelationKind::kCorridor);
    }
    for (const auto& l : world.locales())
      if (l.type == locale_world::LocaleType::kRoom)
        add(l, "door_" + l.doorway);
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
