/**
 * @file belief_filter.h
 * @brief A discrete Bayes filter over the locales of a database (thesis section 6.3). ROS-free.
 *
 * The belief is a probability per locale (database order). Motion predicts it: the robot's displacement
 * in the building frame since the last recognition moves each locale's mass to the locales near where
 * that displacement leads, so going along the corridor makes the locales ahead more likely than those
 * behind. Adjacent locales (a door and its room, neighbouring doors) then share some mass, and a small
 * uniform floor keeps every locale possible, so a surprising recognition (a kidnapped robot) recovers.
 * A recognition is a likelihood per locale: posterior = prior x likelihood, normalised.
 *
 * A locale's position stands for where the robot is when it is in that locale, which is off by however
 * far from the locale's origin the robot stood when it was recognised (at the end of a door's pattern,
 * 1.6 m along the corridor). Where a recognition knows the robot's place within each locale, it says so
 * (setRobotPositions) and the next prediction moves each locale's mass from there.
 */
#pragma once

#include <string>
#include <vector>

#include "locale_topology/locale_database.h"

namespace locale_topology
{
struct MotionModel
{
  double sigma_m = 2.0;            ///< spread of where a displacement leads (odometry drift, locale size)
  double sigma_per_metre = 0.1;    ///< added spread per metre travelled
  double adjacency_share = 0.15;   ///< fraction of each locale's mass shared with its neighbours
  double uniform_floor = 0.02;     ///< fraction of the mass spread over all locales (kidnap recovery)
  /// A door and the room entered through it share one position: the room's is its frame origin
  /// moved this far along its y axis (into the room), so that entering the room is a displacement.
  double room_depth_m = 2.0;
};

class BeliefFilter
{
public:
  /// @throws std::invalid_argument for an empty database or a bad model (negative or non-finite values).
  BeliefFilter(const LocaleDatabase& db, const MotionModel& model = MotionModel());

  /// Every locale equally likely.
  void reset();
  /// A new motion model for the next predictions (a user tuning it live); the belief is kept.
  /// @throws std::invalid_argument for a bad model or another room_depth_m (it placed the rooms).
  void setMotionModel(const MotionModel& model);
  const MotionModel& motionModel() const { return model_; }
  /// A given belief (normalised). @throws std::invalid_argument for a wrong size, negative values or all 0.
  void setBelief(std::vector<double> belief);
  /**
   * @brief A belief seeded from a position someone gives (an rviz "2D Pose Estimate", a metric localizer):
   * each locale weighted by a Gaussian of its position's distance from (x, y) (building frame), `sigma_m`
   * across; the robot positions are forgotten. A locale far from every position still gets the nearest's
   * share of the Gaussian's tail, so the belief is never all 0.
   * @throws std::invalid_argument for a non-finite coordinate or a sigma that is not > 0 and finite.
   */
  void seedNear(double x, double y, double sigma_m);

  /// The robot moved by (dx, dy) in the building frame since the last recognition: each locale's mass
  /// moves from its robot position (setRobotPositions; else the locale's own position) by (dx, dy).
  void predict(double dx, double dy);

  /**
   * @brief Where the robot stands (building frame, database order) if it is in each locale, as the last
   * recognition placed it; used by the next predict() only. An empty vector forgets them.
   * @throws std::invalid_argument for a wrong size or a non-finite coordinate.
   */
  void setRobotPositions(std::vector<std::pair<double, double>> positions);

  /**
   * @brief A recognition: per-locale likelihoods (database order, >= 0). Returns the posterior. If every
   * locale the prior allows has likelihood 0 (the robot cannot be where the belief says), the posterior is
   * the normalised likelihood alone. @throws std::invalid_argument for a wrong size, negative or NaN values,
   * or all 0.
   */
  const std::vector<double>& update(const std::vector<double>& likelihood);

  const std::vector<double>& belief() const { return belief_; }
  int mostLikely() const;

  /// Where the belief puts the robot (building frame) and how sure it is: a pose a metric localizer can take.
  struct PositionEstimate
  {
    double x = 0.0, y = 0.0;
    double cov_xx = 0.0, cov_xy = 0.0, cov_yy = 0.0;  ///< m^2
  };
  /**
   * @brief The belief-weighted mean of where the robot stands in each locale (the last recognition's robot
   * positions, else the locales' positions) and its covariance, plus `floor_sigma_m`^2 on the diagonal for
   * how far the robot may be from that place within the locale.
   * @throws std::invalid_argument for a floor that is negative or not finite.
   */
  PositionEstimate positionEstimate(double floor_sigma_m) const;
  /// Where the filter places each locale (x, y) in the building frame.
  const std::vector<std::pair<double, double>>& positions() const { return positions_; }

private:
  MotionModel model_;
  std::vector<double> belief_;
  std::vector<std::pair<double, double>> positions_;
  std::vector<std::pair<double, double>> robot_positions_;  ///< empty: the robot is at the locales' positions
  std::vector<std::vector<int>> neighbours_;
};

/// A belief's entropy over its maximum, log(n): 0 sure of one locale, 1 every locale alike (1 for n = 1).
double normalisedEntropy(const std::vector<double>& belief);

}  // namespace locale_topology
