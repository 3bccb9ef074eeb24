/// locale_topology <-> locale_msgs, for the nodes that serve the locale database.
#pragma once

#include <string>
#include <visualization_msgs/MarkerArray.h>

#include "locale_msgs/LocaleGraph.h"
#include "locale_msgs/LocaleNode.h"
#include "locale_topology/locale_database.h"

namespace locale_manager
{
locale_msgs::LocaleNode toMessage(const locale_topology::Locale& locale);
/// @throws std::invalid_argument for an unknown type.
locale_topology::Locale fromMessage(const locale_msgs::LocaleNode& node);
locale_msgs::LocaleGraph toGraphMessage(const locale_topology::LocaleDatabase& db);

/// Doors as blue cylinders, rooms as green cubes (at their filter positions), names, and the relations as
/// lines; `belief` (database order, may be empty) colours each node from grey (0) to its full colour (1).
visualization_msgs::MarkerArray toMarkers(const locale_topology::LocaleDatabase& db, const std::string& frame_id,
                                          const std::vector<double>& belief = {});
}  // namespace locale_manager
