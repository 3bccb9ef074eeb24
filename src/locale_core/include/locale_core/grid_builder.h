#pragma once
/**
 * @file grid_builder.h
 * @brief The one way a locale's grids are built from readings: a reading in its sensor's own frame and
 * the sensor's pose in the locale frame go in; the sensor's grid changes by its model (sensor_models.h).
 *
 * The mapper's plugins, bag_to_maps, the simulator's dataset builder, the CARMEN and rawlog replays and
 * the MRPT metric map all insert through SensorGridInserter, so a change to how a kind of reading is
 * inserted is made here once. It is also the one guard: a reading or pose that is not finite, or a ray
 * longer than kMaxRayLength, never reaches a grid.
 */
#include <limits>
#include <string>
#include <vector>

#include "locale_core/himm_grid.h"
#include "locale_core/locale_map_io.h"
#include "locale_core/reading_checks.h"
#include "locale_core/sensor_models.h"

namespace locale_core
{
/// Which model a sensor's readings update its grid by.
enum class SensorModelKind
{
  kRange,      ///< sonar, a laser beam, a camera's line of sight: HIMM along the ray (SonarModel)
  kProximity,  ///< a binary proximity detector (IR): its detection line (InfraredModel)
  kContact,    ///< a bumper: its contact point (BumperModel)
};

/**
 * @brief How far a range sensor's readings act on its grid. Real lasers see through open doors and
 * windows far beyond the locale, and mark a beam with no return by a value of their own: these say how
 * much of such beams a map takes.
 */
struct RangeLimits
{
  /// m: a reading at or beyond it only clears, up to it; 0: up to each reading's own max_range.
  double range_limit = 0.0;
  /// m: how far a reading with no return (REP-117 +Inf, a range at max_range, a log's no-return value)
  /// clears; +Inf: up to the range limit (the HIMM rule); 0: not at all.
  double no_return_clear = std::numeric_limits<double>::infinity();

  /// @throws std::invalid_argument naming the field.
  void validate() const;
};

/// One sensor's grid: its name (the saved frame's) and its model with that model's options.
struct SensorGridSpec
{
  std::string name;
  SensorModelKind model = SensorModelKind::kRange;
  HimmUpdateRules rules;           ///< kRange
  RangeLimits limits;              ///< kRange
  InfraredModelOptions infrared;   ///< kProximity
  double line_length = 0.0;        ///< kProximity: m from the sensor to the line's end; 0: each reading's max range
  BumperModelOptions bumper;       ///< kContact

  /// @throws std::invalid_argument naming the sensor and the field.
  void validate() const;
};

/// A reading in its sensor's own frame. Ranges follow REP-117 (range_class); a bumper has `contact`.
struct SensorReading
{
  RangeClass range_class = RangeClass::kInRange;
  double range = 0.0;      ///< m along the ray
  double min_range = 0.0;  ///< m: a kProximity line starts here; a kDetectionTooClose range is taken as it
  double max_range = 0.0;  ///< m: a kRange reading at or beyond it only clears (no echo); +Inf for sight lines
  double bearing = 0.0;    ///< rad to the left of the sensor's axis (a laser beam, a camera's line of sight)
  bool contact = false;    ///< kContact
};

/// A ROS-style range (REP-117: +Inf nothing, -Inf too close, NaN invalid), classified by the sensor's
/// limits; a range at max_range is no return too (drivers write one for a beam that saw nothing).
SensorReading rangeReading(double range, double min_range, double max_range, double bearing = 0.0);

/// A range from a log (CARMEN, rawlog): NaN or negative is invalid; at or beyond max_range (the log's
/// no-return value or its sensor's maximum), no return.
SensorReading logRangeReading(double range, double max_range, double bearing = 0.0);

/// A binary proximity reading: a detection or not, its line from min_range to max_range.
SensorReading proximityReading(bool detected, double min_range, double max_range);

/// A bumper pressed or released (the reading's frame is at its contact point).
SensorReading contactReading(bool contact);

/**
 * @brief An edge motion vision located `depth` m ahead along the optical axis and `lateral` m to its left,
 * as a line of sight from the optical centre: +3 at the edge, -1 before it, no maximum range.
 */
SensorReading lineOfSight(double depth, double lateral, double min_depth);

/// What became of a reading.
enum class InsertOutcome
{
  kInserted,
  kRejectedReading,  ///< NaN, negative or out-of-limits range (REP-117 classes), or a bad limit
  kRejectedPose,     ///< the sensor pose is not finite or lies more than kMaxCoordinate from the grid
  kRejectedRay,      ///< the ray to trace is not finite or longer than kMaxRayLength
};
const char* outcomeName(InsertOutcome outcome);

/// m: no sensor of the stack sees farther; a longer ray is a corrupt reading.
constexpr double kMaxRayLength = 1000.0;
/// m: a sensor pose farther than this from the grid's origin is a corrupt pose.
constexpr double kMaxCoordinate = 1.0e6;

/**
 * @brief How one sensor's readings change a grid: the guard, then the spec's model. Stateless, so one
 * inserter serves any grid (the mapper plugin's, the MRPT metric map's, a builder's).
 */
class SensorGridInserter
{
public:
  /// @throws std::invalid_argument for a bad spec.
  explicit SensorGridInserter(const SensorGridSpec& spec);

  /// A reading of this sensor standing at `sensor` (its pose in the grid's frame).
  InsertOutcome insert(const Pose2D& sensor, const SensorReading& reading, HimmGrid* grid) const;

  const SensorGridSpec& spec() const { return spec_; }

private:
  SensorGridSpec spec_;
  SonarModel range_;
  InfraredModel proximity_;
  BumperModel contact_;
};

/// One sensor's grid with its inserter, counting what it took.
class SensorGridBuilder
{
public:
  /// @throws std::invalid_argument for a bad spec or geometry.
  SensorGridBuilder(const SensorGridSpec& spec, const GridGeometry& geometry);

  InsertOutcome insert(const Pose2D& sensor, const SensorReading& reading)
  {
    const InsertOutcome outcome = inserter_.insert(sensor, reading, &grid_);
    inserted_ += outcome == InsertOutcome::kInserted;
    return outcome;
  }

  const std::string& name() const { return inserter_.spec().name; }
  const HimmGrid& grid() const { return grid_; }
  /// Readings inserted since the start or the last clear().
  size_t inserted() const { return inserted_; }
  void clear();

private:
  SensorGridInserter inserter_;
  HimmGrid grid_;
  size_t inserted_ = 0;
};

/// A locale's grids: one SensorGridBuilder per named sensor, all of one geometry.
class LocaleGridBuilder
{
public:
  /// @throws std::invalid_argument for a bad spec, a repeated sensor name or a bad geometry.
  LocaleGridBuilder(const std::vector<SensorGridSpec>& sensors, const GridGeometry& geometry);

  /// The index of a sensor by name, for insert(); -1 if there is none.
  int indexOf(const std::string& sensor) const;
  /// @pre 0 <= sensor < size()
  InsertOutcome insert(int sensor, const Pose2D& pose, const SensorReading& reading)
  {
    return sensors_[static_cast<size_t>(sensor)].insert(pose, reading);
  }
  /// @throws std::out_of_range naming an unknown sensor.
  InsertOutcome insert(const std::string& sensor, const Pose2D& pose, const SensorReading& reading);

  int size() const { return static_cast<int>(sensors_.size()); }
  const SensorGridBuilder& sensor(int k) const { return sensors_[static_cast<size_t>(k)]; }
  /// The grids in the sensors' order, to save (locale_map_io.h); only those that took a reading when
  /// `only_used`.
  std::vector<SensorGrid> grids(bool only_used = false) const;

private:
  std::vector<SensorGridBuilder> sensors_;
};

}  // namespace locale_core
