/**
 * @file belief_view.h
 * @brief The belief for people: a bar chart image, one bar per locale (rviz shows it beside the graph's
 * markers, locale_manager::toMarkers coloured by the belief).
 */
#pragma once

#include <sensor_msgs/Image.h>

#include "locale_msgs/LocaleBelief.h"
#include "locale_topology/locale_database.h"

namespace locale_localization
{
/// Doors blue, rooms green, each bar as high as its probability, labelled with the locale's id.
sensor_msgs::Image beliefBarChart(const locale_msgs::LocaleBelief& belief, const locale_topology::LocaleDatabase& db);

}  // namespace locale_localization
