/**
 * @file manager_node.h
 * @brief The locale manager node: serves the locale database (locale_topology) on ROS. Every edit is saved
 * at once, atomically; a file that cannot be read is refused by name and the database in use is kept.
 */
#pragma once

#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include <string>
#include <vector>

#include "locale_msgs/AddLocale.h"
#include "locale_msgs/EditLocale.h"
#include "locale_msgs/PlanRoute.h"
#include "locale_msgs/QueryLocale.h"
#include "locale_topology/locale_database.h"

namespace locale_manager
{
class LocaleManager
{
public:
  /// @throws std::invalid_argument for a missing ~database or an empty ~frame_id.
  explicit LocaleManager(ros::NodeHandle& pnh);

private:
  /// At start the file, or its .previous if the file cannot be used; on reload the file only, since the
  /// database in use is newer than any .previous. On failure the database in use is kept. Returns why not.
  std::string load(bool at_start);
  void publish();
  /// Applies an edit to a copy, saves it, and only then makes it the database in use.
  template <typename Edit>
  bool apply(const Edit& edit, std::string* message);

  bool add(locale_msgs::AddLocale::Request& req, locale_msgs::AddLocale::Response& res);
  bool edit(locale_msgs::EditLocale::Request& req, locale_msgs::EditLocale::Response& res);
  bool query(locale_msgs::QueryLocale::Request& req, locale_msgs::QueryLocale::Response& res);
  bool planRoute(locale_msgs::PlanRoute::Request& req, locale_msgs::PlanRoute::Response& res);
  bool reload(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);

  ros::NodeHandle pnh_;
  std::string path_, frame_id_;
  locale_topology::LocaleDatabase db_;
  ros::Publisher graph_pub_, markers_pub_;
  std::vector<ros::ServiceServer> services_;
};

}  // namespace locale_manager
