#pragma once
/**
 * @file sensor_health.h
 * @brief How a sensor plugin is doing between two looks at its counters: the rate its readings arrive
 * at, the share it had to reject and why, and a level for /diagnostics (the mapper's diagnostic task
 * reports it; tested without a master).
 */
#include <locale_msgs/SensorStatus.h>

#include <string>
#include <utility>
#include <vector>

namespace locale_mapping
{
struct SensorHealth
{
  enum class Level
  {
    kOk,
    kWarn,
    kError
  };
  Level level = Level::kOk;
  std::string summary;
  double arrival_rate = 0.0;   ///< readings a second that arrived (used, rejected or ignored)
  double used_rate = 0.0;      ///< readings a second that updated the grid
  double rejected_share = 0.0; ///< of the arrivals, rejected (0..1)
  std::vector<std::pair<std::string, std::string>> values;  ///< key-value pairs for the diagnostic status
};

/// Readings counted in a status: used, rejected (each reason) and ignored while not scanning.
unsigned long long arrivals(const locale_msgs::SensorStatus& s);

/**
 * @brief The plugin's health between `before` and `now` (its counters `seconds` apart): a warning when
 * no reading arrived (a silent sensor) or more than `max_rejected_share` were rejected (naming the
 * main reason), an error when every reading was rejected. Counters that went back (a reset) count from 0.
 */
SensorHealth assessSensor(const locale_msgs::SensorStatus& before, const locale_msgs::SensorStatus& now,
                          double seconds, double max_rejected_share = 0.5);

}  // namespace locale_mapping
