/**
 * @file occupancy_values.h
 * @brief The one mapping between HIMM certainty values and nav_msgs/OccupancyGrid values.
 *
 * never sensed (0)  -> -1 (unknown)
 * CV 1..15          -> round((CV - 1) * 100 / 14), so 1 -> 0 (free), 15 -> 100 (occupied)
 *
 * The steps are 100/14 > 1 apart, so the mapping is exactly invertible on its image:
 * occupancy o -> CV = round(o * 14 / 100) + 1. Values not produced by the forward map round to the
 * nearest CV. The per-frame map_server images use the same numbers as raw pixels (mode: raw).
 */
#pragma once

#include <cstdint>

namespace locale_core
{
/// Occupancy value 0..100, or -1 for a never-sensed cell.
int8_t occupancyFromCertainty(uint8_t certainty);

/// @throws std::invalid_argument for a value outside -1..100.
uint8_t certaintyFromOccupancy(int occupancy);

}  // namespace locale_core
