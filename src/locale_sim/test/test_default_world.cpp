#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "locale_sim/robot_description.h"
#include "locale_world/world_io.h"

using namespace locale_world;
using locale_sim::RobotDescription;

TEST(DefaultWorld, IsTheThesisFloor)
{
  const World world = loadWorld(std::string(LOCALE_SIM_MAPS) + "/eb_floor3.world.yaml");
  ASSERT_EQ(world.rooms().size(), 10u);
  ASSERT_EQ(world.locales().size(), 20u) << "10 rooms and 10 doors";
  double smallest = 1e9, largest = 0.0;
  for (const Room& r : world.rooms())
  {
    EXPECT_EQ(r.name.rfind("EB 3", 0), 0u) << r.name;
    const double w = r.polygon[1].x - r.polygon[0].x, d = r.polygon[2].y - r.polygon[1].y;
    smallest = std::min(smallest, std::min(w, d));
    largest = std::max(largest, std::max(w, d));
    // Each doorway lets the 0.6 m robot through.
    const Doorway& door = world.doorway(r.doors.front());
    EXPECT_GE(world.clearance(door.centre(), 0.1), 0.3 + 0.1) << door.id;
  }
  EXPECT_GE(smallest, 3.0);
  EXPECT_LE(largest, 15.0);
  // Furniture the sonar ring misses, and acoustically smooth surfaces.
  int low = 0, smooth = 0, banded = 0;
  for (const Surface& s : world.surfaces())
  {
    low += s.kind == "table" && s.height < RobotDescription().sonar.height;
    smooth += s.smooth;
    banded += !s.bands.empty();
  }
  EXPECT_GE(low, 8);
  EXPECT_GE(smooth, 10);
  EXPECT_GE(banded, 10);
  // The look-alike pairs have the same size.
  auto size = [&](const std::string& id) {
    const Room& r = world.room(id);
    return std::make_pair(r.polygon[1].x - r.polygon[0].x, r.polygon[2].y - r.polygon[1].y);
  };
  for (const auto& [a, b] : { std::make_pair("eb330", "eb350"), std::make_pair("eb335", "eb345") })
  {
    EXPECT_NEAR(size(a).first, size(b).first, 1e-9) << a << " / " << b;
    EXPECT_NEAR(size(a).second, size(b).second, 1e-9) << a << " / " << b;
  }
  // Door frames put y into the room: for a north room y points north.
  EXPECT_NEAR(world.locale("door_d330").frame.theta, 0.0, 1e-9);
  EXPECT_NEAR(std::abs(world.locale("door_d325").frame.theta), M_PI, 1e-9);
}
