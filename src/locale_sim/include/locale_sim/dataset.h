/**
 * @file dataset.h
 * @brief The thesis dataset, built in-process: every locale explored N times by the simulated
 * robot, each run's sonar, IR and bumper HIMM grids built in that run's map frame from odometry.
 *
 * The same core code as the nodes (simulator, exploration, HIMM models); no ROS message passing.
 */
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "locale_core/dataset_index.h"
#include "locale_core/grid_builder.h"
#include "locale_core/himm_grid.h"
#include "locale_core/locale_map_io.h"
#include "locale_core/sensor_models.h"
#include "locale_sim/exploration.h"
#include "locale_sim/robot_description.h"
#include "locale_world/world.h"
#include "locale_vision/epi.h"

namespace locale_sim
{
struct DatasetOptions
{
  int runs = 10;                 ///< map sets per locale
  uint64_t seed = 1;
  int jobs = 2;                  ///< worker threads
  std::vector<std::string> locales;  ///< empty: every locale of the world
  /// Evaluation only: place readings with the true pose instead of the odometry, to measure a
  /// sensor model apart from odometry drift.
  bool map_with_ground_truth = false;
  /// Leave out runs whose locale cannot be explored (named in `skipped`) instead of failing.
  bool skip_unexplorable = false;
  ExplorationOptions exploration;
  locale_core::HimmUpdateRules rules;
  locale_vision::LmvOptions lmv;  ///< the vision map: lateral-motion vision of the side cameras
  /// Also forward-motion vision of the forward camera into the vision map. Off: measured on the
  /// default world, 72% of FMV's points lie within 0.4 m of a surface against LMV's 97%.
  bool forward_motion_vision = false;
  /// Grid placement in the map frame (y into the room): doors centred, rooms reaching 18 m in.
  locale_core::GridGeometry door_grid{ 100, 100, 0.2, -10.0, -10.0 };
  locale_core::GridGeometry room_grid{ 100, 100, 0.2, -10.0, -2.0 };
  /// The maps each run records, of datasetSensors(robot); empty: all of them.
  std::vector<std::string> sensors;
  /// The laser map's limits (as the mapper's laser plugin and log_to_maps take them): by default a beam
  /// acts up to the laser's max_range and one with no return clears that far.
  locale_core::RangeLimits laser_limits;
  int people = 0;  ///< people walking within 8 m of the locale during each run (Simulator's people)

  /// @throws std::invalid_argument naming a sensor the robot does not have or a bad option.
  void validate(const RobotDescription& robot) const;
};

/**
 * @brief The real-like preset, as a robot of the real logs sees a building: only the laser map, rooms
 * visited in part, doorways passed straight through both ways, map frames from the robot's path, three
 * people walking by, a room's grid centred on its doorway like a doorway's (the corridor and what is seen
 * across it in the map). The robot must have a laser (config/rome_front_laser.yaml).
 */
void applyRealLike(DatasetOptions* options);

/// The thesis robot's maps, in the order of the saved frames: sonar, infrared, bumper, vision.
const std::vector<std::string>& datasetSensors();
/// The maps a robot can record, in the order of the saved frames: the thesis's four, then "laser" when
/// it has a planar laser.
std::vector<std::string> datasetSensors(const RobotDescription& robot);

/**
 * @brief Explores one locale once and returns its grids (not saved). `record` is the run's index row: its
 * route (the start, then the waypoints it drove through, in the locale frame: a robot that learned the
 * locale from this run maps it again the same way, as the delivery planner does), its map error and the
 * map set's name `<locale id>/<locale id>_runNN`.
 */
std::vector<locale_core::SensorGrid> mapLocaleRun(const World& world, const RobotDescription& robot,
                                                  const Locale& locale, int run, const DatasetOptions& options,
                                                  locale_core::DatasetIndexRow* record);

/**
 * @brief Builds every run, saves each run's maps under out_dir/<locale id>/ and writes
 * out_dir/index.csv (atomically, last). `progress(done, total)` is called after each run.
 * @throws std::runtime_error naming a locale that cannot be explored or a file that cannot be written.
 */
std::vector<locale_core::DatasetIndexRow> buildDataset(const World& world, const RobotDescription& robot,
                                                      const std::string& out_dir, const DatasetOptions& options,
                                                      const std::function<void(int, int)>& progress = nullptr,
                                                      std::vector<std::string>* skipped = nullptr);

/// The simulator's options for one run (its noise seed, the side cameras only); the simulator node's
/// exploration mode uses them too. @throws std::invalid_argument if the locale is not one of the world's.
SimulatorOptions runSimulatorOptions(const World& world, const RobotDescription& robot, const Locale& locale, int run,
                                     uint64_t dataset_seed);

/// A camera mounted within 30 degrees of +-90 degrees looks sideways: LMV can use it, FMV cannot.
bool looksSideways(const Pose2D& mount);

/// The cameras that look sideways.
std::vector<int> sideCameras(const RobotDescription& robot);

/// The grid geometry a run of this locale type is built in.
const locale_core::GridGeometry& gridFor(const Locale& locale, const DatasetOptions& options);

}  // namespace locale_sim
