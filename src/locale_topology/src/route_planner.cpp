#include "locale_topology/route_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

namespace locale_topology
{
std::string oppositeDirection(const std::string& direction)
{
  if (direction == "east")
    return "west";
  if (direction == "west")
    return "east";
  if (direction == "north")
    return "south";
  if (direction == "south")
    return "north";
  return direction;
}

std::vector<RouteStep> planRoute(const LocaleDatabase& db, const std::string& from, const std::string& to)
{
  const int start = db.indexOf(from), goal = db.indexOf(to);
  const size_t n = db.locales().size();
  struct Arc
  {
    int to;
    double length;
    std::string direction;
  };
  std::vector<std::vector<Arc>> arcs(n);
  for (const Relation& r : db.relations())
  {
    const int a = db.indexOf(r.from), b = db.indexOf(r.to);
    if (r.kind == RelationKind::kCorridor)
    {
      arcs[a].push_back({ b, r.distance, r.direction });
      arcs[b].push_back({ a, r.distance, oppositeDirection(r.direction) });
    }
    else  // a room (from) entered through its door (to)
    {
      arcs[b].push_back({ a, r.distance, "enter" });
      arcs[a].push_back({ b, r.distance, "leave" });
    }
  }
  std::vector<double> best(n, std::numeric_limits<double>::infinity());
  std::vector<int> previous(n, -1);
  std::vector<std::string> via(n);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  best[start] = 0.0;
  open.push({ 0.0, start });
  while (!open.empty())
  {
    const auto [d, i] = open.top();
    open.pop();
    if (d > best[i])
      continue;
    for (const Arc& arc : arcs[i])
      if (d + arc.length < best[arc.to])
      {
        best[arc.to] = d + arc.length;
        previous[arc.to] = i;
        via[arc.to] = arc.direction;
        open.push({ best[arc.to], arc.to });
      }
  }
  if (!std::isfinite(best[goal]))
    throw std::runtime_error("no route from '" + from + "' to '" + to + "' on the locale graph");
  std::vector<RouteStep> route;
  for (int i = goal; i >= 0; i = previous[i])
  {
    const double leg = previous[i] >= 0 ? best[i] - best[previous[i]] : 0.0;
    route.push_back({ db.locales()[i].id, previous[i] >= 0 ? via[i] : "", leg });
    if (i == start)
      break;
  }
  std::reverse(route.begin(), route.end());
  return route;
}

}  // namespace locale_topology
