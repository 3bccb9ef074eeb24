#pragma once
/**
 * @file door_graph.h
 * @brief Which doorways of a world lie next to each other: the corridor relations of a topological graph
 * taken from the world's geometry, for any building (the default floor's straight corridor, a floor plan
 * whose rooms open into rooms).
 */
#include <string>
#include <utility>
#include <vector>

#include "locale_world/world.h"

namespace locale_world
{
/**
 * @brief Pairs of door locale ids ("door_<doorway id>", the smaller index in World::locales() first,
 * sorted) that are neighbours: both doorways open onto one region (a room that lists both, or the space
 * outside every room, where a doorway lists one room only), and no third doorway of that region is
 * nearer to each of the two than they are to each other (the region's relative neighbourhood graph over
 * the doorways' midpoints). Along a corridor that joins each doorway to the next ones either way and to
 * those facing it, not to every door of the corridor; the doors of a small room are all joined.
 * Distances are straight lines: the graph is for priors and routes between neighbours, not for driving.
 */
std::vector<std::pair<std::string, std::string>> neighbouringDoors(const World& world);

}  // namespace locale_world
