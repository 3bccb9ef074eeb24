#include "locale_localization/localizer_node.h"

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <sensor_msgs/Image.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/LinearMath/Transform.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>

#include "locale_core/locale_map_io.h"
#include "locale_localization/belief_view.h"
#include "locale_manager/conversions.h"
#include "locale_mapping/msg_conversion.h"
#include "locale_topology/database_file.h"

namespace locale_localization
{
LocaleLocalizer::LocaleLocalizer(ros::NodeHandle& nh, ros::NodeHandle& pnh) : tf_listener_(tf_buffer_)
{
  if (!pnh.getParam("database", database_path_) || database_path_.empty())
    throw std::invalid_argument("parameter ~database (the locale database file) is required");
  pnh.param<std::string>("frame_id", frame_id_, "map");
  pnh.param<std::string>("odom_frame", odom_frame_, "odom");
  pnh.param<std::string>("base_frame", base_frame_, "base_link");
  pnh.param<std::string>("locale_frame", locale_frame_, "locale");
  pnh.param<std::string>("mapper", mapper_, "himm_mapper");
  pnh.param("sensors", sensors_, std::vector<std::string>{ "sonar", "vision" });
  RecogniserOptions options;
  pnh.param("temperature", options.temperature, options.temperature);
  pnh.param("rejection_quantile", options.rejection_quantile, options.rejection_quantile);
  pnh.param("min_rejection_distance", options.min_rejection_distance, options.min_rejection_distance);
  pnh.param("unknown_evidence", options.unknown_evidence, options.unknown_evidence);
  if (!(options.unknown_evidence >= 0.0 && options.unknown_evidence <= 1.0))
    throw std::invalid_argument("parameter ~unknown_evidence must be within 0..1, got " +
                                std::to_string(options.unknown_evidence));
  locale_topology::MotionModel motion;
  pnh.param("sigma_m", motion.sigma_m, motion.sigma_m);
  pnh.param("adjacency_share", motion.adjacency_share, motion.adjacency_share);
  pnh.param("uniform_floor", motion.uniform_floor, motion.uniform_floor);
  pnh.param("pose_sigma_m", pose_sigma_m_, pose_sigma_m_);
  pnh.param("publish_pose", publish_pose_, publish_pose_);
  if (!(pose_sigma_m_ > 0.0) || !std::isfinite(pose_sigma_m_))
    throw std::invalid_argument("parameter ~pose_sigma_m must be > 0 m, got " + std::to_string(pose_sigma_m_));
  if (sensors_.empty())
    throw std::invalid_argument("parameter ~sensors must name at least one map (the first aligns)");
  double max_rotation_deg = options.door_match.max_rotation_deg;
  int max_shift_cells = options.door_match.max_shift_cells;
  pnh.param("max_rotation_deg", max_rotation_deg, max_rotation_deg);
  pnh.param("max_shift_cells", max_shift_cells, max_shift_cells);
  if (!(max_rotation_deg >= 0.0 && max_rotation_deg <= 180.0))
    throw std::invalid_argument("parameter ~max_rotation_deg must be within 0..180 degrees, got " +
                                std::to_string(max_rotation_deg));
  if (max_shift_cells < 2 || max_shift_cells > 40)
    throw std::invalid_argument("parameter ~max_shift_cells must be within 2..40 cells, got " +
                                std::to_string(max_shift_cells));
  pnh.param("candidates", options.candidates, options.candidates);
  pnh.param("coarse_candidates", options.coarse_candidates, options.coarse_candidates);
  pnh.param("coarse_factor", options.coarse_factor, options.coarse_factor);
  if (options.candidates < 0 || (options.candidates > 0 && (options.coarse_candidates < options.candidates ||
                                                             options.coarse_factor < 1)))
    throw std::invalid_argument("parameters ~candidates (0: every pattern, else > 0), ~coarse_candidates (>= "
                                "~candidates) and ~coarse_factor (>= 1, dividing the grids' cells) are " +
                                std::to_string(options.candidates) + ", " + std::to_string(options.coarse_candidates) +
                                ", " + std::to_string(options.coarse_factor));
  pnh.param("door_sensed_overlap", options.door_match.sensed_overlap_only, options.door_match.sensed_overlap_only);
  pnh.param("room_sensed_overlap", options.room_match.sensed_overlap_only, options.room_match.sensed_overlap_only);
  for (locale_features::MatchOptions* match : { &options.door_match, &options.room_match })
  {
    match->sensors = sensors_;
    match->align_sensor = sensors_.front();
    match->max_rotation_deg = max_rotation_deg;
    match->max_shift_cells = max_shift_cells;
  }

  options_ = options;
  motion_ = motion;
  train(locale_topology::loadDatabase(database_path_));  // a bad file stops the node at start, by name
  std::string manager;
  pnh.param<std::string>("manager", manager, "locale_manager");
  bool when_mapped = true;
  pnh.param("recognise_when_mapped", when_mapped, true);
  pnh.param<std::string>("mapped_type_hint", mapped_type_hint_, "");
  if (when_mapped)
    status_sub_ = nh.subscribe(mapper_ + "/status", 5, &LocaleLocalizer::onMapperStatus, this);
  if (!manager.empty())  // the manager saves every edit: follow it
    graph_sub_ = nh.subscribe(manager + "/graph", 1, &LocaleLocalizer::onGraph, this);

  for (const std::string& sensor : sensors_)
  {
    const std::string topic = mapper_ + "/" + sensor + "/grid";
    grid_subs_.push_back(nh.subscribe<nav_msgs::OccupancyGrid>(
        topic, 1, [this, sensor, topic](const nav_msgs::OccupancyGrid::ConstPtr& msg) {
          try
          {
            live_[sensor] = locale_mapping::fromOccupancyGrid(*msg);
            live_frame_[sensor] = msg->header.frame_id;
          }
          catch (const std::exception& e)
          {
            ROS_WARN_THROTTLE(5.0, "locale_localizer: %s: %s; ignored", topic.c_str(), e.what());
          }
        }));
  }
  belief_pub_ = pnh.advertise<locale_msgs::LocaleBelief>("belief", 1, true);
  markers_pub_ = pnh.advertise<visualization_msgs::MarkerArray>("belief_markers", 1, true);
  image_pub_ = pnh.advertise<sensor_msgs::Image>("belief_image", 1, true);
  if (publish_pose_)
    pose_pub_ = pnh.advertise<geometry_msgs::PoseWithCovarianceStamped>("pose", 1, true);
  initial_pose_sub_ = nh.subscribe("initialpose", 1, &LocaleLocalizer::onInitialPose, this);
  services_.push_back(pnh.advertiseService("recognise", &LocaleLocalizer::recognise, this));
  services_.push_back(pnh.advertiseService("reset_belief", &LocaleLocalizer::resetBelief, this));
  // Started with the parameters read above (the server takes them from the parameter server).
  reconfigure_ = std::make_unique<dynamic_reconfigure::Server<LocalizerConfig>>(pnh);
  reconfigure_->setCallback([this](LocalizerConfig& config, uint32_t level) { onReconfigure(config, level); });
  diagnostics_.setHardwareID(ros::this_node::getName());
  diagnostics_.add("belief", this, &LocaleLocalizer::diagnose);
  diagnostics_timer_ = nh.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent& e) {
    // After ROS time went back (a bag looping) the updater would wait for the time it set ahead, maybe never.
    if (e.current_real < e.last_real)
      diagnostics_.force_update();
    else
      diagnostics_.update();
  });
  publish("reset", false);
}

void LocaleLocalizer::train(locale_topology::LocaleDatabase db)
{
  ROS_INFO("locale_localizer: loading the training map sets of %zu locales ...", db.locales().size());
  auto recogniser = std::make_unique<LocaleRecogniser>(db, std::filesystem::path(database_path_).parent_path().string(),
                                                                            options_);
  filter_ = std::make_unique<locale_topology::BeliefFilter>(db, motion_);
  recogniser_ = std::move(recogniser);
  db_ = std::move(db);
  have_last_pose_ = false;
  ROS_INFO("locale_localizer: %d training map sets, rejection distance %.3f", recogniser_->patterns(),
           recogniser_->defaultThreshold());
}

void LocaleLocalizer::onGraph(const locale_msgs::LocaleGraph::ConstPtr& graph)
{
  (void)graph;  // its content is the file's: read the file, with its training patterns
  const std::string signature = locale_topology::databaseToYaml(db_);
  try
  {
    locale_topology::LocaleDatabase db = locale_topology::loadDatabase(database_path_);
    if (locale_topology::databaseToYaml(db) == signature)
      return;  // the same database: keep the belief
    train(std::move(db));
    publish("reset", false);
  }
  catch (const std::exception& e)
  {
    ROS_ERROR("locale_localizer: the changed database cannot be used (%s); keeping the one in use", e.what());
  }
}

bool LocaleLocalizer::robotPose(double* x, double* y, std::string* problem)
{
  try
  {
    const auto t = tf_buffer_.lookupTransform(frame_id_, base_frame_, ros::Time(0), ros::Duration(0.5));
    *x = t.transform.translation.x;
    *y = t.transform.translation.y;
    return true;
  }
  catch (const tf2::TransformException& e)
  {
    *problem = "no transform " + frame_id_ + " -> " + base_frame_ + " (" + e.what() + "): no motion prediction";
    return false;
  }
}

std::vector<std::pair<double, double>> LocaleLocalizer::robotInLocales(std::string* problem)
{
  const std::string& sensor = sensors_.front();
  if (!live_.count(sensor) || live_frame_[sensor].empty())
    return {};
  geometry_msgs::TransformStamped t;
  try
  {
    t = tf_buffer_.lookupTransform(live_frame_[sensor], base_frame_, ros::Time(0), ros::Duration(0.5));
  }
  catch (const tf2::TransformException& e)
  {
    *problem += (problem->empty() ? "" : "; ") + std::string("no transform ") + live_frame_[sensor] + " -> " +
                base_frame_ + " (" + e.what() + "): the robot's place in the locale is not known";
    return {};
  }
  const auto& live = live_.at(sensor).geometry();
  std::vector<std::pair<double, double>> out = filter_->positions();
  for (size_t c = 0; c < db_.locales().size(); ++c)
  {
    double ox = 0.0, oy = 0.0;
    if (!recogniser_->patternOrigin(static_cast<int>(c), &ox, &oy))
      continue;
    const double lx = t.transform.translation.x - live.origin_x + ox;
    const double ly = t.transform.translation.y - live.origin_y + oy;
    const auto& f = db_.locales()[c].frame;
    out[c] = { f.x + std::cos(f.theta) * lx - std::sin(f.theta) * ly, f.y + std::sin(f.theta) * lx + std::cos(f.theta) * ly };
  }
  return out;
}

void LocaleLocalizer::logNearest(const Recognition& r, const std::vector<double>& prior) const
{
  std::vector<size_t> order(r.distance.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&r](size_t a, size_t b) { return r.distance[a] < r.distance[b]; });
  std::string text;
  for (size_t k = 0; k < std::min<size_t>(3, order.size()) && std::isfinite(r.distance[order[k]]); ++k)
  {
    char item[160];
    std::snprintf(item, sizeof(item), "%s%s at %.3f (prior %.3f, posterior %.3f)", k ? ", " : "",
                  db_.locales()[order[k]].id.c_str(), r.distance[order[k]], prior[order[k]],
                  filter_->belief()[order[k]]);
    text += item;
  }
  ROS_INFO("locale_localizer: nearest %s%s", text.c_str(), r.unknown ? "; rejected" : "");
}

bool LocaleLocalizer::recognise(locale_msgs::RecogniseLocale::Request& req, locale_msgs::RecogniseLocale::Response& res)
{
  recogniseNow(req, res);
  return true;
}

void LocaleLocalizer::onMapperStatus(const locale_msgs::MapperStatus::ConstPtr& status)
{
  const bool finished = was_scanning_ && !status->scanning;
  was_scanning_ = status->scanning;
  if (!finished)
    return;
  locale_msgs::RecogniseLocale::Request req;
  locale_msgs::RecogniseLocale::Response res;
  req.type_hint = mapped_type_hint_;
  recogniseNow(req, res);
  if (res.success)
    ROS_INFO("locale_localizer: mapping finished: %s (%.0f %%), nearest pattern %s", res.belief.most_likely.c_str(),
             100.0 * res.belief.most_likely_probability, res.nearest.c_str());
}

void LocaleLocalizer::recogniseNow(const locale_msgs::RecogniseLocale::Request& req, locale_msgs::RecogniseLocale::Response& res)
{
  std::map<std::string, locale_core::HimmGrid> maps;
  try
  {
    if (!req.map_set.empty())
      maps = locale_core::loadLocaleMapSet(req.map_set);
    else
    {
      for (const std::string& sensor : sensors_)
        if (live_.count(sensor))
          maps.emplace(sensor, live_.at(sensor));
      if (!maps.count(sensors_.front()))
        throw std::runtime_error("no " + sensors_.front() + " grid received on " + mapper_ + "/" +
                                 sensors_.front() + "/grid yet");
    }
    std::string problem;
    double x = 0.0, y = 0.0;
    if (robotPose(&x, &y, &problem))
    {
      if (have_last_pose_)
        filter_->predict(x - last_x_, y - last_y_);
      last_x_ = x;
      last_y_ = y;
      have_last_pose_ = true;
    }
    else
      ROS_WARN("locale_localizer: %s", problem.c_str());
    const auto r = recogniser_->recognise(maps, req.type_hint);
    const std::vector<double> prior = filter_->belief();
    filter_->update(r.likelihood);
    logNearest(r, prior);
    filter_->setRobotPositions(req.map_set.empty() ? robotInLocales(&problem) :
                                                     std::vector<std::pair<double, double>>());
    res.success = true;
    res.message = problem;
    res.nearest = r.nearest >= 0 ? db_.locales()[r.nearest].id : "";
    res.nearest_distance = r.nearest >= 0 ? r.distance[r.nearest] : 0.0;
    res.belief = publish("recognition", r.unknown);
    ++recognitions_;
    unknown_ += r.unknown;
    last_recognition_ = ros::Time::now();
    last_problem_ = problem;
  }
  catch (const std::exception& e)
  {
    ++failed_;
    last_problem_ = e.what();
    res.success = false;
    res.message = e.what();
    ROS_WARN("locale_localizer: recognition failed: %s", e.what());
  }
}

bool LocaleLocalizer::resetBelief(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
{
  filter_->reset();
  have_last_pose_ = false;
  publish("reset", false);
  res.success = true;
  res.message = "every locale equally likely";
  return true;
}

void LocaleLocalizer::onReconfigure(LocalizerConfig& config, uint32_t)
{
  try
  {
    locale_topology::MotionModel motion = motion_;
    motion.sigma_m = config.sigma_m;
    motion.adjacency_share = config.adjacency_share;
    motion.uniform_floor = config.uniform_floor;
    if (!(config.pose_sigma_m > 0.0))
      throw std::invalid_argument("pose_sigma_m must be > 0 m");
    filter_->setMotionModel(motion);  // checks before anything changes
    recogniser_->setDecision(config.temperature, config.rejection_quantile, config.min_rejection_distance);
    motion_ = motion;
    options_.temperature = config.temperature;
    options_.rejection_quantile = config.rejection_quantile;
    options_.min_rejection_distance = config.min_rejection_distance;
    pose_sigma_m_ = config.pose_sigma_m;
    ROS_INFO("locale_localizer: temperature %.3f, rejection quantile %.2f (distance %.3f, none rejected within "
             "%.3f), sigma %.2f m, adjacency %.2f, floor %.3f, pose sigma %.2f m",
             config.temperature, config.rejection_quantile, recogniser_->defaultThreshold(),
             config.min_rejection_distance, config.sigma_m,
             config.adjacency_share, config.uniform_floor, config.pose_sigma_m);
  }
  catch (const std::invalid_argument& e)
  {
    ROS_ERROR("locale_localizer: reconfiguration refused (%s); keeping the values in use", e.what());
    filter_->setMotionModel(motion_);
    config.temperature = options_.temperature;
    config.rejection_quantile = options_.rejection_quantile;
    config.min_rejection_distance = options_.min_rejection_distance;
    config.sigma_m = motion_.sigma_m;
    config.adjacency_share = motion_.adjacency_share;
    config.uniform_floor = motion_.uniform_floor;
    config.pose_sigma_m = pose_sigma_m_;
  }
}

void LocaleLocalizer::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  const std::vector<double>& b = filter_->belief();
  const int best = filter_->mostLikely();
  const double entropy = locale_topology::normalisedEntropy(b);
  using diagnostic_msgs::DiagnosticStatus;
  if (recognitions_ == 0)
    stat.summary(DiagnosticStatus::WARN, "no recognition yet");
  else if (b[best] < 0.5)
    stat.summary(DiagnosticStatus::WARN, "not sure: " + db_.locales()[best].id + " at " +
                                             std::to_string(static_cast<int>(100.0 * b[best] + 0.5)) + " %");
  else
    stat.summary(DiagnosticStatus::OK, db_.locales()[best].id);
  stat.add("most likely", db_.locales()[best].id);
  stat.addf("probability", "%.3f", b[best]);
  stat.addf("normalised entropy", "%.3f", entropy);
  stat.add("locales", db_.locales().size());
  stat.add("training patterns", recogniser_->patterns());
  stat.add("recognitions", recognitions_);
  stat.add("recognitions unknown", unknown_);
  stat.add("recognitions failed", failed_);
  stat.addf("since the last recognition (s)", "%.1f",
            last_recognition_.isZero() ? -1.0 : (ros::Time::now() - last_recognition_).toSec());
  if (!last_problem_.empty())
    stat.add("last problem", last_problem_);
}

void LocaleLocalizer::onInitialPose(const ros::MessageEvent<const geometry_msgs::PoseWithCovarianceStamped>& event)
{
  if (event.getPublisherName() == ros::this_node::getName())
    return;
  const auto msg = event.getMessage();
  const std::string frame = msg->header.frame_id.empty() ? frame_id_ : msg->header.frame_id;
  double x = msg->pose.pose.position.x, y = msg->pose.pose.position.y;
  try
  {
    if (frame != frame_id_)  // the latest transform: rviz stamps its estimate with the current time
    {
      const auto t = tf_buffer_.lookupTransform(frame_id_, frame, ros::Time(0), ros::Duration(0.5));
      const locale_core::Pose2D p = locale_mapping::toPose2D(t.transform).compose(locale_core::Pose2D{ x, y, 0.0 });
      x = p.x;
      y = p.y;
    }
    const double var = (msg->pose.covariance[0] + msg->pose.covariance[7]) / 2.0;
    const double sigma = std::max(pose_sigma_m_, std::isfinite(var) && var > 0.0 ? std::sqrt(var) : 0.0);
    filter_->seedNear(x, y, sigma);
  }
  catch (const tf2::TransformException& e)
  {
    ROS_WARN("locale_localizer: initialpose in frame '%s' ignored: no transform to %s (%s)",
             frame.c_str(), frame_id_.c_str(), e.what());
    return;
  }
  catch (const std::invalid_argument& e)
  {
    ROS_WARN("locale_localizer: initialpose ignored: %s", e.what());
    return;
  }
  // The next displacement is measured from here; without the robot's pose it starts at the next recognition.
  std::string problem;
  have_last_pose_ = robotPose(&last_x_, &last_y_, &problem);
  const locale_msgs::LocaleBelief b = publish("initialpose", false);
  ROS_INFO("locale_localizer: belief seeded at (%.2f, %.2f) in %s: %s (%.0f %%)", x, y, frame_id_.c_str(),
           b.most_likely.c_str(), 100.0 * b.most_likely_probability);
}

locale_msgs::LocaleBelief LocaleLocalizer::publish(const std::string& source, bool unknown)
{
  locale_msgs::LocaleBelief b;
  b.header.stamp = ros::Time::now();
  b.header.frame_id = frame_id_;
  b.source = source;
  b.unknown = unknown;
  for (const auto& l : db_.locales())
    b.locale_ids.push_back(l.id);
  b.probabilities = filter_->belief();
  const int best = filter_->mostLikely();
  b.most_likely = unknown ? "unknown" : db_.locales()[best].id;
  b.most_likely_probability = filter_->belief()[best];
  belief_pub_.publish(b);
  markers_pub_.publish(locale_manager::toMarkers(db_, frame_id_, filter_->belief()));
  image_pub_.publish(beliefBarChart(b, db_));
  if (source == "recognition" && !unknown)
    broadcastLocaleFrame(db_.locales()[best]);
  if (publish_pose_ && ((source == "recognition" && !unknown) || source == "initialpose"))
  {
    // Position only: a locale says nothing of the heading, so its variance is a uniform angle's (pi^2 / 3).
    const auto e = filter_->positionEstimate(pose_sigma_m_);
    geometry_msgs::PoseWithCovarianceStamped pose;
    pose.header = b.header;
    pose.pose.pose.position.x = e.x;
    pose.pose.pose.position.y = e.y;
    pose.pose.pose.orientation.w = 1.0;
    pose.pose.covariance[0] = e.cov_xx;
    pose.pose.covariance[1] = pose.pose.covariance[6] = e.cov_xy;
    pose.pose.covariance[7] = e.cov_yy;
    pose.pose.covariance[35] = M_PI * M_PI / 3.0;
    pose_pub_.publish(pose);
  }
  return b;
}

void LocaleLocalizer::broadcastLocaleFrame(const locale_topology::Locale& l)
{
  tf2::Transform building_to_locale(tf2::Quaternion(tf2::Vector3(0, 0, 1), l.frame.theta),
                                    tf2::Vector3(l.frame.x, l.frame.y, 0.0));
  tf2::Transform odom_to_building = tf2::Transform::getIdentity();
  if (frame_id_ != odom_frame_)
  {
    try
    {
      const auto t = tf_buffer_.lookupTransform(odom_frame_, frame_id_, ros::Time(0), ros::Duration(0.5));
      odom_to_building.setOrigin(tf2::Vector3(t.transform.translation.x, t.transform.translation.y,
                                              t.transform.translation.z));
      odom_to_building.setRotation(tf2::Quaternion(t.transform.rotation.x, t.transform.rotation.y,
                                                   t.transform.rotation.z, t.transform.rotation.w));
    }
    catch (const tf2::TransformException& e)
    {
      ROS_WARN("locale_localizer: no transform %s -> %s (%s): the locale frame is not broadcast",
               odom_frame_.c_str(), frame_id_.c_str(), e.what());
      return;
    }
  }
  const tf2::Transform odom_to_locale = odom_to_building * building_to_locale;
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time::now();
  t.header.frame_id = odom_frame_;
  t.child_frame_id = locale_frame_;
  t.transform.translation.x = odom_to_locale.getOrigin().x();
  t.transform.translation.y = odom_to_locale.getOrigin().y();
  t.transform.translation.z = odom_to_locale.getOrigin().z();
  const tf2::Quaternion q = odom_to_locale.getRotation();
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  t.transform.rotation.w = q.w();
  static_broadcaster_.sendTransform(t);
}

}  // namespace locale_localization
