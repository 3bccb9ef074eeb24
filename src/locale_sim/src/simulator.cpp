#include "locale_sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace locale_sim
{
using locale_core::direction;

namespace
{
/// SplitMix64: independent seeds for the noise streams from one master seed.
uint64_t splitmix(uint64_t& state)
{
  uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double gaussian(std::mt19937_64& rng, double sigma)
{
  return sigma > 0.0 ? std::normal_distribution<double>(0.0, sigma)(rng) : 0.0;
}

bool chance(std::mt19937_64& rng, double p)
{
  return p > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng) < p;
}

double approach(double current, double target, double max_change)
{
  return current + std::clamp(target - current, -max_change, max_change);
}

/// Exact integration of a constant (v, w) over dt.
Pose2D integrate(const Pose2D& p, double distance, double rotation)
{
  if (std::abs(rotation) < 1e-9)
    return { p.x + distance * std::cos(p.theta), p.y + distance * std::sin(p.theta), p.theta };
  const double r = distance / rotation;
  const double theta = p.theta + rotation;
  return { p.x + r * (std::sin(theta) - std::sin(p.theta)), p.y - r * (std::cos(theta) - std::cos(p.theta)),
           locale_core::normalizeAngle(theta) };
}
}  // namespace

Simulator::Simulator(const World& world, const RobotDescription& robot, const Pose2D& start,
                     const SimulatorOptions& options)
  : world_(world), robot_(robot), options_(options), truth_(start), odometry_(start)
{
  robot_.validate();
  if (!(options_.physics_step > 0.0 && options_.physics_step <= 0.1))
    throw std::invalid_argument("physics_step must be within (0, 0.1] s");
  if (world_.clearance(start.position(), robot_.bumpers.height, 1.0) < robot_.base.radius)
    throw std::invalid_argument("the start pose (" + std::to_string(start.x) + ", " + std::to_string(start.y) +
                                ") puts the robot inside an obstacle");
  switches_.sonar_active = robot_.sonar.count;
  switches_.sonar_timeout = robot_.sonar.max_range;
  setSwitches(switches_);
  // Each sensor first fires one period in.
  next_sonar_ = robot_.sonar.group_period;
  next_infrared_ = robot_.infrared.period;
  next_bumpers_ = robot_.bumpers.period;
  next_camera_ = robot_.cameras.period;
  uint64_t state = options_.seed;
  motion_rng_.seed(splitmix(state));
  sonar_rng_.seed(splitmix(state));
  infrared_rng_.seed(splitmix(state));
  camera_rng_.seed(splitmix(state));
  pixel_noise_rng_ = cv::RNG(splitmix(state));
  laser_rng_.seed(splitmix(state));  // after the others: a laser or people change no other stream
  people_rng_.seed(splitmix(state));
  next_laser_ = robot_.laser.period;
  if (options_.people < 0 || !(options_.people_radius > 0.0))
    throw std::invalid_argument("people must be >= 0 and people_radius > 0 m");
  placePeople();
}

namespace
{
constexpr double kPeopleFloorClearance = 0.35;  // m from a person's centre to anything they would walk into

bool walkable(const World& world, const Vec2& p)
{
  return world.clearance(p, 0.05, kPeopleFloorClearance + 0.1) >= kPeopleFloorClearance;
}
}  // namespace

Vec2 Simulator::randomPeoplePoint()
{
  // Uniform over the disc: the radius as the root of a uniform draw, then the bearing.
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double r = options_.people_radius * std::sqrt(unit(people_rng_));
  const double a = 2.0 * M_PI * unit(people_rng_);
  return options_.people_centre + Vec2{ r * std::cos(a), r * std::sin(a) };
}

bool Simulator::pickGoal(Person* person)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int attempt = 0; attempt < 50; ++attempt)
  {
    const Vec2 goal = randomPeoplePoint();
    if (!walkable(world_, goal))
      continue;
    const double length = (goal - person->position).norm();
    bool free = true;
    for (double s = 0.2; s < length && free; s += 0.2)
      free = walkable(world_, person->position + (goal - person->position) * (s / length));
    if (free)
    {
      person->goal = goal;
      person->speed = 0.6 + 0.6 * unit(people_rng_);
      return true;
    }
  }
  return false;
}

void Simulator::placePeople()
{
  people_.clear();
  for (int k = 0; k < options_.people; ++k)
  {
    Person person;
    for (int attempt = 0; attempt < 200; ++attempt)
    {
      person.position = randomPeoplePoint();
      if (walkable(world_, person.position) && (person.position - truth_.position()).norm() > 1.5)
        break;
    }
    person.goal = person.position;
    pickGoal(&person);
    people_.push_back(person);
  }
}

void Simulator::movePeople(double dt)
{
  for (Person& p : people_)
  {
    if (p.wait > 0.0)
    {
      p.wait -= dt;
      continue;
    }
    const Vec2 to = p.goal - p.position;
    const double left = to.norm();
    if (left < 1e-6)
    {
      p.wait = 3.0 * std::uniform_real_distribution<double>(0.0, 1.0)(people_rng_);
      pickGoal(&p);
      continue;
    }
    const double step = std::min(left, p.speed * dt);
    const Vec2 next = p.position + to * (step / left);
    if ((next - truth_.position()).norm() < robot_.base.radius + 0.5)
      continue;  // people let the robot pass
    p.position = next;
  }
}

double Simulator::personDistance(const Vec2& origin, double angle, double max_range) const
{
  double best = std::numeric_limits<double>::infinity();
  const Vec2 dir = direction(angle);
  for (const Person& p : people_)
  {
    // |origin + t dir - centre| = radius, the nearer root in front of the origin.
    const Vec2 d = origin - p.position;
    const double b = d.dot(dir), c = d.dot(d) - kPersonRadius * kPersonRadius;
    const double disc = b * b - c;
    if (disc < 0.0)
      continue;
    const double t = -b - std::sqrt(disc);
    if (t >= 0.0 && t < max_range)
      best = std::min(best, t);
  }
  return best;
}

LaserScan Simulator::fireLaser()
{
  const LaserDescription& l = robot_.laser;
  LaserScan scan;
  scan.angle_min = l.bearing(0);
  scan.angle_increment = l.increment();
  scan.min_range = l.min_range;
  scan.max_range = l.max_range;
  scan.ranges.resize(static_cast<size_t>(std::max(0, l.beams)));
  const Pose2D sensor = truth_.compose(l.mount);
  for (int i = 0; i < l.beams; ++i)
  {
    const double angle = sensor.theta + l.bearing(i);
    RayHit hit;
    double range = world_.castRay(sensor.position(), angle, l.max_range, l.height, &hit, -1, l.sees_through_windows)
                       ? hit.distance
                       : std::numeric_limits<double>::infinity();
    range = std::min(range, personDistance(sensor.position(), angle, l.max_range));
    if (std::isfinite(range))
      range = std::max(l.min_range, range + gaussian(laser_rng_, l.noise));
    if (!std::isfinite(range) || range >= l.max_range || chance(laser_rng_, l.dropout))
      range = l.no_return;
    scan.ranges[static_cast<size_t>(i)] = static_cast<float>(range);
  }
  return scan;
}

void Simulator::setSwitches(const SensorSwitches& switches)
{
  const SonarDescription& s = robot_.sonar;
  if (switches.sonar_active < 0 || switches.sonar_active > s.count)
    throw std::invalid_argument("sonar_active must be within 0.." + std::to_string(s.count));
  if (!(switches.sonar_timeout >= 0.0))
    throw std::invalid_argument("sonar_timeout must be >= 0 m");
  switches_ = switches;
  // The active transducers are those whose mount points closest to straight ahead.
  std::vector<std::pair<double, int>> by_angle;
  for (int k = 0; k < s.count; ++k)
    by_angle.emplace_back(std::abs(robot_.sonarMount(k).theta), k);
  std::stable_sort(by_angle.begin(), by_angle.end());
  sonar_active_.assign(s.count, false);
  for (int i = 0; i < switches.sonar_active; ++i)
    sonar_active_[by_angle[i].second] = true;
}

void Simulator::reset(const Pose2D& pose)
{
  truth_ = odometry_ = pose;
  speed_ = turn_rate_ = cmd_speed_ = cmd_turn_rate_ = 0.0;
  blocked_ = false;
}

void Simulator::carry(const Pose2D& pose)
{
  if (world_.clearance(pose.position(), robot_.bumpers.height, 1.0) < robot_.base.radius)
    throw std::invalid_argument("cannot carry the robot to (" + std::to_string(pose.x) + ", " +
                                std::to_string(pose.y) + "): it would stand inside an obstacle");
  truth_ = pose;  // the odometry goes on from where it was
  speed_ = turn_rate_ = cmd_speed_ = cmd_turn_rate_ = 0.0;
  blocked_ = false;
}

void Simulator::setCommand(double speed, double turn_rate)
{
  cmd_speed_ = std::clamp(speed, -robot_.base.max_speed, robot_.base.max_speed);
  cmd_turn_rate_ = std::clamp(turn_rate, -robot_.base.max_turn_rate, robot_.base.max_turn_rate);
}

void Simulator::stepPhysics(double dt)
{
  const BaseDescription& b = robot_.base;
  speed_ = approach(speed_, cmd_speed_, b.max_accel * dt);
  turn_rate_ = approach(turn_rate_, cmd_turn_rate_, b.max_turn_accel * dt);
  const double distance = speed_ * dt, rotation = turn_rate_ * dt;

  const Pose2D next = integrate(truth_, distance, rotation);
  // A turn on the spot is always possible; a move that brings the footprint closer than its radius
  // to a surface is not: the robot stalls (a real base's motors would, or it would push the bumper).
  const double clearance_now = world_.clearance(truth_.position(), robot_.bumpers.height, b.radius + 0.5);
  const double clearance_next = world_.clearance(next.position(), robot_.bumpers.height, b.radius + 0.5);
  blocked_ = clearance_next < b.radius && clearance_next < clearance_now;
  double left = 0.0, right = 0.0;  // true wheel travel
  if (!blocked_)
  {
    left = distance - rotation * b.wheel_base / 2;
    right = distance + rotation * b.wheel_base / 2;
    truth_ = next;
  }
  else
  {
    truth_ = integrate(truth_, 0.0, rotation);  // may still turn
    left = -rotation * b.wheel_base / 2;
    right = rotation * b.wheel_base / 2;
    speed_ = 0.0;
  }

  // Odometry: what the encoders report, integrated with the robot's own (slightly wrong) geometry.
  const OdometryNoise& n = robot_.odometry;
  auto measure = [&](double travel, double scale_error) {
    double m = travel * (1.0 + scale_error) + gaussian(motion_rng_, n.encoder_noise * std::abs(travel));
    if (chance(motion_rng_, n.slip_probability))
      m *= 1.0 + (chance(motion_rng_, 0.5) ? n.slip_fraction : -n.slip_fraction);
    return m;
  };
  const double measured_left = measure(left, n.left_scale_error);
  const double measured_right = measure(right, n.right_scale_error);
  const double believed_base = b.wheel_base * (1.0 + n.wheel_base_error);
  odometry_ = integrate(odometry_, (measured_left + measured_right) / 2, (measured_right - measured_left) / believed_base);
  if (!people_.empty())
    movePeople(dt);
  time_ += dt;
}

void Simulator::run(double duration, SensorSink* sink, Controller* controller)
{
  const double end = time_ + duration - 1e-9;
  const RobotDescription& r = robot_;
  while (time_ < end)
  {
    if (controller)
    {
      double v = 0.0, w = 0.0;
      controller->command(time_, truth_, blocked_, &v, &w);
      setCommand(v, w);
    }
    stepPhysics(std::min(options_.physics_step, std::max(1e-6, end + 1e-9 - time_)));
    if (sink)
      sink->onMotion(time_, odometry_, truth_, speed_, turn_rate_);
    if (options_.sonar && time_ + 1e-9 >= next_sonar_)
    {
      std::vector<SonarReading> group;
      for (int k = next_sonar_group_; k < r.sonar.count; k += r.sonar.firing_groups)
        if (sonar_active_[k])
          group.push_back(fireSonar(k));
      next_sonar_group_ = (next_sonar_group_ + 1) % r.sonar.firing_groups;
      next_sonar_ += r.sonar.group_period;
      if (sink && !group.empty())
        sink->onSonar(time_, group);
    }
    if (options_.infrared && switches_.infrared && r.infrared.count > 0 && time_ + 1e-9 >= next_infrared_)
    {
      std::vector<InfraredReading> readings;
      for (int k = 0; k < r.infrared.count; ++k)
        readings.push_back(readInfrared(k));
      next_infrared_ += r.infrared.period;
      if (sink)
        sink->onInfrared(time_, readings);
    }
    if (options_.bumpers && !r.bumpers.bumpers.empty() && time_ + 1e-9 >= next_bumpers_)
    {
      std::vector<BumperReading> readings;
      for (int k = 0; k < static_cast<int>(r.bumpers.bumpers.size()); ++k)
        readings.push_back(readBumper(k));
      next_bumpers_ += r.bumpers.period;
      if (sink)
        sink->onBumpers(time_, readings);
    }
    if (options_.cameras && switches_.vision && time_ + 1e-9 >= next_camera_)
    {
      for (int k = 0; k < static_cast<int>(r.cameras.cameras.size()); ++k)
      {
        if (!(options_.camera_mask & (1u << k)))
          continue;
        const CameraImage image = renderCamera(k);
        if (sink)
          sink->onCamera(time_, image);
      }
      next_camera_ += r.cameras.period;
    }
    if (options_.laser && r.laser.present() && time_ + 1e-9 >= next_laser_)
    {
      const LaserScan scan = fireLaser();
      next_laser_ += r.laser.period;
      if (sink)
        sink->onLaser(time_, scan);
    }
  }
}

double Simulator::sonarEcho(const Pose2D& sensor)
{
  const SonarDescription& s = robot_.sonar;
  double first = std::numeric_limits<double>::infinity();
  RayHit axis_hit;
  bool axis_met = false;
  for (int j = 0; j < s.cone_rays; ++j)
  {
    const double offset = s.cone_rays == 1 ? 0.0 : (static_cast<double>(j) / (s.cone_rays - 1) - 0.5) * s.cone;
    RayHit hit;
    const bool met = world_.castRay(sensor.position(), sensor.theta + offset, s.max_range, s.height, &hit);
    if (!people_.empty())  // a person in front of the surface echoes from any angle
    {
      const double person = personDistance(sensor.position(), sensor.theta + offset, met ? hit.distance : s.max_range);
      if (std::isfinite(person))
      {
        first = std::min(first, person);
        continue;
      }
    }
    if (!met)
      continue;
    if (j == s.cone_rays / 2)
    {
      axis_hit = hit;
      axis_met = true;
    }
    // A surface echoes a beam that meets it closer to its normal than its specular threshold.
    if (hit.incidence <= world_.specularThreshold(world_.surfaces()[hit.surface]))
      first = std::min(first, hit.distance);
  }
  if (std::isinf(first) && axis_met && chance(sonar_rng_, s.multipath_probability))
  {
    // Specular: the beam bounces off and may come back from a second surface, as a long range.
    const Vec2 dir = direction(sensor.theta);
    const Vec2 reflected = dir - axis_hit.normal * (2.0 * dir.dot(axis_hit.normal));
    RayHit second;
    if (world_.castRay(axis_hit.point, std::atan2(reflected.y, reflected.x), s.max_range - axis_hit.distance,
                       s.height, &second, axis_hit.surface) &&
        second.incidence <= world_.specularThreshold(world_.surfaces()[second.surface]))
    {
      const double path = axis_hit.distance + second.distance;
      if (path < s.max_range)
        first = path;
    }
  }
  return first;
}

SonarReading Simulator::fireSonar(int index)
{
  const SonarDescription& s = robot_.sonar;
  const Pose2D sensor = truth_.compose(robot_.sonarMount(index));
  double range = sonarEcho(sensor);
  if (std::isfinite(range))
  {
    range += gaussian(sonar_rng_, s.noise_base + s.noise_per_metre * range);
    range = std::max(range, s.min_range);
    if (chance(sonar_rng_, s.dropout) || range >= s.max_range || range > switches_.sonar_timeout)
      range = std::numeric_limits<double>::infinity();
  }
  return { index, range };
}

InfraredReading Simulator::readInfrared(int index)
{
  const InfraredDescription& d = robot_.infrared;
  const Pose2D sensor = truth_.compose(robot_.infraredMount(index));
  bool something = false;
  for (double offset : { -0.04, 0.0, 0.04 })  // a narrow beam: three rays 2.3 degrees apart
  {
    RayHit hit;
    if (world_.castRay(sensor.position(), sensor.theta + offset, d.max_range, d.height, &hit) &&
        hit.distance >= d.min_range)
      something = true;
  }
  const bool detected = something ? !chance(infrared_rng_, d.missed_detection) : chance(infrared_rng_, d.false_detection);
  return { index, detected };
}

BumperReading Simulator::readBumper(int index) const
{
  const BumperDescription& b = robot_.bumpers.bumpers.at(index);
  const double reach = robot_.base.radius + robot_.bumpers.contact_distance;
  // Sample the bumper's arc: contact where a surface is within contact_distance of the footprint.
  for (int j = 0; j <= 8; ++j)
  {
    const double a = truth_.theta + b.angle + (j / 8.0 - 0.5) * b.arc;
    const Vec2 p = truth_.position() + direction(a) * reach;
    if (world_.clearance(p, robot_.bumpers.height, 0.5) <= robot_.bumpers.contact_distance)
      return { index, true };
  }
  return { index, false };
}

CameraImage Simulator::renderCamera(int index)
{
  const CameraSet& c = robot_.cameras;
  const Pose2D camera = truth_.compose(c.cameras.at(index).mount);
  const double focal = (c.width / 2.0) / std::tan(c.fov / 2.0);
  std::vector<double> scanline(c.width);
  const double flicker = gaussian(camera_rng_, c.flicker);
  for (int u = 0; u < c.width; ++u)
  {
    // Column 0 is the image's left edge, which looks to the camera's left (positive yaw).
    const double angle = camera.theta + std::atan((c.width / 2.0 - (u + 0.5)) / focal);
    RayHit hit;
    double value = c.background;
    if (world_.castRay(camera.position(), angle, c.far, c.mount_height, &hit))
      value = world_.surfaces()[hit.surface].intensityAt(hit.along) / (1.0 + 0.03 * hit.distance);
    scanline[u] = value + flicker;
  }
  // Drawn per pixel with std::normal_distribution, this noise was three quarters of a dataset's time
  // (two cameras at 10 Hz, 256 x 32 pixels each); OpenCV's generator fills the whole image in one pass.
  cv::Mat noise(c.height, c.width, CV_32F);
  pixel_noise_rng_.fill(noise, cv::RNG::NORMAL, 0.0, c.brightness_noise);
  CameraImage image{ index, c.width, c.height, std::vector<uint8_t>(static_cast<size_t>(c.width) * c.height) };
  for (int v = 0; v < c.height; ++v)
  {
    const float* row_noise = noise.ptr<float>(v);
    uint8_t* pixels = image.pixels.data() + static_cast<size_t>(v) * c.width;
    for (int u = 0; u < c.width; ++u)  // rounded half up, clamped to the 8-bit range
      pixels[u] = static_cast<uint8_t>(std::clamp((scanline[u] + row_noise[u]) * 255.0, 0.0, 255.0) + 0.5);
  }
  return image;
}

}  // namespace locale_sim
