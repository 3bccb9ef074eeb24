#include "locale_mapping/sensor_plugin.h"

#include <tf2/exceptions.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "locale_mapping/msg_conversion.h"

namespace locale_mapping
{
namespace
{
// A reading waits at most tf_wait; this bounds memory if a transform never comes.
constexpr size_t kMaxPending = 20000;
}  // namespace

void SensorPlugin::initialize(const PluginConfig& config, const ros::NodeHandle& mapper_private_nh,
                              const MapperContext& context)
{
  config_ = config;
  context_ = context;
  nh_ = ros::NodeHandle();
  private_nh_ = ros::NodeHandle(mapper_private_nh, config.name);
  inserter_ = std::make_unique<locale_core::SensorGridInserter>(config.grid);
  grid_ = locale_core::HimmGrid(context.geometry);
  counters_.name = config.name;
  counters_.type = config.type;
  onInitialize();
}

void SensorPlugin::setTiming(const ros::Duration& max_reading_age, const ros::Duration& tf_wait)
{
  std::lock_guard<std::mutex> lock(mutex_);
  context_.max_reading_age = max_reading_age;
  context_.tf_wait = tf_wait;
}

void SensorPlugin::setRangeLimits(const locale_core::RangeLimits& limits)
{
  locale_core::SensorGridSpec spec = config_.grid;
  spec.limits = limits;
  auto inserter = std::make_unique<locale_core::SensorGridInserter>(spec);  // validates the spec
  std::lock_guard<std::mutex> lock(mutex_);
  config_.grid = spec;
  inserter_ = std::move(inserter);
}

void SensorPlugin::subscribeRanges()
{
  for (const std::string& topic : config_.topics)
    subscribers_.push_back(nh_.subscribe(topic, 200, &SensorPlugin::enqueueRange, this));
}

void SensorPlugin::enqueue(const PendingReading& reading)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (!scanning_)
  {
    ++counters_.ignored_not_scanning;
    return;
  }
  switch (reading.reading.range_class)
  {
    case locale_core::RangeClass::kNaN:
      ++counters_.rejected_nan;
      break;
    case locale_core::RangeClass::kNegative:
      ++counters_.rejected_negative;
      break;
    case locale_core::RangeClass::kOutOfLimits:
      ++counters_.rejected_out_of_limits;
      break;
    default:
      if (pending_.size() >= kMaxPending)
      {
        pending_.pop_front();
        ++counters_.rejected_no_transform;
        ROS_WARN_THROTTLE(5.0, "[%s] more than %zu readings wait for a transform to '%s'; dropping the oldest",
                          name().c_str(), kMaxPending, context_.locale_frame.c_str());
      }
      pending_.push_back(reading);
      return;
  }
  const locale_core::SensorReading& r = reading.reading;
  ROS_WARN_THROTTLE(5.0, "[%s] rejected a reading from frame '%s': range %g is %s (limits [%g, %g])", name().c_str(),
                    reading.header.frame_id.c_str(), r.range, locale_core::rangeClassName(r.range_class), r.min_range,
                    r.max_range);
}

void SensorPlugin::rejectBadInput(const std::string& reason)
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++counters_.rejected_bad_input;
  }
  ROS_WARN_THROTTLE(5.0, "[%s] rejected a message: %s", name().c_str(), reason.c_str());
}

PendingReading rangeReading(const sensor_msgs::Range& msg)
{
  PendingReading r;
  r.header = msg.header;
  r.reading = locale_core::rangeReading(msg.range, msg.min_range, msg.max_range);
  return r;
}

std::vector<PendingReading> scanReadings(const sensor_msgs::LaserScan& msg, int beam_step, std::string* problem)
{
  std::vector<PendingReading> out;
  if (!std::isfinite(msg.angle_min) || !std::isfinite(msg.angle_increment) ||
      (msg.angle_increment == 0.0f && msg.ranges.size() > 1))
  {
    *problem = "scan from frame '" + msg.header.frame_id + "' has angle_min " + std::to_string(msg.angle_min) +
               ", angle_increment " + std::to_string(msg.angle_increment);
    return out;
  }
  const bool timed = std::isfinite(msg.time_increment) && msg.time_increment > 0.0f;
  for (size_t i = 0; i < msg.ranges.size(); i += static_cast<size_t>(beam_step))
  {
    PendingReading r;
    r.header = msg.header;
    if (timed)  // a beam is read time_increment after the one before it: placed where the robot was then
      r.header.stamp += ros::Duration(static_cast<double>(i) * msg.time_increment);
    r.reading = locale_core::rangeReading(msg.ranges[i], msg.range_min, msg.range_max,
                                          msg.angle_min + static_cast<double>(i) * msg.angle_increment);
    out.push_back(r);
  }
  return out;
}

locale_core::Pose2D sensorPose(const tf2::BufferCore& tf, const std::string& locale_frame, const PendingReading& reading)
{
  const auto transform = tf.lookupTransform(locale_frame, reading.header.frame_id, reading.header.stamp).transform;
  return reading.optical_frame ? toOpticalPose2D(transform) : toPose2D(transform);
}

void SensorPlugin::enqueueRange(const sensor_msgs::Range::ConstPtr& msg)
{
  if (admit(msg->header, 1))
    enqueue(rangeReading(*msg));
}

bool SensorPlugin::admit(const std_msgs::Header& header, std::size_t readings)
{
  noteClock(ros::Time::now());
  if (header.stamp.isZero())
    return true;  // the staleness rule refuses it by name
  StampOrder::Verdict verdict;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!scanning_)
      return true;  // counted as ignored
    verdict = stamps_.admit(header.frame_id, static_cast<std::int64_t>(header.stamp.toNSec()));
    if (verdict == StampOrder::Verdict::kDuplicate)
      counters_.rejected_duplicate += readings;
    else if (verdict == StampOrder::Verdict::kOutOfOrder)
      counters_.out_of_order += readings;
  }
  if (verdict == StampOrder::Verdict::kDuplicate)
    ROS_WARN_THROTTLE(5.0, "[%s] dropped a message from frame '%s': stamp %.6f came already (a duplicate)",
                      name().c_str(), header.frame_id.c_str(), header.stamp.toSec());
  else if (verdict == StampOrder::Verdict::kOutOfOrder)
    ROS_WARN_THROTTLE(5.0, "[%s] a message from frame '%s' came out of order: stamp %.6f is older than the frame's "
                      "latest", name().c_str(), header.frame_id.c_str(), header.stamp.toSec());
  return verdict != StampOrder::Verdict::kDuplicate;
}

void SensorPlugin::noteClock(const ros::Time& now)
{
  size_t dropped = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!stamps_.clockJumpedBack(static_cast<std::int64_t>(now.toNSec())))
      return;
    dropped = pending_.size();
    pending_.clear();
    ++counters_.clock_jumps;
  }
  ROS_WARN("[%s] ROS time went back to %.3f (a bag played again, a simulator restarted): %zu readings waiting "
           "for a transform dropped, stamps and image rows begun afresh; the grid is kept",
           name().c_str(), now.toSec(), dropped);
  onClockJump();
}

SensorPlugin::Outcome SensorPlugin::place(const PendingReading& reading, const ros::Time& now,
                                          locale_core::Pose2D* pose)
{
  const ros::Time& stamp = reading.header.stamp;
  const std::string& frame = reading.header.frame_id;
  const ros::Duration allowed = context_.max_reading_age + ros::Duration(reading.delay);
  if (stamp.isZero() || now - stamp > allowed || stamp - now > context_.max_reading_age)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++counters_.rejected_stale;
    ROS_WARN_THROTTLE(5.0, "[%s] dropped a reading from frame '%s': stamp %.3f is more than %.2f s from now (%.3f)",
                      name().c_str(), frame.c_str(), stamp.toSec(), context_.max_reading_age.toSec(), now.toSec());
    return Outcome::kDropped;
  }
  try
  {
    *pose = sensorPose(*context_.tf, context_.locale_frame, reading);
    return Outcome::kInserted;
  }
  catch (const tf2::TransformException& e)
  {
    if (now - stamp < context_.tf_wait + ros::Duration(reading.delay) && !frame.empty())
      return Outcome::kRetry;
    std::lock_guard<std::mutex> lock(mutex_);
    if (frame.empty() || !context_.tf->_frameExists(frame))
    {
      ++counters_.rejected_unknown_frame;
      ROS_WARN_THROTTLE(5.0, "[%s] dropped a reading: frame '%s' is not in the tf tree", name().c_str(),
                        frame.c_str());
    }
    else
    {
      ++counters_.rejected_no_transform;
      ROS_WARN_THROTTLE(5.0, "[%s] dropped a reading: no transform '%s' -> '%s' at %.3f within %.2f s: %s",
                        name().c_str(), context_.locale_frame.c_str(), frame.c_str(), stamp.toSec(),
                        context_.tf_wait.toSec(), e.what());
    }
    return Outcome::kDropped;
  }
}

void SensorPlugin::update()
{
  const ros::Time now = ros::Time::now();
  noteClock(now);
  std::deque<PendingReading> work;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    work.swap(pending_);
  }
  if (work.empty())
    return;
  std::vector<std::pair<const PendingReading*, locale_core::Pose2D>> placed;
  std::deque<PendingReading> retry;
  for (const PendingReading& reading : work)
  {
    locale_core::Pose2D pose;
    switch (place(reading, now, &pose))
    {
      case Outcome::kInserted:
        placed.emplace_back(&reading, pose);
        break;
      case Outcome::kRetry:
        retry.push_back(reading);
        break;
      case Outcome::kDropped:
        break;
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  size_t used = 0;
  for (const auto& [reading, pose] : placed)
  {
    const locale_core::InsertOutcome outcome = inserter_->insert(pose, reading->reading, &grid_);
    if (outcome == locale_core::InsertOutcome::kInserted)
    {
      ++used;
      continue;
    }
    ++counters_.rejected_bad_input;
    ROS_WARN_THROTTLE(5.0, "[%s] refused a reading from frame '%s': %s", name().c_str(),
                      reading->header.frame_id.c_str(), locale_core::outcomeName(outcome));
  }
  counters_.readings_used += used;
  changed_ = changed_ || used > 0;
  // Retried readings go back in front of those that arrived meanwhile, keeping their order.
  pending_.insert(pending_.begin(), retry.begin(), retry.end());
}

void SensorPlugin::reset()
{
  std::lock_guard<std::mutex> lock(mutex_);
  grid_.clear();
  pending_.clear();
  stamps_.clear();
  const std::string name = counters_.name, type = counters_.type;
  counters_ = locale_msgs::SensorStatus();
  counters_.name = name;
  counters_.type = type;
  changed_ = true;
}

void SensorPlugin::setScanning(bool scanning)
{
  std::lock_guard<std::mutex> lock(mutex_);
  scanning_ = scanning;
}

locale_core::HimmGrid SensorPlugin::grid() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return grid_;
}

locale_msgs::SensorStatus SensorPlugin::status() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  locale_msgs::SensorStatus status = counters_;
  status.cells_sensed = static_cast<uint32_t>(grid_.countSensed());
  return status;
}

bool SensorPlugin::takeChanged()
{
  std::lock_guard<std::mutex> lock(mutex_);
  const bool changed = changed_;
  changed_ = false;
  return changed;
}

}  // namespace locale_mapping
