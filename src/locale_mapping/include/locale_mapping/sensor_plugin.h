/**
 * @file sensor_plugin.h
 * @brief Base class of the mapper's sensor plugins: one plugin per sensor type, each owning its grid.
 *
 * Loaded with pluginlib from the mapper's `plugins: [{name, type}]` list, the way costmap_2d loads
 * layers. A plugin converts its messages to readings (locale_core::SensorReading); subscriber callbacks
 * only check and buffer them under a mutex; the mapper's update cycle places them with tf2 and inserts
 * them through the core grid builder (locale_core::SensorGridInserter), as bag_to_maps does offline.
 */
#pragma once

#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/Header.h>
#include <tf2_ros/buffer.h>

#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <locale_msgs/SensorStatus.h>

#include "locale_core/grid_builder.h"
#include "locale_core/himm_grid.h"
#include "locale_mapping/mapper_config.h"
#include "locale_mapping/stamp_order.h"

namespace locale_mapping
{
/// What the mapper shares with every plugin.
struct MapperContext
{
  std::string locale_frame = "odom";
  locale_core::GridGeometry geometry;
  ros::Duration max_reading_age{ 1.0 };  ///< readings older than this (ROS time) are stale
  ros::Duration tf_wait{ 0.5 };          ///< how long a reading may wait for its transform
  tf2_ros::Buffer* tf = nullptr;
};

/// One reading converted from its message, waiting for its transform to the locale frame.
struct PendingReading
{
  std_msgs::Header header;
  locale_core::SensorReading reading;  ///< in the frame of header.frame_id
  /// Camera readings: header.frame_id is an optical frame (z along the optical axis, REP-103).
  bool optical_frame = false;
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

/**
 * @brief Where the reading's sensor was in `locale_frame` at the reading's stamp (an optical frame's
 * heading is its z axis'). The mapper's plugins live and bag_to_maps offline place readings by it.
 * @throws tf2::TransformException
 */
locale_core::Pose2D sensorPose(const tf2::BufferCore& tf, const std::string& locale_frame,
                               const PendingReading& reading);

class SensorPlugin
{
public:
  virtual ~SensorPlugin() = default;

  /**
   * @brief Stores the plugin's configuration (read and checked by readMapperConfig) and context, then
   * calls onInitialize().
   */
  void initialize(const PluginConfig& config, const ros::NodeHandle& mapper_private_nh, const MapperContext& context);

  /// Inserts the buffered readings whose transform is known; drops stale and untransformable ones.
  void update();

  /// Forgets the grid and the counters.
  void reset();
  /// While off, readings are counted as ignored and not buffered.
  void setScanning(bool scanning);
  /// New staleness rules (the mapper's max_reading_age and tf_wait, tuned live).
  void setTiming(const ros::Duration& max_reading_age, const ros::Duration& tf_wait);
  /// New range limits for the next readings (tuned live); the grid is kept.
  /// @throws std::invalid_argument for limits the grid spec refuses; nothing changes then.
  void setRangeLimits(const locale_core::RangeLimits& limits);

  const std::string& name() const { return config_.name; }
  /// A copy taken under the plugin's lock.
  locale_core::HimmGrid grid() const;
  locale_msgs::SensorStatus status() const;
  /// True once per change of the grid: the mapper republishes only then.
  bool takeChanged();

protected:
  /// Subscribes to config().topics (and publishes what the plugin shows). @throws std::invalid_argument
  virtual void onInitialize() = 0;

  /// Rejects unusable ranges (counted, warned) and buffers the rest. Safe from any callback thread.
  void enqueue(const PendingReading& reading);
  /// Subscriber callback for range sensors: classifies the range (REP-117) and enqueues it.
  void enqueueRange(const sensor_msgs::Range::ConstPtr& msg);
  /// Subscribes enqueueRange to every topic of the configuration.
  void subscribeRanges();

  /// Counts a message that cannot be used and warns (throttled) with the reason.
  void rejectBadInput(const std::string& reason);

  /// Before a message is converted: false for a duplicate (its `readings` counted, a warning); a message
  /// out of order is counted and warned about but admitted. Also watches the clock (noteClock).
  bool admit(const std_msgs::Header& header, std::size_t readings);
  /// Time going back (a bag looping, a simulator restarted) makes every waiting reading and every
  /// remembered stamp stale: they are dropped, counted in clock_jumps, warned about, and onClockJump() runs.
  void noteClock(const ros::Time& now);
  /// What a plugin keeps in time order beyond the base's buffers (the cameras' image rows).
  virtual void onClockJump() {}

  const PluginConfig& config() const { return config_; }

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

  PluginConfig config_;
  std::unique_ptr<locale_core::SensorGridInserter> inserter_;
  mutable std::mutex mutex_;  // guards everything below
  std::deque<PendingReading> pending_;
  locale_core::HimmGrid grid_;
  locale_msgs::SensorStatus counters_;
  StampOrder stamps_;
  bool scanning_ = true;
  bool changed_ = true;
};

}  // namespace locale_mapping
