#include "locale_manager/manager_node.h"

#include <fstream>

#include "locale_manager/conversions.h"
#include "locale_topology/database_file.h"
#include "locale_topology/route_planner.h"

namespace locale_manager
{
using locale_topology::LocaleDatabase;

LocaleManager::LocaleManager(ros::NodeHandle& pnh) : pnh_(pnh)
{
  if (!pnh_.getParam("database", path_) || path_.empty())
    throw std::invalid_argument("parameter ~database (the locale database file) is required");
  pnh_.param<std::string>("frame_id", frame_id_, "map");
  if (frame_id_.empty())
    throw std::invalid_argument("parameter ~frame_id must not be empty");
  load(/*at_start=*/true);
  graph_pub_ = pnh_.advertise<locale_msgs::LocaleGraph>("graph", 1, true);
  markers_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("graph_markers", 1, true);
  services_.push_back(pnh_.advertiseService("add_locale", &LocaleManager::add, this));
  services_.push_back(pnh_.advertiseService("edit_locale", &LocaleManager::edit, this));
  services_.push_back(pnh_.advertiseService("query_locale", &LocaleManager::query, this));
  services_.push_back(pnh_.advertiseService("reload", &LocaleManager::reload, this));
  services_.push_back(pnh_.advertiseService("plan_route", &LocaleManager::planRoute, this));
  publish();
}

std::string LocaleManager::load(bool at_start)
{
  if (at_start && !std::ifstream(path_) && !std::ifstream(path_ + ".previous"))
  {
    ROS_WARN("locale_manager: no locale database at %s yet: starting empty, the first edit creates it",
             path_.c_str());
    return "";
  }
  std::string problem;
  bool from_previous = false;
  try
  {
    db_ = at_start ? locale_topology::loadDatabaseOrPrevious(path_, &problem, &from_previous)
                   : locale_topology::loadDatabase(path_);
    if (from_previous)
      ROS_ERROR("locale_manager: %s; using %s.previous (%zu locales) instead", problem.c_str(), path_.c_str(),
                db_.locales().size());
    else
      ROS_INFO("locale_manager: %zu locales, %zu relations from %s", db_.locales().size(), db_.relations().size(),
               path_.c_str());
    return from_previous ? problem : "";
  }
  catch (const locale_topology::DatabaseError& e)
  {
    if (at_start)
      ROS_ERROR("locale_manager: %s; starting with an empty database (the file is kept: saving sets it aside)",
                e.what());
    else
      ROS_ERROR("locale_manager: %s; keeping the database in use (%zu locales)", e.what(), db_.locales().size());
    return e.what();
  }
}

void LocaleManager::publish()
{
  locale_msgs::LocaleGraph g = toGraphMessage(db_);
  g.header.stamp = ros::Time::now();
  g.header.frame_id = frame_id_;
  graph_pub_.publish(g);
  markers_pub_.publish(toMarkers(db_, frame_id_));
}

template <typename Edit>
bool LocaleManager::apply(const Edit& edit, std::string* message)
{
  LocaleDatabase changed = db_;
  try
  {
    edit(changed);
    locale_topology::saveDatabase(changed, path_);
  }
  catch (const std::exception& e)
  {
    *message = e.what();
    ROS_WARN("locale_manager: %s", e.what());
    return false;
  }
  db_ = std::move(changed);
  publish();
  return true;
}

bool LocaleManager::add(locale_msgs::AddLocale::Request& req, locale_msgs::AddLocale::Response& res)
{
  res.success = apply([&](LocaleDatabase& db) { db.addLocale(fromMessage(req.locale)); },
                      &res.message);
  if (res.success)
    res.message = "added " + req.locale.id;
  return true;
}

bool LocaleManager::edit(locale_msgs::EditLocale::Request& req, locale_msgs::EditLocale::Response& res)
{
  res.success = apply(
      [&](LocaleDatabase& db) {
        if (req.action == "remove")
          db.removeLocale(req.id);
        else if (req.action == "rename")
          db.renameLocale(req.id, req.name);
        else if (req.action == "retrain")
          db.retrainLocale(req.id, req.patterns, req.rejection_distance);
        else if (req.action == "relate")
          db.relate(req.id, req.other,
                    req.kind == "corridor"          ? locale_topology::RelationKind::kCorridor
                    : req.kind == "entered_through" ? locale_topology::RelationKind::kEnteredThrough
                                                    : throw std::invalid_argument("relation kind '" + req.kind +
                                                                                  "' is not corridor or "
                                                                                  "entered_through"));
        else
          throw std::invalid_argument("action '" + req.action + "' is not remove, rename, retrain or relate");
      },
      &res.message);
  if (res.success)
    res.message = req.action + " " + req.id + ": done";
  return true;
}

bool LocaleManager::query(locale_msgs::QueryLocale::Request& req, locale_msgs::QueryLocale::Response& res)
{
  try
  {
    res.locale = toMessage(db_.locale(req.id));
    res.neighbours = db_.neighbours(req.id);
    res.success = true;
  }
  catch (const std::exception& e)
  {
    res.success = false;
    res.message = e.what();
  }
  return true;
}

bool LocaleManager::planRoute(locale_msgs::PlanRoute::Request& req, locale_msgs::PlanRoute::Response& res)
{
  try
  {
    for (const auto& step : locale_topology::planRoute(db_, req.from, req.to))
    {
      res.locales.push_back(step.locale);
      res.directions.push_back(step.direction);
      res.distances.push_back(step.distance);
    }
    res.success = true;
  }
  catch (const std::exception& e)
  {
    res.success = false;
    res.message = e.what();
  }
  return true;
}

bool LocaleManager::reload(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
{
  const std::string problem = load(/*at_start=*/false);
  res.success = problem.empty();
  res.message = problem.empty() ? "reloaded " + path_ : problem;
  publish();
  return true;
}

}  // namespace locale_manager
