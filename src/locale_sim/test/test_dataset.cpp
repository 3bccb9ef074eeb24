#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <unistd.h>

#include "locale_sim/dataset.h"
#include "locale_world/world_io.h"

using namespace locale_sim;
using locale_world::loadWorld;
using locale_world::parseWorld;

namespace
{
const World& floor3()
{
  static const World world = loadWorld(std::string(LOCALE_SIM_MAPS) + "/eb_floor3.world.yaml");
  return world;
}
}  // namespace

TEST(Exploration, EveryLocaleOfTheDefaultWorldIsExploredWithinItsRegion)
{
  const RobotDescription robot;
  DatasetOptions options;
  for (const Locale& locale : floor3().locales())
  {
    const ExplorationPlan plan = planExploration(floor3(), locale, 0, 1, options.exploration);
    EXPECT_GE(plan.waypoints.size(), 2u) << locale.id;
    const double limit = locale.type == LocaleType::kDoor ? locale.radius + 0.6 : 0.0;
    for (const Vec2& p : plan.waypoints)
    {
      if (locale.type == LocaleType::kDoor)
        EXPECT_LE((p - locale.frame.position()).norm(), limit) << locale.id;
      else
        EXPECT_TRUE(locale.contains(p)) << locale.id << " (" << p.x << ", " << p.y << ")";
    }
    EXPECT_LE(std::hypot(plan.map_error.x, plan.map_error.y), options.exploration.map_offset_max + 1e-12);
    EXPECT_LE(std::abs(plan.map_error.theta), options.exploration.map_heading_max + 1e-12);
    locale_core::DatasetIndexRow record;
    const auto grids = mapLocaleRun(floor3(), robot, locale, 0, options, &record);
    ASSERT_EQ(grids.size(), datasetSensors().size());
    EXPECT_GT(record.path_length, locale.type == LocaleType::kDoor ? 3.0 : 4.0) << locale.id;
    EXPECT_GT(record.cells[0].second, 300) << locale.id << ": the sonar grid grew";
    EXPECT_GT(record.cells[1].second, 30) << locale.id << ": the IR grid grew";
    // The route: the start, then the waypoints, in the locale frame (what a robot repeats to map it again).
    ASSERT_EQ(record.route.size(), plan.waypoints.size() + 1) << locale.id;
    const Pose2D start = locale.frame.inverse().compose(plan.start);
    EXPECT_NEAR(record.route[0].x, start.x, 1e-9);
    EXPECT_NEAR(record.route[0].y, start.y, 1e-9);
    const Vec2 last = locale.frame.compose(Pose2D{ record.route.back().x, record.route.back().y, 0.0 }).position();
    EXPECT_NEAR((last - plan.waypoints.back()).norm(), 0.0, 1e-9) << locale.id;
    if (locale.type == LocaleType::kRoom)
    {
      EXPECT_GT(record.route[0].y, 0.0) << locale.id << ": a room's route starts inside, y into the room";
    }
  }
  EXPECT_EQ(locale_core::routeField({ Vec2{ 0.1, 0.75 }, Vec2{ -1.234, 2.0 } }), "0.10 0.75;-1.23 2.00");
}

TEST(Exploration, RoomRoutesKeepTheRoomClearanceFromFurniture)
{
  // A delivery robot repeats a room's route with legs that stop for an echo within 0.5 m beside: the default
  // world's benches are 1 m apart, so at the doorway's 0.4 m the routes ran between them.
  const ExplorationOptions options;
  for (const Locale& locale : floor3().locales())
  {
    if (locale.type != LocaleType::kRoom)
      continue;
    for (int run = 0; run < 10; ++run)
    {
      const ExplorationPlan plan = planExploration(floor3(), locale, run, 1, options);
      ASSERT_GE(plan.waypoints.size(), 2u) << locale.id;
      for (size_t i = 0; i + 1 < plan.waypoints.size(); ++i)
        for (int step = 0; step <= 10; ++step)
        {
          const Vec2 p = plan.waypoints[i] + (plan.waypoints[i + 1] - plan.waypoints[i]) * (step / 10.0);
          // The entry (0.6 to 0.9 m inside the doorway) is where it is; the lattice joins it at 0.9 times
          // the clearance.
          if ((p - plan.start.position()).norm() < 0.6)
            continue;
          EXPECT_GE(floor3().clearance(p, 0.05, 1.0), 0.9 * options.room_clearance - 1e-9)
              << locale.id << " run " << run << " at (" << p.x << ", " << p.y << ")";
        }
    }
  }
}

TEST(Exploration, ARoomTooCrampedForTheRoomClearanceIsExploredAtTheDoorwayClearance)
{
  // 2.4 m x 1.2 m behind a doorway: no lattice point lies 0.55 m from every wall, three lie 0.45 m off.
  const World world = parseWorld(R"(
format_version: 1
name: cramped
surfaces:
  - {id: front_west, kind: wall, points: [[0, 0], [1.0, 0]], closed: false, height: 2.5, smooth: false, intensity: 0.5}
  - {id: front_east, kind: wall, points: [[1.9, 0], [2.4, 0]], closed: false, height: 2.5, smooth: false, intensity: 0.5}
  - {id: rest, kind: wall, points: [[2.4, 0], [2.4, 1.2], [0, 1.2], [0, 0]], closed: false, height: 2.5, smooth: false,
     intensity: 0.5}
rooms:
  - {id: box, name: "Box", polygon: [[0, 0], [2.4, 0], [2.4, 1.2], [0, 1.2]], doors: [d]}
doorways:
  - {id: d, a: [1.0, 0], b: [1.9, 0], room: box, open: true}
)",
                                 "cramped");
  const Locale* room = nullptr;
  for (const Locale& l : world.locales())
    if (l.type == LocaleType::kRoom)
      room = &l;
  ASSERT_NE(room, nullptr);
  const ExplorationOptions options;
  const ExplorationPlan plan = planExploration(world, *room, 0, 1, options);
  ASSERT_GE(plan.waypoints.size(), 2u);
  double nearest = 1.0;
  for (const Vec2& p : plan.waypoints)
    nearest = std::min(nearest, world.clearance(p, 0.05, 1.0));
  EXPECT_LT(nearest, options.room_clearance);
  EXPECT_GE(nearest, 0.9 * options.clearance - 1e-9);
}

TEST(Exploration, RunsDifferAndAreDeterministicBySeed)
{
  const Locale& room = floor3().locale("room_eb330");
  DatasetOptions options;
  const RobotDescription robot;
  locale_core::DatasetIndexRow r0, r0_again, r1, other_seed;
  const auto a = mapLocaleRun(floor3(), robot, room, 0, options, &r0);
  const auto b = mapLocaleRun(floor3(), robot, room, 0, options, &r0_again);
  const auto c = mapLocaleRun(floor3(), robot, room, 1, options, &r1);
  options.seed = 2;
  const auto d = mapLocaleRun(floor3(), robot, room, 0, options, &other_seed);
  for (size_t k = 0; k < a.size(); ++k)
    EXPECT_TRUE(a[k].grid == b[k].grid) << a[k].sensor;
  EXPECT_FALSE(a[0].grid == c[0].grid) << "another run, another path";
  EXPECT_FALSE(a[0].grid == d[0].grid) << "another seed, another dataset";
  EXPECT_NE(r0.map_error->x, r1.map_error->x);
  EXPECT_DOUBLE_EQ(r0.path_length, r0_again.path_length);
}

TEST(Dataset, WritesMapsAndAnIndex)
{
  const auto dir = std::filesystem::temp_directory_path() / ("locale_sim_dataset_" + std::to_string(::getpid()));
  DatasetOptions options;
  options.runs = 2;
  options.locales = { "door_d312", "room_eb312" };
  int calls = 0;
  const auto records = buildDataset(floor3(), RobotDescription(), dir.string(), options, [&](int done, int total) {
    ++calls;
    EXPECT_LE(done, total);
  });
  EXPECT_EQ(records.size(), 4u);
  EXPECT_EQ(calls, 4);
  std::ifstream index(dir / "index.csv");
  std::string header, line;
  std::getline(index, header);
  EXPECT_EQ(header.rfind("locale_id,locale_name,locale_type,run,seed,path_length_m", 0), 0u);
  int rows = 0;
  std::set<std::string> names;
  while (std::getline(index, line))
  {
    ++rows;
    const std::string map = line.substr(0, line.find(','));
    names.insert(map);
  }
  EXPECT_EQ(rows, 4);
  EXPECT_EQ(names, (std::set<std::string>{ "door_d312", "room_eb312" }));
  const auto loaded = locale_core::loadLocaleMaps((dir / "room_eb312").string(), "room_eb312_run01");
  ASSERT_EQ(loaded.size(), datasetSensors().size());
  EXPECT_EQ(loaded[0].grid.countSensed(), records[3].cells[0].second);
  EXPECT_THROW(
      {
        DatasetOptions bad = options;
        bad.locales = { "room_nowhere" };
        buildDataset(floor3(), RobotDescription(), dir.string(), bad);
      },
      std::out_of_range);
  std::filesystem::remove_all(dir);
}

TEST(VisionMaps, LieOnTheSurfacesTheCamerasSee)
{
  // Placed with the true pose, so what is measured is lateral-motion vision, not odometry drift.
  DatasetOptions options;
  options.map_with_ground_truth = true;
  const RobotDescription robot;
  int occupied = 0, near_surface = 0;
  for (const char* id : { "room_eb325", "room_eb340", "room_eb360", "room_eb330" })
    for (int run = 0; run < 2; ++run)
    {
      const Locale& room = floor3().locale(id);
      locale_core::DatasetIndexRow record;
      const auto grids = mapLocaleRun(floor3(), robot, room, run, options, &record);
      const locale_core::HimmGrid& vision = grids.back().grid;
      ASSERT_EQ(grids.back().sensor, "vision");
      const Pose2D map_frame = planExploration(floor3(), room, run, options.seed, options.exploration).map_frame;
      for (int y = 0; y < vision.height(); ++y)
        for (int x = 0; x < vision.width(); ++x)
          if (vision.at(x, y) >= 3)  // at least one located edge more than the rays that cleared it
          {
            double cx, cy;
            vision.cellCentre({ x, y }, &cx, &cy);
            const Vec2 world = map_frame.compose(Pose2D{ cx, cy, 0.0 }).position();
            ++occupied;
            near_surface += floor3().clearance(world, robot.cameras.mount_height, 1.0) <= 0.4;
          }
    }
  ASSERT_GT(occupied, 100) << "the rooms' posters, frames and furniture edges give points";
  EXPECT_GE(near_surface, 0.8 * occupied) << near_surface << " of " << occupied << " occupied vision cells";
}
