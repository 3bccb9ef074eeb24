#include "locale_core/occupancy_values.h"

#include <stdexcept>
#include <string>

#include "locale_core/himm_grid.h"

namespace locale_core
{
int8_t occupancyFromCertainty(uint8_t certainty)
{
  if (certainty == kNeverSensed)
    return -1;
  if (certainty > kMaxCertainty)
    throw std::invalid_argument("certainty value " + std::to_string(certainty) + " is above 15");
  // Integer rounding of (cv - 1) * 100 / 14.
  return static_cast<int8_t>(((certainty - 1) * 100 + 7) / 14);
}

uint8_t certaintyFromOccupancy(int occupancy)
{
  if (occupancy == -1)
    return kNeverSensed;
  if (occupancy < 0 || occupancy > 100)
    throw std::invalid_argument("occupancy value " + std::to_string(occupancy) + " is outside -1..100");
  return static_cast<uint8_t>((occupancy * 14 + 50) / 100 + 1);
}

}  // namespace locale_core
