#include "locale_import/trajectory_file.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace locale_import
{
TrajectoryFile readTrajectoryFile(std::istream& in, std::size_t max_problems)
{
  TrajectoryFile out;
  std::string line;
  const auto skip = [&](const std::string& what) {
    ++out.skipped;
    if (out.problems.size() < max_problems)
      out.problems.push_back("line " + std::to_string(out.lines) + ": " + what);
  };
  while (std::getline(in, line))
  {
    ++out.lines;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#')
      continue;
    std::istringstream fields(line);
    std::vector<double> v;
    std::string field;
    bool numeric = true;
    while (fields >> field)
    {
      char* end = nullptr;
      const double value = std::strtod(field.c_str(), &end);
      numeric = numeric && end != field.c_str() && *end == '\0' && std::isfinite(value);
      v.push_back(value);
    }
    if (!numeric || (v.size() != 4 && v.size() != 8))
    {
      skip("not 't x y theta' nor 't x y z qx qy qz qw' (" + std::to_string(v.size()) + " fields)");
      continue;
    }
    double theta = v[3];
    if (v.size() == 8)
    {
      const double qx = v[4], qy = v[5], qz = v[6], qw = v[7];
      if (!(qx * qx + qy * qy + qz * qz + qw * qw > 1e-12))
      {
        skip("a zero quaternion");
        continue;
      }
      theta = std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
    }
    if (!out.poses.empty() && v[0] < out.poses.back().first)
    {
      skip("time " + std::to_string(v[0]) + " goes back");
      continue;
    }
    out.poses.emplace_back(v[0], Pose2D{ v[1], v[2], theta });
  }
  return out;
}

}  // namespace locale_import
