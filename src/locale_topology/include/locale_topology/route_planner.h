/**
 * @file route_planner.h
 * @brief Routes on the locale graph for a delivery (thesis Figures 2.4 to 2.6): which way along the
 * corridor, which doors to pass, which door to enter. ROS-free.
 */
#pragma once

#include <string>
#include <vector>

#include "locale_topology/locale_database.h"

namespace locale_topology
{
struct RouteStep
{
  std::string locale;     ///< the locale reached by this step
  std::string direction;  ///< how it is reached: east/north/west/south along the corridor, "enter" a room,
                          ///< "leave" a room for its door; empty for the start
  double distance = 0.0;  ///< m from the previous step's locale
};

/**
 * @brief The shortest route (by the relations' distances) from a locale to another. The first step is the
 * start itself. @throws UnknownLocale; std::runtime_error naming both when no route joins them.
 */
std::vector<RouteStep> planRoute(const LocaleDatabase& db, const std::string& from, const std::string& to);

/// The opposite compass direction (east <-> west, north <-> south).
std::string oppositeDirection(const std::string& direction);

}  // namespace locale_topology
