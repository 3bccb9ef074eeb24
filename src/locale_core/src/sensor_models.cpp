#include "locale_core/sensor_models.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace locale_core
{
namespace
{
void requirePositive(int value, const char* name)
{
  if (value <= 0 || value > kMaxCertainty)
    throw std::invalid_argument(std::string(name) + " must be within 1..15, got " + std::to_string(value));
}

// Lines up to this many steps take the fast path. Their numerators 2 i minor + steps - 1 stay
// below 2^26 and their divisors 2 steps at most 2^13, so one shift of 26 + 13 makes
// floor(n / d) == (n * ceil(2^39 / d)) >> 39 exact, and n * ceil(2^39 / d) < 2^64.
constexpr int kMaxFastSteps = 4096;
constexpr int kFastShift = 39;

/// ceil(2^39 / (2 steps)) for steps 1..kMaxFastSteps, computed once: no division per ray.
uint64_t reciprocalOfTwice(int steps)
{
  static const std::vector<uint64_t> table = [] {
    std::vector<uint64_t> t(kMaxFastSteps + 1, 0);
    for (int k = 1; k <= kMaxFastSteps; ++k)
    {
      const uint64_t d = 2 * static_cast<uint64_t>(k);
      t[k] = ((uint64_t{ 1 } << kFastShift) + d - 1) / d;
    }
    return t;
  }();
  return table[steps];
}

CellIndex cellAlongAxis(const HimmGrid& grid, const Pose2D& from, double distance)
{
  return grid.cellOf(from.x + distance * std::cos(from.theta), from.y + distance * std::sin(from.theta));
}
}  // namespace

void HimmUpdateRules::validate() const
{
  requirePositive(hit_increment, "hit_increment");
  requirePositive(miss_decrement, "miss_decrement");
}

void InfraredModelOptions::validate() const
{
  requirePositive(detection_increment, "detection_increment");
  requirePositive(no_detection_decrement, "no_detection_decrement");
}

void BumperModelOptions::validate() const
{
  requirePositive(contact_increment, "contact_increment");
}

SonarModel::SonarModel(const HimmUpdateRules& rules) : rules_(rules)
{
  rules_.validate();
  for (int v = 0; v <= kMaxCertainty; ++v)
  {
    after_hit_[v] = static_cast<uint8_t>(std::clamp<int>(v + rules_.hit_increment, kMinCertainty, kMaxCertainty));
  }
}

SensorMount::SensorMount(const Pose2D& pose_on_robot)
  : pose(pose_on_robot), cos_theta(std::cos(pose_on_robot.theta)), sin_theta(std::sin(pose_on_robot.theta))
{
}

void SonarModel::insert(const RangeReading& reading, HimmGrid* grid) const
{
  insertAlong(reading.sensor.x, reading.sensor.y, std::cos(reading.sensor.theta), std::sin(reading.sensor.theta),
              reading.range, reading.max_range, grid);
}

void SonarModel::insertRing(const Pose2D& robot, const std::vector<SensorMount>& mounts, const float* ranges,
                            double max_range, HimmGrid* grid) const
{
  const double c = std::cos(robot.theta), s = std::sin(robot.theta);
  for (size_t k = 0; k < mounts.size(); ++k)
  {
    const SensorMount& m = mounts[k];
    insertAlong(robot.x + c * m.pose.x - s * m.pose.y, robot.y + s * m.pose.x + c * m.pose.y,
                c * m.cos_theta - s * m.sin_theta, s * m.cos_theta + c * m.sin_theta, ranges[k], max_range, grid);
  }
}

void SonarModel::insertAlong(double x, double y, double dir_x, double dir_y, double range, double max_range,
                             HimmGrid* grid) const
{
  const bool echo = range < max_range;  // +Inf and max range both mean no echo
  const double distance = echo ? range : max_range;
  const CellIndex start = grid->cellOf(x, y);
  const CellIndex end = grid->cellOf(x + distance * dir_x, y + distance * dir_y);

  const LineSteps line(start, end);
  if (line.steps <= kMaxFastSteps && grid->contains(start) && grid->contains(end))
  {
    // Fast path: a line between two cells inside the grid stays inside it, so address cells by
    // offset. Bresenham's minor coordinate after i steps has the closed form
    // floor((2 i minor + steps - 1) / (2 steps)); the division is an exact multiply and shift
    // (Granlund-Montgomery, see kFastShift), so no step waits on the one before.
    const ptrdiff_t width = grid->width();
    const ptrdiff_t major = line.x_major ? line.major_sign : line.major_sign * width;
    const ptrdiff_t minor = line.x_major ? line.minor_sign * width : line.minor_sign;
    uint8_t* const first = grid->data() + start.y * width + start.x;
    // Locals, not members: a uint8_t store may alias anything, which would force reloads per cell.
    // max(v, d + 1) - d is clamp(v - d, 1, 15) for every v in 0..15.
    const int decrement = rules_.miss_decrement, floor_before = decrement + 1;
    const int steps = line.steps;
    if (steps > 0)
    {
      const uint64_t reciprocal = reciprocalOfTwice(steps);
      const uint64_t numerator_step = static_cast<uint64_t>(line.twice_minor);
      uint64_t numerator = static_cast<uint64_t>(steps - 1);
      // Free space first, up to but not including the hit cell.
      for (int i = 0; i < steps; ++i)
      {
        uint8_t* cell = first + i * major + static_cast<ptrdiff_t>((numerator * reciprocal) >> kFastShift) * minor;
        *cell = static_cast<uint8_t>(std::max<int>(*cell, floor_before) - decrement);
        numerator += numerator_step;
      }
    }
    if (echo)
    {
      uint8_t* hit = first + steps * major + (line.twice_minor / 2) * minor;
      *hit = after_hit_[*hit];
      if (rules_.growth_rate_operator)
        grid->applyGrowthRateOperator(end);
    }
    return;
  }
  // A ray that leaves the grid: the same line, bounds-checked per cell.
  forEachCellOnLine(start, end, [&](const CellIndex& c) {
    if (!(c == end))
      grid->add(c, -rules_.miss_decrement);
  });
  if (echo && grid->add(end, rules_.hit_increment) && rules_.growth_rate_operator)
    grid->applyGrowthRateOperator(end);
}

InfraredModel::InfraredModel(const InfraredModelOptions& options) : options_(options)
{
  options_.validate();
}

void InfraredModel::insert(const ProximityReading& reading, HimmGrid* grid) const
{
  const int delta = reading.detected ? options_.detection_increment : -options_.no_detection_decrement;
  forEachCellOnLine(cellAlongAxis(*grid, reading.sensor, reading.min_range),
                    cellAlongAxis(*grid, reading.sensor, reading.line_length),
                    [&](const CellIndex& c) { grid->add(c, delta); });
}

BumperModel::BumperModel(const BumperModelOptions& options) : options_(options)
{
  options_.validate();
}

void BumperModel::insert(const ContactReading& reading, HimmGrid* grid) const
{
  if (reading.contact)
    grid->add(grid->cellOf(reading.contact_point.x, reading.contact_point.y), options_.contact_increment);
}

}  // namespace locale_core
