/**
 * @file reading_checks.h
 * @brief Sorting raw range values into usable and rejected ones (REP-117).
 */
#pragma once

namespace locale_core
{
/// What a raw range value means, per REP-117.
enum class RangeClass
{
  kInRange,           ///< finite, within [min, max]
  kNoDetection,       ///< +Inf: nothing within max range
  kDetectionTooClose, ///< -Inf: something closer than min range
  kNaN,               ///< invalid reading (rejected)
  kNegative,          ///< finite and < 0 (rejected)
  kOutOfLimits,       ///< finite, >= 0 but outside [min, max] (rejected)
};

/// @return the class of one range value given the sensor's limits.
RangeClass classifyRange(double range, double min_range, double max_range);

/// True for the classes a sensor model may use.
inline bool isUsable(RangeClass c)
{
  return c == RangeClass::kInRange || c == RangeClass::kNoDetection || c == RangeClass::kDetectionTooClose;
}

/// A short lowercase name, as used in status counters and log lines ("nan", "negative", ...).
const char* rangeClassName(RangeClass c);

}  // namespace locale_core
