#include "locale_import/visits.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>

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
        r.polygon.emplace_back(p[0], p[1]);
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

bool insidePolygon(const std::vector<std::pair<double, double>>& polygon, double x, double y)
{
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
  {
    const auto& [xi, yi] = polygon[i];
    const auto& [xj, yj] = polygon[j];
    if ((yi > y) != (yj > y) && x < xi + (y - yi) * (xj - xi) / (yj - yi))
      inside = !inside;
  }
  return inside;
}

std::vector<Visit> findVisits(const Trajectory& trajectory, const std::vector<LocaleRegion>& regions,
                              double min_duration)
{
  std::vector<Visit> visits;
  const auto regionOf = [&](const Pose2D& p) -> long {
    for (std::size_t k = 0; k < regions.size(); ++k)
      if (insidePolygon(regions[k].polygon, p.x, p.y))
        return static_cast<long>(k);
    return -1;
  };
  long current = -1;
  Visit visit;
  const auto close = [&]() {
    if (current >= 0 && visit.end - visit.start >= min_duration)
      visits.push_back(visit);
  };
  for (std::size_t i = 0; i < trajectory.size(); ++i)
  {
    const auto& [t, pose] = trajectory[i];
    const long region = regionOf(pose);
    if (region != current)
    {
      close();
      current = region;
      visit = Visit{ static_cast<std::size_t>(std::max(region, 0L)), t, t, 0.0 };
      continue;
    }
    if (current >= 0)
    {
      const Pose2D& last = trajectory[i - 1].second;
      visit.path_length += std::hypot(pose.x - last.x, pose.y - last.y);
      visit.end = t;
    }
  }
  close();
  return visits;
}

}  // namespace locale_import
