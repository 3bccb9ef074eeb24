#include "locale_sim/robot_description.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>

namespace locale_sim
{
namespace
{
constexpr double kDeg = M_PI / 180.0;

Pose2D ringMount(int k, int count, double radius, double first_angle)
{
  const double a = locale_core::normalizeAngle(first_angle + 2.0 * M_PI * k / count);
  return { radius * std::cos(a), radius * std::sin(a), a };
}

void positive(double v, const char* name)
{
  if (!(v > 0.0))
    throw std::invalid_argument(std::string("robot description: ") + name + " must be > 0");
}
void probability(double v, const char* name)
{
  if (!(v >= 0.0 && v <= 1.0))
    throw std::invalid_argument(std::string("robot description: ") + name + " must be within 0..1");
}
}  // namespace

Pose2D RobotDescription::sonarMount(int k) const
{
  return ringMount(k, sonar.count, sonar.ring_radius, sonar.first_angle);
}
Pose2D RobotDescription::infraredMount(int k) const
{
  return ringMount(k, infrared.count, infrared.ring_radius, infrared.first_angle);
}
Pose2D RobotDescription::bumperMount(int k) const
{
  const double a = bumpers.bumpers.at(k).angle;
  return { base.radius * std::cos(a), base.radius * std::sin(a), a };
}

void RobotDescription::validate() const
{
  positive(base.radius, "base.radius");
  positive(base.wheel_base, "base.wheel_base");
  positive(base.max_speed, "base.max_speed");
  positive(base.max_turn_rate, "base.max_turn_rate");
  positive(base.max_accel, "base.max_accel");
  positive(base.max_turn_accel, "base.max_turn_accel");
  if (sonar.count < 1 || infrared.count < 0)
    throw std::invalid_argument("robot description: sonar.count must be >= 1 and infrared.count >= 0");
  positive(sonar.cone, "sonar.cone_deg");
  if (sonar.cone_rays < 1)
    throw std::invalid_argument("robot description: sonar.cone_rays must be >= 1");
  if (!(sonar.max_range > sonar.min_range && sonar.min_range >= 0.0))
    throw std::invalid_argument("robot description: sonar needs 0 <= min_range < max_range");
  if (!(infrared.max_range > infrared.min_range && infrared.min_range >= 0.0))
    throw std::invalid_argument("robot description: infrared needs 0 <= min_range < max_range");
  if (sonar.firing_groups < 1 || sonar.firing_groups > sonar.count)
    throw std::invalid_argument("robot description: sonar.firing_groups must be within 1..count");
  positive(sonar.group_period, "sonar.group_period");
  positive(infrared.period, "infrared.period");
  positive(bumpers.period, "bumpers.period");
  positive(cameras.period, "cameras.period");
  if (cameras.width < 2 || cameras.height < 1)
    throw std::invalid_argument("robot description: cameras need width >= 2 and height >= 1");
  if (!(cameras.fov > 0.0 && cameras.fov < M_PI))
    throw std::invalid_argument("robot description: cameras.fov_deg must be within 0..180");
  probability(sonar.dropout, "sonar.dropout");
  probability(sonar.multipath_probability, "sonar.multipath_probability");
  probability(infrared.false_detection, "infrared.false_detection");
  probability(infrared.missed_detection, "infrared.missed_detection");
  probability(odometry.slip_probability, "odometry.slip_probability");
  if (laser.beams < 0 || laser.beams == 1)
    throw std::invalid_argument("robot description: laser.beams must be 0 (no laser) or >= 2");
  if (laser.present())
  {
    if (!(laser.fov > 0.0 && laser.fov <= 2.0 * M_PI))
      throw std::invalid_argument("robot description: laser.fov_deg must be within 0..360");
    if (!(laser.max_range > laser.min_range && laser.min_range >= 0.0))
      throw std::invalid_argument("robot description: laser needs 0 <= min_range < max_range");
    if (!(laser.noise >= 0.0))
      throw std::invalid_argument("robot description: laser.noise must be >= 0");
    probability(laser.dropout, "laser.dropout");
    positive(laser.period, "laser.period");
    positive(laser.height, "laser.height");
    if (std::isnan(laser.no_return) || (std::isfinite(laser.no_return) && laser.no_return < 0.0))
      throw std::invalid_argument("robot description: laser.no_return must be inf, max_range or a range >= 0");
  }
}

RobotDescription loadRobotDescription(const std::string& path)
{
  YAML::Node root;
  try
  {
    root = YAML::LoadFile(path);
  }
  catch (const YAML::BadFile&)
  {
    throw std::runtime_error(path + ": cannot open the robot description");
  }
  catch (const YAML::Exception& e)
  {
    throw std::runtime_error(path + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap())
    throw std::runtime_error(path + ": the robot description must be a map of sections (base, sonar, ...)");
  RobotDescription r;
  std::string where;
  // A section given as anything but a map of keys is refused by name, not by yaml-cpp's "operator[] call
  // on a scalar".
  auto section = [&](const char* key) {
    const YAML::Node n = root[key];
    if (n && !n.IsMap())
      throw std::runtime_error(path + ": " + key + " must be a map of keys");
    return n;
  };
  auto num = [&](const YAML::Node& n, const char* key, double& value, double scale = 1.0) {
    if (n && n[key])
    {
      double read = 0.0;
      try
      {
        read = n[key].as<double>();
      }
      catch (const YAML::Exception&)
      {
        throw std::runtime_error(path + ": " + where + "." + key + " must be a number");
      }
      if (!std::isfinite(read))
        throw std::runtime_error(path + ": " + where + "." + key + " must be a finite number, got " + n[key].Scalar());
      value = read * scale;
    }
  };
  auto integer = [&](const YAML::Node& n, const char* key, int& value) {
    if (n && n[key])
    {
      try
      {
        value = n[key].as<int>();
      }
      catch (const YAML::Exception&)
      {
        throw std::runtime_error(path + ": " + where + "." + key + " must be an integer");
      }
    }
  };
  if (root["name"])
  {
    if (!root["name"].IsScalar())
      throw std::runtime_error(path + ": name must be a string");
    r.name = root["name"].as<std::string>();
  }
  where = "base";
  const YAML::Node b = section("base");
  num(b, "radius", r.base.radius);
  num(b, "wheel_base", r.base.wheel_base);
  num(b, "max_speed", r.base.max_speed);
  num(b, "max_turn_rate", r.base.max_turn_rate);
  num(b, "max_accel", r.base.max_accel);
  num(b, "max_turn_accel", r.base.max_turn_accel);
  where = "odometry";
  const YAML::Node o = section("odometry");
  num(o, "encoder_noise", r.odometry.encoder_noise);
  num(o, "slip_probability", r.odometry.slip_probability);
  num(o, "slip_fraction", r.odometry.slip_fraction);
  num(o, "left_scale_error", r.odometry.left_scale_error);
  num(o, "right_scale_error", r.odometry.right_scale_error);
  num(o, "wheel_base_error", r.odometry.wheel_base_error);
  where = "sonar";
  const YAML::Node s = section("sonar");
  integer(s, "count", r.sonar.count);
  num(s, "ring_radius", r.sonar.ring_radius);
  num(s, "height", r.sonar.height);
  num(s, "first_angle_deg", r.sonar.first_angle, kDeg);
  num(s, "cone_deg", r.sonar.cone, kDeg);
  integer(s, "cone_rays", r.sonar.cone_rays);
  num(s, "min_range", r.sonar.min_range);
  num(s, "max_range", r.sonar.max_range);
  num(s, "noise_base", r.sonar.noise_base);
  num(s, "noise_per_metre", r.sonar.noise_per_metre);
  num(s, "dropout", r.sonar.dropout);
  num(s, "multipath_probability", r.sonar.multipath_probability);
  integer(s, "firing_groups", r.sonar.firing_groups);
  num(s, "group_period", r.sonar.group_period);
  where = "infrared";
  const YAML::Node i = section("infrared");
  integer(i, "count", r.infrared.count);
  num(i, "ring_radius", r.infrared.ring_radius);
  num(i, "height", r.infrared.height);
  num(i, "first_angle_deg", r.infrared.first_angle, kDeg);
  num(i, "min_range", r.infrared.min_range);
  num(i, "max_range", r.infrared.max_range);
  num(i, "period", r.infrared.period);
  num(i, "false_detection", r.infrared.false_detection);
  num(i, "missed_detection", r.infrared.missed_detection);
  where = "bumpers";
  const YAML::Node bu = section("bumpers");
  num(bu, "height", r.bumpers.height);
  num(bu, "contact_distance", r.bumpers.contact_distance);
  num(bu, "period", r.bumpers.period);
  if (bu && bu["list"])
  {
    r.bumpers.bumpers.clear();
    for (const auto& n : bu["list"])
    {
      double angle = 0.0, arc = 90.0;
      where = "bumpers.list[" + std::to_string(r.bumpers.bumpers.size()) + "]";
      if (!n.IsMap() || !n["name"] || !n["name"].IsScalar() || !n["angle_deg"])
        throw std::runtime_error(path + ": " + where + " must be a map with name and angle_deg (and arc_deg)");
      num(n, "angle_deg", angle);
      num(n, "arc_deg", arc);
      r.bumpers.bumpers.push_back(BumperDescription{ n["name"].as<std::string>(), angle * kDeg, arc * kDeg });
    }
  }
  where = "cameras";
  const YAML::Node c = section("cameras");
  integer(c, "width", r.cameras.width);
  integer(c, "height", r.cameras.height);
  num(c, "fov_deg", r.cameras.fov, kDeg);
  num(c, "mount_height", r.cameras.mount_height);
  num(c, "period", r.cameras.period);
  num(c, "brightness_noise", r.cameras.brightness_noise);
  num(c, "flicker", r.cameras.flicker);
  if (c && c["list"])
  {
    r.cameras.cameras.clear();
    for (const auto& n : c["list"])
    {
      double x = 0.0, y = 0.0, yaw = 0.0;
      where = "cameras.list[" + std::to_string(r.cameras.cameras.size()) + "]";
      if (!n.IsMap() || !n["name"] || !n["name"].IsScalar() || !n["x"] || !n["y"] || !n["yaw_deg"])
        throw std::runtime_error(path + ": " + where + " must be a map with name, x, y and yaw_deg");
      num(n, "x", x);
      num(n, "y", y);
      num(n, "yaw_deg", yaw);
      r.cameras.cameras.push_back(CameraDescription{ n["name"].as<std::string>(), { x, y, yaw * kDeg } });
    }
  }
  where = "laser";
  const YAML::Node l = section("laser");
  integer(l, "beams", r.laser.beams);
  num(l, "fov_deg", r.laser.fov, kDeg);
  num(l, "x", r.laser.mount.x);
  num(l, "y", r.laser.mount.y);
  num(l, "yaw_deg", r.laser.mount.theta, kDeg);
  num(l, "height", r.laser.height);
  num(l, "min_range", r.laser.min_range);
  num(l, "max_range", r.laser.max_range);
  num(l, "noise", r.laser.noise);
  num(l, "dropout", r.laser.dropout);
  num(l, "period", r.laser.period);
  if (l && l["no_return"])
  {
    const std::string value = l["no_return"].as<std::string>();
    if (value == "inf" || value == ".inf")
      r.laser.no_return = std::numeric_limits<double>::infinity();
    else if (value == "max_range")
      r.laser.no_return = r.laser.max_range;
    else
      num(l, "no_return", r.laser.no_return);
  }
  if (l && l["sees_through_windows"])
  {
    try
    {
      r.laser.sees_through_windows = l["sees_through_windows"].as<bool>();
    }
    catch (const YAML::Exception&)
    {
      throw std::runtime_error(path + ": laser.sees_through_windows must be true or false");
    }
  }
  try
  {
    r.validate();
  }
  catch (const std::invalid_argument& e)
  {
    throw std::runtime_error(path + ": " + e.what());
  }
  return r;
}

}  // namespace locale_sim
