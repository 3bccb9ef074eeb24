#include "locale_core/reading_checks.h"

#include <cmath>

namespace locale_core
{
RangeClass classifyRange(double range, double min_range, double max_range)
{
  if (std::isnan(range))
    return RangeClass::kNaN;
  if (std::isinf(range))
    return range > 0 ? RangeClass::kNoDetection : RangeClass::kDetectionTooClose;
  if (range < 0.0)
    return RangeClass::kNegative;
  if (range < min_range || range > max_range)
    return RangeClass::kOutOfLimits;
  return RangeClass::kInRange;
}

const char* rangeClassName(RangeClass c)
{
  switch (c)
  {
    case RangeClass::kInRange:
      return "in_range";
    case RangeClass::kNoDetection:
      return "no_detection";
    case RangeClass::kDetectionTooClose:
      return "detection_too_close";
    case RangeClass::kNaN:
      return "nan";
    case RangeClass::kNegative:
      return "negative";
    case RangeClass::kOutOfLimits:
      return "out_of_limits";
  }
  return "unknown";
}

}  // namespace locale_core
