#include "locale_import/visits.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <stdexcept>

#include "locale_world/world_io.h"

namespace locale_import
{
std::vector<LocaleRegion> readLocaleRegions(std::istream& in, const std::string& what)
{
  YAML::Node root;
  try
  {
    root = YAML::Load(in);
  }
  catch (const YAML::Exception& e)
  {
    throw std::runtime_error(what + ": not YAML: " + e.what());
  }
  if (!root["locales"] || !root["locales"].IsSequence() || root["locales"].size() == 0)
    throw std::runtime_error(what + ": needs a non-empty list 'locales'");
  std::vector<LocaleRegion> regions;
  for (std::size_t i = 0; i < root["locales"].size(); ++i)
  {
    const YAML::Node n = root["locales"][i];
    const std::string where = what + ": locales[" + std::to_string(i) + "]";
    try
    {
      LocaleRegion r;
      r.id = n["id"].as<std::string>();
      r.name = n["name"] ? n["name"].as<std::string>() : r.id;
      r.type = n["type"].as<std::string>();
      if (r.type != "room" && r.type != "door")
        throw std::runtime_error("type must be room or door, got '" + r.type + "'");
      const auto frame = n["frame"].as<std::vector<double>>();
      if (frame.size() != 3)
        throw std::runtime_error("frame must be [x, y, yaw]");
      r.frame = Pose2D{ frame[0], frame[1], frame[2] };
      for (const auto& p : n["polygon"].as<std::vector<std::vector<double>>>())
      {
        if (p.size() != 2)
          throw std::runtime_error("polygon points must be [x, y]");
        r.polygon.push_back({ p[0], p[1] });
      }
      if (r.polygon.size() < 3)
        throw std::runtime_error("polygon needs 3 or more points");
      regions.push_back(r);
    }
    catch (const YAML::Exception& e)
    {
      throw std::runtime_error(where + ": id, type, frame and polygon are required: " + e.what());
    }
    catch (const std::runtime_error& e)
    {
      throw std::runtime_error(where + ": " + e.what());
    }
  }
  return regions;
}

bool LocaleRegion::contains(double x, double y) const
{
  if (radius > 0)
    return std::hypot(x - frame.x, y - frame.y) <= radius;
  return locale_world::pointInPolygon({ x, y }, polygon);
}

namespace
{
std::vector<LocaleRegion> regionsOf(const locale_world::World& world)
{
  std::vector<LocaleRegion> regions;
  for (const locale_world::Locale& l : world.locales())
  {
    LocaleRegion r;
    r.id = l.id;
    r.name = l.name;
    r.type = l.type == locale_world::LocaleType::kRoom ? "room" : "door";
    r.frame = l.frame;
    r.polygon = l.region;
    r.radius = l.type == locale_world::LocaleType::kDoor ? l.radius : 0.0;
    regions.push_back(r);
  }
  return regions;
}
}  // namespace

std::vector<LocaleRegion> regionsOfWorld(const std::string& world_path)
{
  return regionsOf(locale_world::loadWorld(world_path));
}

std::vector<LocaleRegion> regionsOfImages(const std::string& plan_path, const std::string& labels_path,
                                          double resolution, double origin_x, double origin_y)
{
  locale_world::ImageWorldOptions options;
  options.resolution = resolution;
  options.origin_x = origin_x;
  options.origin_y = origin_y;
  return regionsOf(locale_world::loadWorldFromImages(plan_path, labels_path, options));
}

std::vector<LocaleRegion> loadLocaleRegions(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("cannot read the locales file " + path);
  return readLocaleRegions(in, path);
}

std::vector<LocaleRegion> aligned(const std::vector<LocaleRegion>& regions, const Pose2D& align)
{
  std::vector<LocaleRegion> out = regions;
  for (LocaleRegion& r : out)
  {
    r.frame = align.compose(r.frame);
    for (locale_core::Vec2& v : r.polygon)
      v = align.compose(Pose2D{ v.x, v.y, 0.0 }).position();
  }
  return out;
}

std::vector<Visit> findVisits(const Trajectory& trajectory, const std::vector<LocaleRegion>& regions,
                              double min_duration)
{
  std::vector<Visit> visits;
  const std::size_t n = trajectory.size();
  for (std::size_t k = 0; k < regions.size(); ++k)
  {
    const auto inside = [&](std::size_t i) {
      return regions[k].contains(trajectory[i].second.x, trajectory[i].second.y);
    };
    for (std::size_t i = 0; i < n;)
    {
      if (!inside(i))
      {
        ++i;
        continue;
      }
      Visit visit{ k, trajectory[i].first, trajectory[i].first, 0.0 };
      std::size_t j = i + 1;
      for (; j < n && inside(j); ++j)
      {
        const Pose2D &a = trajectory[j - 1].second, &b = trajectory[j].second;
        visit.path_length += std::hypot(b.x - a.x, b.y - a.y);
        visit.end = trajectory[j].first;
      }
      if (visit.end - visit.start >= min_duration)
        visits.push_back(visit);
      i = j;
    }
  }
  std::stable_sort(visits.begin(), visits.end(), [](const Visit& a, const Visit& b) { return a.start < b.start; });
  return visits;
}

std::vector<locale_core::DatasetIndexRow> writeVisitDataset(const Trajectory& trajectory,
                                                            const std::vector<LocaleRegion>& regions, double min_visit,
                                                            const std::string& out_dir,
                                                            const std::vector<std::string>& sensors,
                                                            const WindowMapper& map_window)
{
  const std::vector<Visit> visits = findVisits(trajectory, regions, min_visit);
  std::cout << visits.size() << " visits of " << min_visit << " s or more to " << regions.size() << " locales\n";
  std::map<std::size_t, int> runs;
  std::vector<locale_core::DatasetIndexRow> rows;
  for (const Visit& v : visits)
  {
    const LocaleRegion& region = regions[v.locale];
    const int run = ++runs[v.locale];
    locale_core::GridGeometry geometry;
    if (region.type == "room")
      geometry.origin_y = -2.0;
    std::cout << region.id << " visit " << run << ": " << v.start << " to " << v.end << " s, " << v.path_length
              << " m; ";
    const std::vector<locale_core::SensorGrid> grids = map_window(v.start, v.end, region.frame, geometry);
    if (grids.empty())
      continue;
    const std::string name = region.id + "_visit" + std::to_string(run);
    locale_core::saveLocaleMaps(out_dir + "/" + region.id, name, grids);
    locale_core::DatasetIndexRow row;
    row.locale_id = region.id;
    row.locale_name = region.name;
    row.locale_type = region.type;
    row.run = run;
    row.path_length = v.path_length;
    row.duration = v.end - v.start;
    row.map_name = region.id + "/" + name;
    for (const std::string& sensor : sensors)
    {
      int cells = 0;
      for (const auto& g : grids)
        if (g.sensor == sensor)
          cells = g.grid.countSensed();
      row.cells.emplace_back(sensor, cells);
    }
    rows.push_back(row);
  }
  if (rows.empty())
    throw std::runtime_error("no visit with anything to map: no index written");
  locale_core::writeDatasetIndex(out_dir + "/index.csv", rows);
  std::cout << "wrote " << rows.size() << " map sets and " << out_dir << "/index.csv\n";
  return rows;
}

}  // namespace locale_import
