#include "locale_manager/conversions.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "locale_topology/belief_filter.h"

namespace locale_manager
{
locale_msgs::LocaleNode toMessage(const locale_topology::Locale& l)
{
  locale_msgs::LocaleNode n;
  n.id = l.id;
  n.name = l.name;
  n.type = locale_topology::toString(l.type);
  n.frame_x = l.frame.x;
  n.frame_y = l.frame.y;
  n.frame_yaw = l.frame.theta;
  n.entered_through = l.entered_through;
  n.patterns = l.patterns;
  n.rejection_distance = l.rejection_distance;
  for (const auto& p : l.route)
  {
    n.route_x.push_back(p.first);
    n.route_y.push_back(p.second);
  }
  return n;
}

locale_topology::Locale fromMessage(const locale_msgs::LocaleNode& n)
{
  locale_topology::Locale l;
  l.id = n.id;
  l.name = n.name;
  l.type = locale_topology::localeTypeOf(n.type);
  l.frame = locale_topology::Pose2D{ n.frame_x, n.frame_y, n.frame_yaw };
  l.entered_through = n.entered_through;
  l.patterns = n.patterns;
  l.rejection_distance = n.rejection_distance;
  if (n.route_x.size() != n.route_y.size())
    throw std::invalid_argument("locale '" + n.id + "': route_x and route_y differ in length");
  for (size_t i = 0; i < n.route_x.size(); ++i)
    l.route.emplace_back(n.route_x[i], n.route_y[i]);
  return l;
}

locale_msgs::LocaleGraph toGraphMessage(const locale_topology::LocaleDatabase& db)
{
  locale_msgs::LocaleGraph g;
  g.name = db.name;
  for (const auto& l : db.locales())
    g.nodes.push_back(toMessage(l));
  for (const auto& r : db.relations())
  {
    locale_msgs::LocaleEdge e;
    e.from = r.from;
    e.to = r.to;
    e.kind = locale_topology::toString(r.kind);
    e.direction = r.direction;
    e.distance = r.distance;
    g.edges.push_back(e);
  }
  return g;
}

visualization_msgs::MarkerArray toMarkers(const locale_topology::LocaleDatabase& db, const std::string& frame_id,
                                          const std::vector<double>& belief)
{
  visualization_msgs::MarkerArray out;
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  clear.header.frame_id = frame_id;
  out.markers.push_back(clear);
  if (db.locales().empty())
    return out;
  const locale_topology::BeliefFilter placement(db);  // the filter's positions: rooms inside their rooms
  const auto& positions = placement.positions();
  const double top = belief.empty() ? 1.0 : std::max(1e-9, *std::max_element(belief.begin(), belief.end()));
  int id = 0;
  for (size_t i = 0; i < db.locales().size(); ++i)
  {
    const auto& l = db.locales()[i];
    const bool door = l.type == locale_topology::LocaleType::kDoor;
    const double strength = belief.size() == db.locales().size() ? belief[i] / top : 1.0;
    visualization_msgs::Marker m;
    m.header.frame_id = frame_id;
    m.ns = "locales";
    m.id = id++;
    m.type = door ? visualization_msgs::Marker::CYLINDER : visualization_msgs::Marker::CUBE;
    m.pose.position.x = positions[i].first;
    m.pose.position.y = positions[i].second;
    m.pose.position.z = 0.2;
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = door ? 0.5 : 0.7;
    m.scale.z = 0.3 + 1.2 * strength;
    const double grey = 0.6 * (1.0 - strength);
    m.color.r = static_cast<float>(grey);
    m.color.g = static_cast<float>(grey + (door ? 0.3 : 0.8) * strength);
    m.color.b = static_cast<float>(grey + (door ? 1.0 : 0.2) * strength);
    m.color.a = 0.9f;
    out.markers.push_back(m);
    visualization_msgs::Marker text = m;
    text.ns = "names";
    text.id = id++;
    text.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    text.text = belief.size() == db.locales().size() ? l.name + " " + std::to_string(static_cast<int>(
                                                                          std::lround(100.0 * belief[i]))) + "%"
                                                      : l.name;
    text.pose.position.z = 1.2;
    text.scale.x = text.scale.y = 0.0;
    text.scale.z = 0.35;
    text.color.r = text.color.g = text.color.b = 1.0f;
    out.markers.push_back(text);
  }
  visualization_msgs::Marker edges;
  edges.header.frame_id = frame_id;
  edges.ns = "relations";
  edges.id = id++;
  edges.type = visualization_msgs::Marker::LINE_LIST;
  edges.pose.orientation.w = 1.0;
  edges.scale.x = 0.06;
  edges.color.r = edges.color.g = 0.9f;
  edges.color.b = 0.3f;
  edges.color.a = 0.8f;
  for (const auto& r : db.relations())
    for (const std::string& end : { r.from, r.to })
    {
      geometry_msgs::Point p;
      p.x = positions[db.indexOf(end)].first;
      p.y = positions[db.indexOf(end)].second;
      p.z = 0.2;
      edges.points.push_back(p);
    }
  if (!edges.points.empty())
    out.markers.push_back(edges);
  return out;
}
}  // namespace locale_manager
