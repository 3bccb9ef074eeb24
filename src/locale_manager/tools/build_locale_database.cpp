// Builds a locale database from a simulator world (and, optionally, the dataset that trained it): the
// thesis's weekend experiment in one step. Locales and frames come from the world; the corridor
// relations from the exploration tour, which passes the doors in order along the corridor; patterns
// and each locale's route (how its first training run drove it) from the dataset's index.csv.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "locale_core/csv_line.h"
#include "locale_sim/world_io.h"
#include "locale_topology/locale_database.h"

namespace fs = std::filesystem;

namespace
{
int usage()
{
  std::cerr << "usage: build_locale_database --world WORLD.yaml --out DATABASE.yaml [--dataset DIR]\n";
  return 2;
}

struct Trained
{
  std::vector<std::string> patterns;                ///< map sets, relative to the database's directory
  std::vector<std::pair<double, double>> route;     ///< the first run's route (index column `route`)
};

/// A route field, "x y;x y;...": false when it is not one.
bool parseRoute(const std::string& text, std::vector<std::pair<double, double>>* route)
{
  route->clear();
  std::stringstream points(text);
  std::string point;
  while (std::getline(points, point, ';'))
  {
    std::istringstream xy(point);
    double x = 0.0, y = 0.0;
    std::string rest;
    if (!(xy >> x >> y) || (xy >> rest) || !std::isfinite(x) || !std::isfinite(y))
      return false;
    route->emplace_back(x, y);
  }
  return !route->empty();
}

/// locale id -> its map sets and route.
std::map<std::string, Trained> datasetLocales(const fs::path& dataset, const fs::path& out_dir)
{
  std::ifstream in(dataset / "index.csv");
  if (!in)
    throw std::runtime_error("no dataset index at " + (dataset / "index.csv").string());
  std::string line;
  std::getline(in, line);
  const auto header = locale_core::splitCsvLine(line);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end())
      throw std::runtime_error((dataset / "index.csv").string() + " lacks the column " + name);
    return static_cast<size_t>(it - header.begin());
  };
  const size_t id_col = column("locale_id"), map_col = column("map_name");
  // Older datasets have no routes: the database then has none either.
  const bool has_routes = std::find(header.begin(), header.end(), "route") != header.end();
  const size_t route_col = has_routes ? column("route") : 0;
  std::map<std::string, Trained> out;
  for (int number = 2; std::getline(in, line); ++number)
  {
    const auto cells = locale_core::splitCsvLine(line);
    if (cells.size() <= std::max(id_col, map_col))
    {
      std::cerr << "build_locale_database: index.csv line " << number << " is short: skipped\n";
      continue;
    }
    Trained& t = out[cells[id_col]];
    t.patterns.push_back(fs::relative(fs::absolute(dataset / cells[map_col]), out_dir).string());
    if (has_routes && t.route.empty() && cells.size() > route_col && !parseRoute(cells[route_col], &t.route))
      std::cerr << "build_locale_database: index.csv line " << number << ": the route is not \"x y;x y;...\": "
                << "not used\n";
  }
  return out;
}
}  // namespace

int main(int argc, char** argv)
{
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
    const locale_sim::World world = locale_sim::loadWorld(world_path);
    const fs::path out_dir = fs::absolute(fs::path(out_path)).parent_path();
    const auto trained = dataset.empty() ? std::map<std::string, Trained>() : datasetLocales(fs::path(dataset), out_dir);
    locale_topology::LocaleDatabase db;
    db.name = world.name;
    std::vector<const locale_sim::Locale*> doors;
    for (const auto& l : world.locales())
      if (l.type == locale_sim::LocaleType::kDoor)
        doors.push_back(&l);
    std::sort(doors.begin(), doors.end(), [](auto* a, auto* b) { return a->frame.x < b->frame.x; });
    auto add = [&](const locale_sim::Locale& l, const std::string& entered_through) {
      locale_topology::Locale t;
      t.id = l.id;
      t.name = l.name;
      t.type = l.type == locale_sim::LocaleType::kDoor ? locale_topology::LocaleType::kDoor
                                                       : locale_topology::LocaleType::kRoom;
      t.frame = locale_topology::Pose2D{ l.frame.x, l.frame.y, l.frame.theta };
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
      if (l.type == locale_sim::LocaleType::kRoom)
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
