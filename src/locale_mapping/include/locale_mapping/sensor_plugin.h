/**
 * @file sensor_plugin.h
 * @brief Base class of the mapper's sensor plugins: one plugin per sensor type, each owning its grid.
 *
 * Loaded with pluginlib from the mapper's `plugins: [{name, type}]` list, the way costmap_2d loads
 * layers. Subscriber callbacks only check and buffer readings under a mutex; the mapper's update
 * cycle places them with tf2 and applies the core sensor model.
 */
#pragma once

#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/Header.h>
#include <tf2_ros/buffer.h>

#include <deque>
#include <mutex>
#include <string>
#include <vector>

#include <locale_msgs/SensorStatus.h>

#include "locale_core/himm_grid.h"
#include "locale_core/reading_checks.h"
#include "locale_core/sensor_models.h"

namespace locale_mapping
{
/// What the mapper shares with every plugin.
struct MapperContext
{
  std::string locale_frame = "odom";
  locale_core::GridGeometry geometry;
  locale_core::HimmUpdateRules rules;
  ros::Duration max_reading_age{ 1.0 };  ///< readings older than this (ROS time) are stale
  ros::Duration tf_wait{ 0.5 };          ///< how long a reading may wait for its transform
  tf2_ros::Buffer* tf = nullptr;
};

/// One reading, checked and waiting for its transform.
struct PendingReading
{
  std_msgs::Header header;
  locale_core::RangeClass range_class = locale_core::RangeClass::kInRange;
  double range = 0.0;
  double min_range = 0.0;
  double max_range = 0.0;
  bool contact = false;  ///< bumpers only
  /// Camera readings: header.frame_id is an optical frame (z along the optical axis, REP-103) and
  /// the reading lies `bearing` rad to the left of that axis.
  bool optical_frame = false;
  double bearing = 0.0;
  /// s the reading was already old when it was made (an EPI locates points up to a window late):
  /// added to max_reading_age for it.
  double delay = 0.0;
};

/// A Range message as a reading: its range classified per REP-117.
PendingReading rangeReading(const sensor_msgs::Range& msg);

/**
 * @brief Every beam_step-th beam of a scan as a narrow range reading along its own axis: bearing
 * angle_min + i angle_increment from the scanner frame's +x, stamped stamp + i time_increment (when
 * positive). Empty, with `problem` set, for a scan whose angles are not finite (or whose increment is 0
 * with more than one beam).
 */
std::vector<PendingReading> scanReadings(const sensor_msgs::LaserScan& msg, int beam_step, std::string* problem);

/// Whether a reading of this class goes into a grid (NaN, negative and out-of-limits ones do not).
bool insertable(locale_core::RangeClass range_class);

/**
 * @brief An accepted reading of a ray sensor (sonar, a laser beam) for the sonar model, the sensor at
 * `sensor` and the ray `bearing` to its left: +Inf (nothing within max range) as infinity, -Inf
 * (closer than it can time) as its min range, the nearest it can report.
 */
locale_core::RangeReading rayReading(const PendingReading& reading, const locale_core::Pose2D& sensor);

/// An accepted reading of a proximity detector (IR) for the IR model: a detection unless +Inf, the
/// detection line from its min range to `line_length`.
locale_core::ProximityReading proximityReading(const PendingReading& reading, const locale_core::Pose2D& sensor,
                                               double line_length);

class SensorPlugin
{
public:
  virtual ~SensorPlugin() = default;

  /**
   * @brief Stores the plugin's name and context, then calls onInitialize().
   * @throws std::invalid_argument naming a bad or missing parameter under ~/<name>/.
   */
  void initialize(const std::string& name, const std::string& type, const ros::NodeHandle& mapper_private_nh,
                  const MapperContext& context);

  /// Inserts the buffered readings whose transform is known; drops stale and untransformable ones.
  void update();

  /// Forgets the grid and the counters.
  void reset();
  /// While off, readings are counted as ignored and not buffered.
  void setScanning(bool scanning);

  const std::string& name() const { return name_; }
  /// A copy taken under the plugin's lock.
  locale_core::HimmGrid grid() const;
  locale_msgs::SensorStatus status() const;
  /// True once per change of the grid: the mapper republishes only then.
  bool takeChanged();

protected:
  /// Reads parameters under private_nh_ and subscribes. @throws std::invalid_argument
  virtual void onInitialize() = 0;
  /// Applies the sensor model to one accepted reading; sensor is its pose in the locale frame.
  virtual void insert(const PendingReading& reading, const locale_core::Pose2D& sensor,
                      locale_core::HimmGrid* grid) = 0;

  /// Rejects unusable ranges (counted, warned) and buffers the rest. Safe from any callback thread.
  void enqueue(const PendingReading& reading);
  /// Subscriber callback for range sensors: classifies the range (REP-117) and enqueues it.
  void enqueueRange(const sensor_msgs::Range::ConstPtr& msg);

  /// A required list of topic names, @throws std::invalid_argument if missing or empty.
  std::vector<std::string> topicsParameter() const;
  /// An optional positive int parameter; @throws std::invalid_argument if present and not in 1..15.
  int incrementParameter(const std::string& key, int default_value) const;
  /// Counts a message that cannot be used and warns (throttled) with the reason.
  void rejectBadInput(const std::string& reason);

  ros::NodeHandle private_nh_;  ///< ~/<plugin name>
  ros::NodeHandle nh_;          ///< the mapper's namespace, for topics
  MapperContext context_;
  std::vector<ros::Subscriber> subscribers_;

private:
  enum class Outcome
  {
    kInserted,
    kRetry,
    kDropped
  };
  Outcome place(const PendingReading& reading, const ros::Time& now, locale_core::Pose2D* pose);

  std::string name_, type_;
  mutable std::mutex mutex_;  // guards everything below
  std::deque<PendingReading> pending_;
  locale_core::HimmGrid grid_;
  locale_msgs::SensorStatus counters_;
  bool scanning_ = true;
  bool changed_ = true;
};

}  // namespace locale_mapping
