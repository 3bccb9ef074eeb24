#include "locale_core/grid_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace locale_core
{
namespace
{
bool withinReach(double distance)
{
  return distance >= 0.0 && distance <= kMaxRayLength;  // false for NaN
}
}  // namespace

void RangeLimits::validate() const
{
  if (!(range_limit >= 0.0 && range_limit <= kMaxRayLength))
    throw std::invalid_argument("range_limit must be within 0..1000 m (0: each reading's max_range), got " +
                                std::to_string(range_limit));
  if (!(no_return_clear >= 0.0))
    throw std::invalid_argument("no_return_clear must be >= 0 m (0: a beam with no return clears nothing), got " +
                                std::to_string(no_return_clear));
}

void SensorGridSpec::validate() const
{
  try
  {
    validateMapName(name, "sensor name");
    rules.validate();
    limits.validate();
    infrared.validate();
    bumper.validate();
    if (!(line_length >= 0.0 && line_length <= kMaxRayLength))
      throw std::invalid_argument("line_length must be within 0..1000 m (0: each reading's max_range), got " +
                                  std::to_string(line_length));
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument("sensor '" + name + "': " + e.what());
  }
}

SensorReading rangeReading(double range, double min_range, double max_range, double bearing)
{
  SensorReading r;
  r.range_class = classifyRange(range, min_range, max_range);
  if (r.range_class == RangeClass::kInRange && range >= max_range)
    r.range_class = RangeClass::kNoDetection;
  r.range = range;
  r.min_range = min_range;
  r.max_range = max_range;
  r.bearing = bearing;
  return r;
}

SensorReading logRangeReading(double range, double max_range, double bearing)
{
  SensorReading r;
  r.range_class = std::isnan(range) || range < 0.0 ? RangeClass::kNaN
                  : range >= max_range             ? RangeClass::kNoDetection
                                                   : RangeClass::kInRange;
  r.range = range;
  r.max_range = max_range;
  r.bearing = bearing;
  return r;
}

SensorReading proximityReading(bool detected, double min_range, double max_range)
{
  SensorReading r;
  r.range_class = detected ? RangeClass::kDetectionTooClose : RangeClass::kNoDetection;
  r.range = detected ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  r.min_range = min_range;
  r.max_range = max_range;
  return r;
}

SensorReading contactReading(bool contact)
{
  SensorReading r;
  r.contact = contact;
  return r;
}

SensorReading lineOfSight(double depth, double lateral, double min_depth)
{
  SensorReading r;
  r.bearing = std::atan2(lateral, depth);
  r.range = std::hypot(depth, lateral);
  r.min_range = min_depth;
  r.max_range = std::numeric_limits<double>::infinity();
  return r;
}

const char* outcomeName(InsertOutcome outcome)
{
  switch (outcome)
  {
    case InsertOutcome::kInserted:
      return "inserted";
    case InsertOutcome::kRejectedReading:
      return "bad reading";
    case InsertOutcome::kRejectedPose:
      return "bad sensor pose";
    case InsertOutcome::kRejectedRay:
      return "bad ray length";
  }
  return "unknown";
}

SensorGridInserter::SensorGridInserter(const SensorGridSpec& spec)
  : spec_((spec.validate(), spec)), range_(spec.rules), proximity_(spec.infrared), contact_(spec.bumper)
{
}

InsertOutcome SensorGridInserter::insert(const Pose2D& sensor, const SensorReading& reading, HimmGrid* grid) const
{
  if (!isUsable(reading.range_class))
    return InsertOutcome::kRejectedReading;
  Pose2D ray = sensor;
  ray.theta += reading.bearing;
  if (!ray.isFinite() || std::abs(ray.x) > kMaxCoordinate || std::abs(ray.y) > kMaxCoordinate)
    return InsertOutcome::kRejectedPose;
  switch (spec_.model)
  {
    case SensorModelKind::kRange:
    {
      const double limit = spec_.limits.range_limit > 0.0 ? std::min(spec_.limits.range_limit, reading.max_range)
                                                          : reading.max_range;
      if (reading.range_class == RangeClass::kNoDetection)
      {
        const double clear = std::min(spec_.limits.no_return_clear, limit);
        if (!withinReach(clear))
          return InsertOutcome::kRejectedRay;
        if (clear > 0.0)
          range_.insert(RangeReading{ ray, std::numeric_limits<double>::infinity(), clear }, grid);
        break;
      }
      // -Inf: closer than the sensor can time, the nearest it reports; an echo beyond the limit only clears.
      const double range =
          reading.range_class == RangeClass::kDetectionTooClose ? reading.min_range : reading.range;
      if (!withinReach(range < limit ? range : limit))
        return InsertOutcome::kRejectedRay;
      range_.insert(RangeReading{ ray, range, limit }, grid);
      break;
    }
    case SensorModelKind::kProximity:
    {
      const double end = spec_.line_length > 0.0 ? spec_.line_length : reading.max_range;
      if (!withinReach(reading.min_range) || !withinReach(end))
        return InsertOutcome::kRejectedRay;
      proximity_.insert(ProximityReading{ ray, reading.range_class != RangeClass::kNoDetection, reading.min_range, end },
                        grid);
      break;
    }
    case SensorModelKind::kContact:
      contact_.insert(ContactReading{ ray, reading.contact }, grid);
      break;
  }
  return InsertOutcome::kInserted;
}

SensorGridBuilder::SensorGridBuilder(const SensorGridSpec& spec, const GridGeometry& geometry)
  : inserter_(spec), grid_(geometry)
{
}

void SensorGridBuilder::clear()
{
  grid_.clear();
  inserted_ = 0;
}

LocaleGridBuilder::LocaleGridBuilder(const std::vector<SensorGridSpec>& sensors, const GridGeometry& geometry)
{
  for (const SensorGridSpec& spec : sensors)
  {
    if (indexOf(spec.name) >= 0)
      throw std::invalid_argument("sensor '" + spec.name + "' is named twice");
    sensors_.emplace_back(spec, geometry);
  }
}

int LocaleGridBuilder::indexOf(const std::string& sensor) const
{
  for (size_t k = 0; k < sensors_.size(); ++k)
    if (sensors_[k].name() == sensor)
      return static_cast<int>(k);
  return -1;
}

InsertOutcome LocaleGridBuilder::insert(const std::string& sensor, const Pose2D& pose, const SensorReading& reading)
{
  const int k = indexOf(sensor);
  if (k < 0)
    throw std::out_of_range("no grid for sensor '" + sensor + "'");
  return insert(k, pose, reading);
}

std::vector<SensorGrid> LocaleGridBuilder::grids(bool only_used) const
{
  std::vector<SensorGrid> out;
  for (const SensorGridBuilder& s : sensors_)
    if (!only_used || s.inserted() > 0)
      out.push_back(SensorGrid{ s.name(), s.grid() });
  return out;
}

}  // namespace locale_core
