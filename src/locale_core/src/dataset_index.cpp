#include "locale_core/dataset_index.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "locale_core/atomic_file.h"
#include "locale_core/csv.h"

namespace locale_core
{
namespace
{
const std::vector<std::string> kLeadingColumns{ "locale_id",     "locale_name",   "locale_type",      "run",
                                                "seed",          "path_length_m", "duration_s",       "map_error_x_m",
                                                "map_error_y_m", "map_error_yaw_deg", "map_name" };
const std::vector<std::string> kRequired{ "locale_id", "locale_name", "locale_type", "run", "map_name" };

std::string formatted(const char* format, double value)
{
  char text[64];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

bool parseNumber(const std::string& text, double* value)
{
  char* end = nullptr;
  errno = 0;
  *value = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size() && errno == 0 && std::isfinite(*value);
}
}  // namespace

std::string routeField(const std::vector<Vec2>& route)
{
  std::ostringstream out;
  out << std::fixed << std::setprecision(2);
  for (size_t i = 0; i < route.size(); ++i)
    out << (i ? ";" : "") << route[i].x << " " << route[i].y;
  return out.str();
}

bool parseRouteField(const std::string& text, std::vector<Vec2>* route)
{
  route->clear();
  std::stringstream points(text);
  for (std::string point; std::getline(points, point, ';');)
  {
    std::istringstream xy(point);
    Vec2 p;
    std::string rest;
    if (!(xy >> p.x >> p.y) || (xy >> rest) || !std::isfinite(p.x) || !std::isfinite(p.y))
    {
      route->clear();
      return false;
    }
    route->push_back(p);
  }
  return !route->empty();
}

void writeDatasetIndex(const std::string& path, const std::vector<DatasetIndexRow>& rows)
{
  std::vector<std::string> header = kLeadingColumns;
  std::vector<std::string> sensors;
  if (!rows.empty())
    for (const auto& [sensor, count] : rows.front().cells)
      sensors.push_back(sensor);
  for (const std::string& s : sensors)
    header.push_back("cells_" + s);
  header.push_back("route");
  std::string csv = csvRecord(header) + "\n";
  for (const DatasetIndexRow& r : rows)
  {
    std::vector<std::string> f{ r.locale_id, r.locale_name, r.locale_type, std::to_string(r.run),
                                r.seed ? std::to_string(*r.seed) : "", formatted("%.3f", r.path_length),
                                formatted("%.3f", r.duration) };
    if (r.map_error)
    {
      f.push_back(formatted("%.4f", r.map_error->x));
      f.push_back(formatted("%.4f", r.map_error->y));
      f.push_back(formatted("%.3f", r.map_error->theta * 180.0 / M_PI));
    }
    else
      f.insert(f.end(), 3, "");
    f.push_back(r.map_name);
    for (const std::string& s : sensors)
    {
      const auto it = std::find_if(r.cells.begin(), r.cells.end(), [&](const auto& c) { return c.first == s; });
      f.push_back(it == r.cells.end() ? "" : std::to_string(it->second));
    }
    f.push_back(routeField(r.route));
    csv += csvRecord(f) + "\n";
  }
  writeTextFileAtomically(path, csv);
}

DatasetIndex readDatasetIndex(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("no dataset index at " + path);
  std::vector<std::string> header;
  if (!readCsvRecord(in, &header))
    throw std::runtime_error(path + " is empty");
  std::map<std::string, size_t> column;
  for (size_t k = 0; k < header.size(); ++k)
    column.emplace(header[k], k);
  for (const std::string& name : kRequired)
    if (!column.count(name))
      throw std::runtime_error(path + " lacks the column " + name);
  DatasetIndex index;
  for (const std::string& name : header)
    if (name.rfind("cells_", 0) == 0)
      index.sensors.push_back(name.substr(6));
  std::vector<std::string> f;
  for (int line = 2; readCsvRecord(in, &f); ++line)
  {
    if (f.size() == 1 && f[0].empty())
      continue;  // a blank line
    const auto cell = [&](const std::string& name) -> std::string {
      const auto it = column.find(name);
      return it != column.end() && it->second < f.size() ? f[it->second] : "";
    };
    const auto problem = [&](const std::string& why) {
      index.problems.push_back("line " + std::to_string(line) + ": " + why);
    };
    if (f.size() <= std::max({ column["locale_id"], column["locale_name"], column["locale_type"], column["run"],
                               column["map_name"] }))
    {
      problem("only " + std::to_string(f.size()) + " of " + std::to_string(header.size()) + " fields");
      continue;
    }
    DatasetIndexRow r;
    r.locale_id = cell("locale_id");
    r.locale_name = cell("locale_name");
    r.locale_type = cell("locale_type");
    r.map_name = cell("map_name");
    double number = 0.0;
    if (r.locale_type != "room" && r.locale_type != "door")
    {
      problem("locale_type '" + r.locale_type + "' is neither room nor door");
      continue;
    }
    if (r.locale_id.empty() || r.map_name.empty())
    {
      problem("an empty locale_id or map_name");
      continue;
    }
    if (!parseNumber(cell("run"), &number) || number != std::floor(number))
    {
      problem("run '" + cell("run") + "' is not a whole number");
      continue;
    }
    r.run = static_cast<int>(number);
    if (!cell("seed").empty())
      r.seed = std::strtoull(cell("seed").c_str(), nullptr, 10);
    if (parseNumber(cell("path_length_m"), &number))
      r.path_length = number;
    if (parseNumber(cell("duration_s"), &number))
      r.duration = number;
    double ex = 0.0, ey = 0.0, eyaw = 0.0;
    if (parseNumber(cell("map_error_x_m"), &ex) && parseNumber(cell("map_error_y_m"), &ey) &&
        parseNumber(cell("map_error_yaw_deg"), &eyaw))
      r.map_error = Pose2D{ ex, ey, eyaw * M_PI / 180.0 };
    for (const std::string& s : index.sensors)
      if (parseNumber(cell("cells_" + s), &number))
        r.cells.emplace_back(s, static_cast<int>(number));
    const std::string route = cell("route");
    if (!route.empty() && !parseRouteField(route, &r.route))
      problem("the route is not \"x y;x y;...\": not used");
    index.rows.push_back(std::move(r));
  }
  return index;
}

}  // namespace locale_core
