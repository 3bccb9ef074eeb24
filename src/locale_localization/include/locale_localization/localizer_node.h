/**
 * @file localizer_node.h
 * @brief The Bayes-weighted locale classifier node: recognitions (LocaleRecogniser) weighted by the
 * topological prior (locale_topology::BeliefFilter). It converts messages and calls the cores; publishes the
 * belief (and its views, belief_view.h) and the recognised locale's frame under odom. It never publishes
 * map -> odom (REP-105).
 */
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "locale_core/himm_grid.h"
#include "locale_localization/LocalizerConfig.h"
#include "locale_localization/recogniser.h"
#include "locale_msgs/LocaleBelief.h"
#include "locale_msgs/LocaleGraph.h"
#include "locale_msgs/MapperStatus.h"
#include "locale_msgs/RecogniseLocale.h"
#include "locale_topology/belief_filter.h"
#include "locale_topology/locale_database.h"

namespace locale_localization
{
class LocaleLocalizer
{
public:
  /// Reads the parameters and trains on the database. @throws std::invalid_argument for a bad parameter,
  /// locale_topology::DatabaseError or std::runtime_error naming a file that cannot be read.
  LocaleLocalizer(ros::NodeHandle& nh, ros::NodeHandle& pnh);

private:
  void train(locale_topology::LocaleDatabase db);
  /// The manager published a changed database (it has saved it): retrain on the file. On failure the
  /// database in use is kept.
  void onGraph(const locale_msgs::LocaleGraph::ConstPtr& graph);
  /// The mapper's Scan went off: a locale's maps are finished, recognise them.
  void onMapperStatus(const locale_msgs::MapperStatus::ConstPtr& status);
  bool recognise(locale_msgs::RecogniseLocale::Request& req, locale_msgs::RecogniseLocale::Response& res);
  void recogniseNow(const locale_msgs::RecogniseLocale::Request& req, locale_msgs::RecogniseLocale::Response& res);
  bool resetBelief(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  /// Someone says where the robot is (rviz's "2D Pose Estimate", a metric localizer): the belief is seeded
  /// around that position, as wide as its covariance (at least pose_sigma_m).
  /// Its own ~pose (remapped onto initialpose for a metric localizer) is ignored.
  void onInitialPose(const ros::MessageEvent<const geometry_msgs::PoseWithCovarianceStamped>& event);

  /// The robot's position in frame_id; false (and why in `problem`) without the transform.
  bool robotPose(double* x, double* y, std::string* problem);
  /// Where the robot stands in the building if the live grids are of each locale: the live grid is taken
  /// to cover the ground of the locale's training grids, so the robot's place in the grid frame carries
  /// over to the locale's frame (a room's grid lies 8 m into the room, a door's is centred). Empty (the
  /// filter then uses the locales' positions) without the transform; locales without patterns keep theirs.
  std::vector<std::pair<double, double>> robotInLocales(std::string* problem);
  /// The three nearest locales: distance, prior and posterior (what a wrong or unsure recognition is made of).
  void logNearest(const Recognition& r, const std::vector<double>& prior) const;

  /// dynamic_reconfigure: the decision and the motion model, applied to the next recognition; a value the
  /// cores refuse is reported and the one in use kept.
  void onReconfigure(LocalizerConfig& config, uint32_t level);
  /// /diagnostics: how sure the belief is, what the recognitions gave.
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);

  /// Publishes the belief, its markers and bar chart; after a recognition the locale frame and, after a
  /// recognition or a seed, the pose estimate.
  locale_msgs::LocaleBelief publish(const std::string& source, bool unknown);
  /// The recognised locale's frame under odom: odom <- frame_id (tf) composed with frame_id <- locale.
  void broadcastLocaleFrame(const locale_topology::Locale& l);

  std::string database_path_, frame_id_, odom_frame_, base_frame_, locale_frame_, mapper_;
  std::vector<std::string> sensors_;
  locale_topology::LocaleDatabase db_;
  std::unique_ptr<LocaleRecogniser> recogniser_;
  std::unique_ptr<locale_topology::BeliefFilter> filter_;
  std::map<std::string, locale_core::HimmGrid> live_;
  std::map<std::string, std::string> live_frame_;  ///< per sensor: the frame its live grid is in
  bool have_last_pose_ = false;
  double last_x_ = 0.0, last_y_ = 0.0;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  tf2_ros::StaticTransformBroadcaster static_broadcaster_;
  std::vector<ros::Subscriber> grid_subs_;
  ros::Subscriber graph_sub_, status_sub_, initial_pose_sub_;
  double pose_sigma_m_ = 0.5;  ///< how far the robot may stand from its place in a locale
  bool publish_pose_ = false;
  bool was_scanning_ = false;
  std::string mapped_type_hint_;
  RecogniserOptions options_;
  locale_topology::MotionModel motion_;
  ros::Publisher belief_pub_, markers_pub_, image_pub_, pose_pub_;
  std::vector<ros::ServiceServer> services_;
  diagnostic_updater::Updater diagnostics_;
  std::unique_ptr<dynamic_reconfigure::Server<LocalizerConfig>> reconfigure_;
  ros::Timer diagnostics_timer_;
  unsigned long recognitions_ = 0, unknown_ = 0, failed_ = 0;
  ros::Time last_recognition_;
  std::string last_problem_;  ///< of the last recognition: a missing transform, a failure
};

}  // namespace locale_localization
