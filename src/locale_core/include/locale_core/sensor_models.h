/**
 * @file sensor_models.h
 * @brief How one reading of each sensor type updates a HIMM grid (thesis section 3.2).
 *
 * One model per kind of sensor, in the spirit of cartographer's RangeDataInserterInterface: a
 * reading already placed in the locale frame goes in, cells of one grid change. No ROS here.
 */
#pragma once

#include <array>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "locale_core/himm_grid.h"

namespace locale_core
{
/**
 * @brief The steps of a Bresenham line between two cells: one cell per step along the major axis,
 * a step along the minor axis whenever the error term says so.
 *
 * Both the bounds-checked traversal below and the sonar model's fast path step with this one rule,
 * so they visit exactly the same cells.
 */
struct LineSteps
{
  LineSteps(const CellIndex& from, const CellIndex& to)
  {
    const int adx = std::abs(to.x - from.x), ady = std::abs(to.y - from.y);
    x_major = adx >= ady;
    major_sign = x_major ? (to.x >= from.x ? 1 : -1) : (to.y >= from.y ? 1 : -1);
    minor_sign = x_major ? (to.y >= from.y ? 1 : -1) : (to.x >= from.x ? 1 : -1);
    steps = x_major ? adx : ady;
    const int minor = x_major ? ady : adx;
    twice_minor = 2 * minor;
    twice_major = 2 * steps;
    initial_error = twice_minor - steps;
  }
  bool x_major;
  int major_sign, minor_sign;
  int steps;  ///< cells on the line minus one
  int twice_minor, twice_major, initial_error;
};

/// Visits every cell of the line from `from` to `to`, both included, in order; cells may lie outside any grid.
template <class Visitor>
inline void forEachCellOnLine(const CellIndex& from, const CellIndex& to, Visitor&& visit)
{
  const LineSteps line(from, to);
  CellIndex c = from;
  int error = line.initial_error;
  for (int i = 0; i < line.steps; ++i)
  {
    visit(c);
    if (error > 0)
    {
      (line.x_major ? c.y : c.x) += line.minor_sign;
      error -= line.twice_major;
    }
    error += line.twice_minor;
    (line.x_major ? c.x : c.y) += line.major_sign;
  }
  visit(to);
}

/// Increments and decrements of the HIMM rules; defaults are Borenstein & Koren's.
struct HimmUpdateRules
{
  int hit_increment = 3;              ///< added to the cell at the sensed distance
  int miss_decrement = 1;             ///< subtracted from each cell between sensor and hit
  bool growth_rate_operator = false;  ///< apply the 3x3 growth-rate operator to each hit cell

  /// @throws std::invalid_argument naming the field.
  void validate() const;
};

/// A range reading placed in the locale frame: the sensor's own pose and the sensed distance.
struct RangeReading
{
  Pose2D sensor;           ///< pose of the transducer itself (rays start here, not at the robot centre)
  double range = 0.0;      ///< metres; >= max_range (or +Inf) means no echo
  double max_range = 0.0;  ///< metres
};

/// Where a transducer sits on the robot, with its direction cosines computed once.
struct SensorMount
{
  explicit SensorMount(const Pose2D& pose_on_robot);
  Pose2D pose;  ///< in the robot's base frame
  double cos_theta, sin_theta;
};

/**
 * @brief Sonar: the cell on the acoustic axis at the sensed distance gets +3; every cell from the
 * sensor up to (not including) it gets -1. A reading at maximum range (no echo) only clears, up to
 * (not including) the cell at maximum range.
 */
class SonarModel
{
public:
  explicit SonarModel(const HimmUpdateRules& rules = HimmUpdateRules());
  /// @pre reading.range >= 0 and not NaN (the caller rejects bad readings).
  void insert(const RangeReading& reading, HimmGrid* grid) const;

  /**
   * @brief A whole ring at once: mount k read ranges[k] while the robot stood at `robot`.
   * The same cells as insert() of each composed reading; one sine and cosine per ring.
   * @pre ranges holds mounts.size() values, each >= 0 and not NaN.
   */
  void insertRing(const Pose2D& robot, const std::vector<SensorMount>& mounts, const float* ranges,
                  double max_range, HimmGrid* grid) const;

  const HimmUpdateRules& rules() const { return rules_; }

private:
  /// The rule itself, for a ray from (x, y) along the unit vector (dir_x, dir_y).
  void insertAlong(double x, double y, double dir_x, double dir_y, double range, double max_range,
                   HimmGrid* grid) const;

  HimmUpdateRules rules_;
  // Clamped result of a hit for each certainty value 0..15.
  std::array<uint8_t, 16> after_hit_;
};

/// A binary proximity reading (REP-117) placed in the locale frame.
struct ProximityReading
{
  Pose2D sensor;             ///< pose of the detector
  bool detected = false;     ///< an object is within the detection line
  double min_range = 0.0;    ///< metres, where the detection line starts
  double line_length = 0.5;  ///< metres from the sensor, where it ends
};

struct InfraredModelOptions
{
  int detection_increment = 1;     ///< added to each cell of the line on a detection
  int no_detection_decrement = 1;  ///< subtracted from each cell of the line otherwise
  void validate() const;
};

/**
 * @brief IR proximity detector (thesis Figure 3.31): every cell on the short line in front of the
 * sensor, from min_range to line_length, is incremented on a detection and decremented otherwise.
 */
class InfraredModel
{
public:
  explicit InfraredModel(const InfraredModelOptions& options = InfraredModelOptions());
  void insert(const ProximityReading& reading, HimmGrid* grid) const;

private:
  InfraredModelOptions options_;
};

/// A tactile reading: the pose of the bumper's contact point in the locale frame.
struct ContactReading
{
  Pose2D contact_point;
  bool contact = false;
};

struct BumperModelOptions
{
  int contact_increment = 3;  ///< added to the contact cell on a contact
  void validate() const;
};

/**
 * @brief Bumper (thesis Figure 3.34): a contact increments the cell at the bumper's contact point.
 * A released bumper says nothing about the world and changes nothing.
 */
class BumperModel
{
public:
  explicit BumperModel(const BumperModelOptions& options = BumperModelOptions());
  void insert(const ContactReading& reading, HimmGrid* grid) const;

private:
  BumperModelOptions options_;
};

}  // namespace locale_core
