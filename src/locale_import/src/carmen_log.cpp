#include "locale_import/carmen_log.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace locale_import
{
namespace
{
/// The fields of one line, read left to right; a missing or non-numeric one throws with its position.
class Fields
{
public:
  explicit Fields(const std::string& line)
  {
    std::istringstream in(line);
    for (std::string f; in >> f;)
      fields_.push_back(f);
  }
  const std::string& tag() const { return fields_.front(); }
  bool empty() const { return fields_.empty(); }

  double number(const char* what)
  {
    const std::string& f = next(what);
    char* end = nullptr;
    const double value = std::strtod(f.c_str(), &end);
    if (end == f.c_str() || *end != '\0' || std::isnan(value))
      throw std::invalid_argument(std::string(what) + " '" + f + "' is not a number");
    return value;
  }
  /// A number that must be finite: a pose, an angle, a time (a range may be infinite: no return).
  double finite(const char* what)
  {
    const double value = number(what);
    if (!std::isfinite(value))
      throw std::invalid_argument(std::string(what) + " " + std::to_string(value) + " is not finite");
    return value;
  }
  std::size_t count(const char* what)
  {
    const double value = number(what);
    if (value < 0 || value > 100000 || value != std::floor(value))
      throw std::invalid_argument(std::string(what) + " " + std::to_string(value) + " is not a count");
    return static_cast<std::size_t>(value);
  }
  Pose2D pose(const char* what)
  {
    Pose2D p;
    p.x = finite(what);
    p.y = finite(what);
    p.theta = finite(what);
    return p;
  }
  std::vector<float> ranges(std::size_t n)
  {
    std::vector<float> r(n);
    for (std::size_t i = 0; i < n; ++i)
      r[i] = static_cast<float>(number("range"));
    return r;
  }
  /// The timestamp: the first of the trailing `timestamp host logger_timestamp`.
  double timestamp()
  {
    if (fields_.size() < at_ + 3)
      throw std::invalid_argument("truncated: no 'timestamp host logger_timestamp' after field " +
                                  std::to_string(at_));
    at_ = fields_.size() - 3;
    return finite("timestamp");
  }
  /// Throws unless exactly `n` fields are left (a count that does not match its values).
  void expectLeft(std::size_t n, const std::string& what) const
  {
    if (fields_.size() - std::min(at_, fields_.size()) != n)
      throw std::invalid_argument(what + ": " + std::to_string(fields_.size() - at_) + " fields follow, expected " +
                                  std::to_string(n));
  }

private:
  const std::string& next(const char* what)
  {
    if (at_ >= fields_.size())
      throw std::invalid_argument(std::string("truncated: no ") + what + " (field " + std::to_string(at_) + ")");
    return fields_[at_++];
  }
  std::vector<std::string> fields_;
  std::size_t at_ = 1;  // after the tag
};

CarmenScan oldLaser(Fields& f)
{
  CarmenScan s;
  s.kind = f.tag();
  const std::size_t n = f.count("num_readings");
  if (n < 2)
    throw std::invalid_argument("a scan of " + std::to_string(n) + " readings");
  f.expectLeft(n + 9, std::to_string(n) + " readings announced");  // ranges, 2 poses, the trailing 3
  s.ranges = f.ranges(n);
  s.start_angle = -M_PI / 2;
  s.angular_resolution = M_PI / static_cast<double>(n % 2 ? n - 1 : n);  // 181, 361: both ends in
  s.laser_pose = f.pose("laser pose");
  s.robot_pose = f.pose("odometry pose");
  s.has_poses = true;
  s.timestamp = f.timestamp();
  return s;
}

CarmenScan newLaser(Fields& f, bool with_poses)
{
  CarmenScan s;
  s.kind = f.tag();
  f.number("laser_type");
  s.start_angle = f.finite("start_angle");
  const double fov = f.finite("field_of_view");
  s.angular_resolution = f.finite("angular_resolution");
  s.max_range = f.finite("maximum_range");
  f.number("accuracy");
  f.number("remission_mode");
  const std::size_t n = f.count("num_readings");
  if (n < 1 || !(s.angular_resolution > 0) || fov <= 0)
    throw std::invalid_argument("a scan of " + std::to_string(n) + " readings, resolution " +
                                std::to_string(s.angular_resolution) + ", field of view " + std::to_string(fov));
  s.ranges = f.ranges(n);
  const std::size_t remissions = f.count("num_remissions");
  f.expectLeft(remissions + (with_poses ? 11 : 0) + 3,
               std::to_string(n) + " readings and " + std::to_string(remissions) + " remissions announced");
  for (std::size_t i = 0; i < remissions; ++i)
    f.number("remission");
  if (with_poses)
  {
    s.laser_pose = f.pose("laser pose");
    s.robot_pose = f.pose("robot pose");
    s.has_poses = true;
    for (const char* what : { "laser_tv", "laser_rv", "forward_safety_dist", "side_safety_dist", "turn_axis" })
      f.number(what);
  }
  s.timestamp = f.timestamp();
  return s;
}
}  // namespace

CarmenLog readCarmenLog(std::istream& in, std::size_t max_problems)
{
  CarmenLog log;
  std::string line;
  while (std::getline(in, line))
  {
    ++log.lines;
    Fields f(line);
    if (f.empty() || f.tag()[0] == '#')
    {
      ++log.ignored;
      continue;
    }
    try
    {
      const std::string& tag = f.tag();
      if (tag == "ODOM")
      {
        CarmenOdometry o;
        o.pose = f.pose("pose");
        f.expectLeft(6, "ODOM x y theta tv rv accel timestamp host logger_timestamp");
        o.timestamp = f.timestamp();
        log.odometry.push_back(o);
      }
      else if (tag == "POS")
      {
        CarmenPosition p;
        p.pose = f.pose("pose");
        p.timestamp = f.timestamp();
        log.positions.push_back(p);
      }
      else if (tag == "FLASER" || tag == "RLASER")
        log.scans.push_back(oldLaser(f));
      else if (tag == "ROBOTLASER1" || tag == "ROBOTLASER2")
        log.scans.push_back(newLaser(f, true));
      else if (tag == "RAWLASER1" || tag == "RAWLASER2")
        log.scans.push_back(newLaser(f, false));
      else if (tag == "PARAM")
      {
        std::istringstream rest(line.substr(line.find(tag) + tag.size()));
        std::string name, value;
        if (!(rest >> name))
          throw std::invalid_argument("truncated: no parameter name");
        std::getline(rest >> std::ws, value);
        log.params[name] = value;
      }
      else
        ++log.ignored;
    }
    catch (const std::invalid_argument& e)
    {
      ++log.skipped;
      if (log.problems.size() < max_problems)
        log.problems.push_back("line " + std::to_string(log.lines) + ": " + f.tag() + ": " + e.what());
    }
  }
  return log;
}

}  // namespace locale_import
