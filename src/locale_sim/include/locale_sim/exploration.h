/**
 * @file exploration.h
 * @brief Scripted exploration of a locale: different starts, loops and speeds per run, and the
 * run's map frame, which the robot takes from its own (imperfect) perception of the doorway.
 */
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "locale_sim/simulator.h"
#include "locale_world/world.h"

namespace locale_sim
{
/// How a run visits its locale.
enum class VisitStyle
{
  kExplore,   ///< the thesis's: a room explored in loops from its doorway; a doorway entered and left again
  kPartial,   ///< rooms: in from the corridor, a few metres into the room, and out again
  kPass,      ///< doorways: straight through, into the room on even runs and out of it on odd runs
  kCorridor,  ///< doorways: along the corridor past the doorway without entering, both ways by run parity
};

/// "explore", "partial", "pass", "corridor".
const char* visitStyleName(VisitStyle style);
/// @throws std::invalid_argument naming the unknown style and the known ones.
VisitStyle visitStyleFromName(const std::string& name);

struct ExplorationOptions
{
  double map_offset_max = 0.5;                 ///< m: the map frame's origin is this far off the ideal, at most
  double map_heading_max = 15.0 * M_PI / 180;  ///< rad: and its heading
  double speed_min = 0.25, speed_max = 0.5;    ///< m/s, drawn per run
  double clearance = 0.4;                      ///< m from the robot centre to any obstacle (doorways are 0.9 m)
  /// m, inside a room: the route a delivery robot repeats there (its careful legs stop for an echo within
  /// 0.5 m beside) must keep that far from furniture; a room too cramped for it is explored at `clearance`.
  double room_clearance = 0.55;
  double door_depth = 2.0;                     ///< m: door locales are mapped this far into the room
  double max_duration = 300.0;                 ///< s: a run ends by then whatever happens
  VisitStyle room_visit = VisitStyle::kExplore;  ///< kExplore or kPartial
  VisitStyle door_visit = VisitStyle::kExplore;  ///< kExplore, kPass or kCorridor
  double partial_depth_min = 1.5, partial_depth_max = 4.0;  ///< m from the doorway a partial visit reaches
  /// The map frame from the robot's own path, as a robot without a plan of the building takes it: origin
  /// where the route passes nearest the doorway's centre, y along the direction of travel there, then
  /// path_frame_offset (m, sigma per axis) and path_frame_heading (rad, sigma) of perception noise. A
  /// doorway passed out of the room so has a frame turned 180 degrees. Off: the locale frame perturbed
  /// by map_offset_max and map_heading_max.
  bool frame_from_path = false;
  double path_frame_offset = 0.1, path_frame_heading = 3.0 * M_PI / 180;

  /// @throws std::invalid_argument naming a style that does not fit the locale type or a bad depth.
  void validate() const;
};

/// One run's plan: where it starts, the waypoints, its speeds and its map frame.
struct ExplorationPlan
{
  Pose2D start;                  ///< world frame
  std::vector<Vec2> waypoints; ///< world frame, driven in order
  double speed = 0.35, turn_rate = 0.8;
  Pose2D map_frame;              ///< world frame: the locale frame as this run perceived it
  Pose2D map_error;              ///< the perturbation, in the locale frame (ground truth, for evaluation only)
};

/**
 * @brief A deterministic plan for run `run` of a locale.
 * @throws std::runtime_error if the locale leaves no collision-free waypoints.
 */
ExplorationPlan planExploration(const World& world, const Locale& locale, int run, uint64_t seed,
                                const ExplorationOptions& options = ExplorationOptions());

/// Drives a plan: turn towards the next waypoint, then go, correcting the heading on the way.
class WaypointFollower : public Controller
{
public:
  explicit WaypointFollower(const ExplorationPlan& plan, double max_duration = 300.0);
  void command(double time, const Pose2D& truth, bool blocked, double* speed, double* turn_rate) override;
  bool done() const { return done_; }
  /// When it finished; a run's sensing ends at the next whole second after it (see runEnd()).
  double doneTime() const { return done_time_; }
  double runEnd() const { return std::floor(done_time_) + 1.0; }
  double pathLength() const { return path_length_; }

private:
  ExplorationPlan plan_;
  double max_duration_;
  size_t next_ = 0;
  bool done_ = false;
  double done_time_ = 0.0;
  double blocked_since_ = -1.0;
  double path_length_ = 0.0;
  Pose2D last_;
  bool started_ = false;
};

}  // namespace locale_sim
