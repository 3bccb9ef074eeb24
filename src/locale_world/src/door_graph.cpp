#include "locale_world/door_graph.h"

#include <algorithm>
#include <map>
#include <set>

namespace locale_world
{
std::vector<std::pair<std::string, std::string>> neighbouringDoors(const World& world)
{
  // Each doorway's door locale, by its order among the locales, and how many rooms list it.
  std::map<std::string, size_t> order;
  for (size_t k = 0; k < world.locales().size(); ++k)
    if (world.locales()[k].type == LocaleType::kDoor)
      order[world.locales()[k].doorway] = k;
  std::map<std::string, int> listed_by;
  std::vector<std::vector<std::string>> regions;
  for (const Room& r : world.rooms())
  {
    regions.push_back(r.doors);
    for (const std::string& d : r.doors)
      ++listed_by[d];
  }
  std::vector<std::string> outside;  // doorways with a room on one side only open onto the space outside
  for (const Doorway& d : world.doorways())
    if (listed_by[d.id] == 1)
      outside.push_back(d.id);
  regions.push_back(outside);

  std::set<std::pair<size_t, size_t>> pairs;
  for (const std::vector<std::string>& doors : regions)
  {
    std::vector<Vec2> at;
    for (const std::string& d : doors)
      at.push_back(world.doorway(d).centre());
    for (size_t i = 0; i < doors.size(); ++i)
      for (size_t j = i + 1; j < doors.size(); ++j)
      {
        const double between = (at[i] - at[j]).norm();
        bool blocked = false;
        for (size_t k = 0; k < doors.size() && !blocked; ++k)
          blocked = k != i && k != j && (at[k] - at[i]).norm() < between && (at[k] - at[j]).norm() < between;
        if (!blocked)
        {
          const size_t a = order.at(doors[i]), b = order.at(doors[j]);
          pairs.insert({ std::min(a, b), std::max(a, b) });
        }
      }
  }
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [a, b] : pairs)
    out.emplace_back(world.locales()[a].id, world.locales()[b].id);
  return out;
}

}  // namespace locale_world
