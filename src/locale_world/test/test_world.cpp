#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <set>

#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "locale_world/door_graph.h"
#include "locale_world/world_io.h"
#include "world_fixtures.h"

using namespace locale_world;

TEST(World, RayMeetsNearestVisibleSurface)
{
  const World world = fixtures::emptyRoom();
  RayHit hit;
  ASSERT_TRUE(world.castRay({ 2.0, 3.0 }, 0.0, 20.0, 0.9, &hit));
  EXPECT_NEAR(hit.distance, 8.0, 1e-9);
  EXPECT_NEAR(hit.incidence, 0.0, 1e-9);
  ASSERT_TRUE(world.castRay({ 2.0, 3.0 }, M_PI / 4, 20.0, 0.9, &hit));
  EXPECT_NEAR(hit.distance, 3.0 * std::sqrt(2.0), 1e-9);  // the north wall at y = 6
  EXPECT_NEAR(hit.incidence, M_PI / 4, 1e-9);
  EXPECT_FALSE(world.castRay({ 2.0, 3.0 }, 0.0, 5.0, 0.9, &hit)) << "beyond max range";
  // Out through the doorway: nothing.
  EXPECT_FALSE(world.castRay({ 5.0, 3.0 }, -M_PI / 2, 20.0, 0.9, &hit));
}

TEST(World, LowSurfacesAreBelowHighSensors)
{
  const World world = fixtures::emptyRoom({ fixtures::box("table", 4, 2, 6, 4, 0.75, "table") });
  RayHit hit;
  ASSERT_TRUE(world.castRay({ 1.0, 3.0 }, 0.0, 20.0, 0.25, &hit));
  EXPECT_NEAR(hit.distance, 3.0, 1e-9);
  ASSERT_TRUE(world.castRay({ 1.0, 3.0 }, 0.0, 20.0, 0.9, &hit));
  EXPECT_NEAR(hit.distance, 9.0, 1e-9);
}

TEST(World, DoorAndRoomLocalesHaveTheDoorwayFrame)
{
  const World world = fixtures::emptyRoom();
  ASSERT_EQ(world.locales().size(), 2u);
  const Locale& door = world.locale("door_d1");
  const Locale& room = world.locale("room_r1");
  EXPECT_EQ(door.type, LocaleType::kDoor);
  EXPECT_NEAR(door.frame.x, 5.0, 1e-12);
  EXPECT_NEAR(door.frame.y, 0.0, 1e-12);
  // y axis into the room (+y in the world): x axis along +x.
  EXPECT_NEAR(door.frame.theta, 0.0, 1e-12);
  EXPECT_NEAR(room.frame.theta, door.frame.theta, 1e-12);
  EXPECT_TRUE(door.contains({ 5.0, 2.9 }));
  EXPECT_FALSE(door.contains({ 5.0, 3.1 }));
  EXPECT_TRUE(room.contains({ 9.0, 5.0 }));
  EXPECT_THROW(world.locale("room_nowhere"), std::out_of_range);
}

TEST(World, ClosingADoorPutsALeafInTheOpening)
{
  World world = fixtures::emptyRoom();
  RayHit hit;
  world.setDoorOpen("d1", false);
  ASSERT_TRUE(world.castRay({ 5.0, 3.0 }, -M_PI / 2, 20.0, 0.9, &hit));
  EXPECT_NEAR(hit.distance, 3.0, 1e-9);
  world.setDoorOpen("d1", true);
  EXPECT_FALSE(world.castRay({ 5.0, 3.0 }, -M_PI / 2, 20.0, 0.9, &hit));
  EXPECT_THROW(world.setDoorOpen("d9", true), std::out_of_range);
}

TEST(World, ClearanceIsDistanceToNearestSurface)
{
  const World world = fixtures::emptyRoom();
  EXPECT_NEAR(world.clearance({ 2.0, 3.0 }, 0.1), 2.0, 1e-9);
  EXPECT_NEAR(world.clearance({ 9.5, 3.0 }, 0.1), 0.5, 1e-9);
}

TEST(WorldYaml, ParsesAndRoundTrips)
{
  const char* text = R"yaml(
format_version: 1
name: tiny
surfaces:
  - {id: walls, points: [[0, 0], [4, 0], [4, 4], [0, 4]], closed: true}
  - {id: board, kind: whiteboard, points: [[1, 3.98], [3, 3.98]], smooth: true, intensity: 0.95}
  - {id: poster, kind: poster, points: [[3.98, 1], [3.98, 3]], bands: [[0.5, 1.0, 0.1]], windows: [[0.2, 0.4]]}
rooms:
  - {id: r, name: "Room R", polygon: [[0, 0], [4, 0], [4, 4], [0, 4]], doors: [d]}
doorways:
  - {id: d, a: [1.5, 0], b: [2.5, 0], room: r}
)yaml";
  const World world = parseWorld(text, "tiny.yaml");
  EXPECT_EQ(world.name, "tiny");
  ASSERT_EQ(world.surfaces().size(), 3u);
  EXPECT_TRUE(world.surfaces()[1].smooth);
  EXPECT_DOUBLE_EQ(world.surfaces()[2].intensityAt(0.7), 0.1);
  EXPECT_DOUBLE_EQ(world.surfaces()[2].intensityAt(1.2), 0.55);
  const std::string path = (std::filesystem::temp_directory_path() / "locale_world_roundtrip.yaml").string();
  saveWorld(world, path);
  const World again = loadWorld(path);
  std::filesystem::remove(path);
  ASSERT_EQ(again.surfaces().size(), 3u);
  EXPECT_EQ(again.locales().size(), world.locales().size());
  EXPECT_EQ(again.surfaces()[2].bands.size(), 1u);
  ASSERT_EQ(again.surfaces()[2].windows.size(), 1u);
  EXPECT_DOUBLE_EQ(again.surfaces()[2].windows[0].second, 0.4);
}

TEST(World, ALaserRayPassesAWindowOtherRaysDoNot)
{
  Surface glass = fixtures::wall("glass", { { 2, -1 }, { 2, 1 } });
  glass.windows = { { 0.5, 1.5 } };  // y from -0.5 to 0.5
  const World world("glass", { glass, fixtures::wall("far", { { 5, -1 }, { 5, 1 } }) }, {}, {});
  RayHit hit;
  ASSERT_TRUE(world.castRay({ 0, 0 }, 0.0, 10.0, 0.3, &hit));
  EXPECT_NEAR(hit.distance, 2.0, 1e-9) << "sonar and cameras see the glass";
  ASSERT_TRUE(world.castRay({ 0, 0 }, 0.0, 10.0, 0.3, &hit, -1, true));
  EXPECT_NEAR(hit.distance, 5.0, 1e-9) << "a laser passes it";
  ASSERT_TRUE(world.castRay({ 0, 0.8 }, 0.0, 10.0, 0.3, &hit, -1, true));
  EXPECT_NEAR(hit.distance, 2.0, 1e-9) << "beside the window the wall stops a laser too";
}

TEST(WorldYaml, ErrorsNameTheFileAndTheItem)
{
  auto message = [](const std::string& text) {
    try
    {
      parseWorld(text, "bad.yaml");
    }
    catch (const std::runtime_error& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("format_version: 2\n").find("format_version"), std::string::npos);
  EXPECT_NE(message("format_version: 1\nsurfaces: [{id: w, points: [[0, 0]]}]\n").find("'w'"), std::string::npos);
  EXPECT_NE(message("format_version: 1\nsurfaces: [{id: w, points: [[0, 0], [1, 0]], height: tall}]\n")
                .find("height"),
            std::string::npos);
  EXPECT_NE(message("format_version: 1\ndoorways: [{id: d, a: [0, 0], b: [1, 0], room: nowhere}]\n").find("nowhere"),
            std::string::npos);
  EXPECT_NE(message("format_version: [1").find("bad.yaml"), std::string::npos);
  EXPECT_NE(message("format_version: 1\nsurfaces: [{id: w, points: [[0, 0], [1, 0]], windows: [[0.5, 0.2]]}]\n")
                .find("window"),
            std::string::npos);
  EXPECT_NE(message("format_version: 1\nsurfaces: [{id: w, points: [[0, 0], [1, 0]], windows: [[a, 0.5]]}]\n")
                .find("surface 'w': a window must hold two numbers"),
            std::string::npos);
  EXPECT_NE(message("format_version: 1\nsurfaces: [{id: w, points: [[0, 0], [1, 0]], bands: [[0, 1, dark]]}]\n")
                .find("surface 'w': a band must hold three numbers"),
            std::string::npos);
  // Non-finite or absurd coordinates (fuzzed copies of the default world were accepted with them).
  for (const char* value : { ".inf", ".nan", "-1e308" })
    EXPECT_NE(message(std::string("format_version: 1\ndoorways: [{id: d, a: [") + value + ", 0], b: [1, 0]}]\n")
                  .find("a point must hold two numbers within +-1e6 m"),
              std::string::npos)
        << value;
  EXPECT_THROW(loadWorld("/nonexistent/world.yaml"), std::runtime_error);
}

namespace
{
// 8 m x 5 m at 5 cm per pixel: two rooms split by a wall at x = 5 m (the western one 4.85 m wide, the
// eastern 2.85 m) with a 1 m doorway, which the label image closes with a line of grey `door_grey`.
// Returns the images' paths.
std::pair<std::string, std::string> twoRoomImages(int door_grey, const std::string& name)
{
  const int w = 160, h = 100;
  cv::Mat plan(h, w, CV_8UC1, cv::Scalar(255)), labels(h, w, CV_8UC1, cv::Scalar(255));
  auto wall = [&](int c0, int r0, int c1, int r1) {
    cv::rectangle(plan, { c0, r0 }, { c1, r1 }, cv::Scalar(0), cv::FILLED);
    cv::rectangle(labels, { c0, r0 }, { c1, r1 }, cv::Scalar(0), cv::FILLED);
  };
  wall(0, 0, w - 1, 1);
  wall(0, h - 2, w - 1, h - 1);
  wall(0, 0, 1, h - 1);
  wall(w - 2, 0, w - 1, h - 1);
  wall(99, 0, 100, 39);
  wall(99, 60, 100, h - 1);
  cv::line(labels, { 99, 40 }, { 99, 59 }, cv::Scalar(door_grey));
  const auto dir = std::filesystem::temp_directory_path();
  const std::string plan_path = (dir / (name + "_plan.png")).string(), label_path = (dir / (name + "_label.png")).string();
  cv::imwrite(plan_path, plan);
  cv::imwrite(label_path, labels);
  return { plan_path, label_path };
}
}  // namespace

TEST(ImageWorld, GreyDoorLinesOpenRoomsNoDarkLineOpens)
{
  // office_a and office_b draw their doorway lines grey (128 to 192), not dark.
  const auto [plan_path, label_path] = twoRoomImages(160, "locale_world_grey_door");
  const World world = loadWorldFromImages(plan_path, label_path, ImageWorldOptions());
  ASSERT_EQ(world.rooms().size(), 2u);
  ASSERT_EQ(world.doorways().size(), 1u) << "the grey line is one doorway";
  EXPECT_EQ(world.rooms()[0].doors.size() + world.rooms()[1].doors.size(), 2u) << "both rooms list it";
  EXPECT_NEAR(world.doorways().front().width(), 1.0, 0.06);
  EXPECT_NEAR(world.doorways().front().centre().y, 2.5, 0.06);
  std::filesystem::remove(plan_path);
  std::filesystem::remove(label_path);
  // A line as light as the rooms is no line: neither room has a doorway, so neither is kept.
  const auto [plan2, label2] = twoRoomImages(255, "locale_world_no_door");
  const World none = loadWorldFromImages(plan2, label2, ImageWorldOptions());
  EXPECT_EQ(none.doorways().size(), 0u);
  std::filesystem::remove(plan2);
  std::filesystem::remove(label2);
}

namespace
{
/// The walls of `world` (made from `plan`, 0.05 m a pixel) whose free side, 0.15 m off their middle, lies
/// in `room`.
std::vector<const Surface*> wallsFacing(const World& world, const cv::Mat& plan, const Room& room)
{
  auto free_at = [&](const Vec2& p) {
    const int c = static_cast<int>(std::floor(p.x / 0.05)), r = static_cast<int>(std::floor(plan.rows - p.y / 0.05));
    return r >= 0 && c >= 0 && r < plan.rows && c < plan.cols && plan.at<uint8_t>(r, c) > 128;
  };
  std::vector<const Surface*> out;
  for (const Surface& s : world.surfaces())
  {
    const Vec2 a = s.points.front(), b = s.points.back(), mid = (a + b) * 0.5;
    const Vec2 along = (b - a) * (1.0 / (b - a).norm()), normal{ -along.y, along.x };
    for (double side : { 1.0, -1.0 })
      if (free_at(mid + normal * (0.02 * side)) && pointInPolygon(mid + normal * (0.15 * side), room.polygon))
        out.push_back(&s);
  }
  return out;
}

bool hasPoster(const Surface& s)
{
  return std::any_of(s.bands.begin(), s.bands.end(), [](const IntensityBand& b) { return b.to - b.from >= 0.39; });
}
}  // namespace

TEST(ImageWorld, WallsTexturedPerRoomWithDoorFrames)
{
  const auto [plan_path, label_path] = twoRoomImages(0, "locale_world_texture");
  const World world = loadWorldFromImages(plan_path, label_path, ImageWorldOptions());
  cv::Mat plan = cv::imread(plan_path, cv::IMREAD_GRAYSCALE);
  ASSERT_EQ(world.rooms().size(), 2u);
  std::vector<double> paints;
  for (const Room& room : world.rooms())
  {
    const std::vector<const Surface*> walls = wallsFacing(world, plan, room);
    ASSERT_GE(walls.size(), 4u) << room.id;
    // One paint a room, and something on its walls for the cameras.
    for (const Surface* s : walls)
      EXPECT_DOUBLE_EQ(s->intensity, walls.front()->intensity) << s->id;
    EXPECT_TRUE(std::any_of(walls.begin(), walls.end(), [](const Surface* s) { return hasPoster(*s); })) << room.id;
    paints.push_back(walls.front()->intensity);
    for (const Surface* s : walls)
      for (const IntensityBand& b : s->bands)
      {
        EXPECT_GE(b.from, 0.0);
        EXPECT_LE(b.to, (s->points.back() - s->points.front()).norm() + 1e-9);
        EXPECT_GE(std::abs(b.intensity - s->intensity), 0.2) << s->id << ": a band the cameras cannot see";
      }
  }
  EXPECT_GT(std::abs(paints[0] - paints[1]), 1e-3) << "each room its own paint";
  // A dark frame at each jamb: the wall ending there is dark over its last 0.12 m.
  const Doorway& d = world.doorways().front();
  for (const Vec2& jamb : { d.a, d.b })
  {
    int frames = 0;
    for (const Surface& s : world.surfaces())
      for (const Vec2& end : { s.points.front(), s.points.back() })
        if ((end - jamb).norm() <= 0.15)
        {
          const double along = (end - s.points.front()).norm() < 1e-9 ? 0.01 : (s.points.back() - s.points.front()).norm() - 0.01;
          EXPECT_DOUBLE_EQ(s.intensityAt(along), 0.12) << s.id;
          ++frames;
        }
    EXPECT_GE(frames, 2);
  }
  // The same seed, the same world; another seed, other walls; seed 0 the plain walls of before.
  const World again = loadWorldFromImages(plan_path, label_path, ImageWorldOptions());
  ImageWorldOptions other, plain;
  other.texture_seed = 2;
  plain.texture_seed = 0;
  const World reseeded = loadWorldFromImages(plan_path, label_path, other);
  const World untextured = loadWorldFromImages(plan_path, label_path, plain);
  ASSERT_EQ(again.surfaces().size(), world.surfaces().size());
  ASSERT_EQ(untextured.surfaces().size(), world.surfaces().size());
  int differ = 0;
  for (size_t k = 0; k < world.surfaces().size(); ++k)
  {
    EXPECT_EQ(again.surfaces()[k].intensity, world.surfaces()[k].intensity);
    EXPECT_EQ(again.surfaces()[k].bands.size(), world.surfaces()[k].bands.size());
    differ += reseeded.surfaces()[k].intensity != world.surfaces()[k].intensity;
    EXPECT_EQ(untextured.surfaces()[k].intensity, 0.55);
    EXPECT_TRUE(untextured.surfaces()[k].bands.empty());
  }
  EXPECT_GT(differ, 0);

  // A pillar put into the eastern room leaves the western room's walls as they were.
  const cv::Mat before_pillar = plan.clone();
  cv::rectangle(plan, { 130, 45 }, { 135, 50 }, cv::Scalar(0), cv::FILLED);
  cv::imwrite(plan_path, plan);
  const World pillar = loadWorldFromImages(plan_path, label_path, ImageWorldOptions());
  const Room& west = world.rooms()[0].polygon.front().x < 4.0 ? world.rooms()[0] : world.rooms()[1];
  const std::vector<const Surface*> before = wallsFacing(world, before_pillar, west);
  for (const Surface* s : before)
  {
    const auto same = std::find_if(pillar.surfaces().begin(), pillar.surfaces().end(), [&](const Surface& t) {
      return (t.points.front() - s->points.front()).norm() < 1e-9 && (t.points.back() - s->points.back()).norm() < 1e-9;
    });
    ASSERT_NE(same, pillar.surfaces().end()) << s->id;
    EXPECT_EQ(same->intensity, s->intensity);
    ASSERT_EQ(same->bands.size(), s->bands.size()) << s->id;
    for (size_t i = 0; i < s->bands.size(); ++i)
      EXPECT_EQ(same->bands[i].from, s->bands[i].from);
  }
  std::filesystem::remove(plan_path);
  std::filesystem::remove(label_path);
}

TEST(ImageWorld, WallsRoomsAndDoorwaysFromOccupancyAndLabelImages)
{
  // Two rooms split by a wall at x = 4 m, the 1 m doorway closed by a dark line of the ground truth.
  const auto [plan_path, label_path] = twoRoomImages(0, "locale_world");

  const World world = loadWorldFromImages(plan_path, label_path, ImageWorldOptions());
  EXPECT_GT(world.surfaces().size(), 8u);
  ASSERT_EQ(world.rooms().size(), 2u);
  // One doorway, one door locale: the robot passing it either way is at one place.
  ASSERT_EQ(world.doorways().size(), 1u);
  EXPECT_EQ(world.locales().size(), 3u);
  const Doorway& d = world.doorways().front();
  EXPECT_NEAR(d.width(), 1.0, 0.06);
  EXPECT_NEAR(d.centre().x, 4.975, 0.06);
  EXPECT_NEAR(d.centre().y, 2.5, 0.06);
  const Room& west = world.rooms()[0].polygon.front().x < 5.0 ? world.rooms()[0] : world.rooms()[1];
  const Room& east = &west == &world.rooms()[0] ? world.rooms()[1] : world.rooms()[0];
  EXPECT_EQ(d.room, east.id) << "it opens into the smaller room";
  EXPECT_EQ(west.doors, std::vector<std::string>{ d.id });
  EXPECT_EQ(east.doors, std::vector<std::string>{ d.id });
  // The door locale's y axis points east, into the smaller room; each room's frame into that room.
  EXPECT_NEAR(world.locale("door_" + d.id).frame.theta, -M_PI / 2, 1e-6);
  EXPECT_NEAR(world.locale("room_" + east.id).frame.theta, -M_PI / 2, 1e-6);
  EXPECT_NEAR(world.locale("room_" + west.id).frame.theta, M_PI / 2, 1e-6);
  // Image row 0 is the top: the world's y grows upwards. From (1, 1) the ray east meets the
  // dividing wall at x = 4.95 m; north, the top wall's inner face at y = 4.9 m.
  RayHit hit;
  ASSERT_TRUE(world.castRay({ 1.0, 1.0 }, 0.0, 20.0, 0.9, &hit));
  EXPECT_NEAR(hit.distance, 3.95, 1e-9);
  ASSERT_TRUE(world.castRay({ 1.0, 1.0 }, M_PI / 2, 20.0, 0.9, &hit));
  EXPECT_NEAR(hit.distance, 3.9, 1e-9);
  // And through the doorway nothing until the far wall.
  ASSERT_TRUE(world.castRay({ 1.0, 2.5 }, 0.0, 20.0, 0.9, &hit));
  EXPECT_NEAR(hit.distance, 6.9, 1e-9);
  std::filesystem::remove(plan_path);
  std::filesystem::remove(label_path);
  EXPECT_THROW(loadWorldFromImages("/nonexistent.png", "", ImageWorldOptions()), std::runtime_error);
  // Absurd numbers are refused before the image is read (a fuzzed --resolution inf wrote .inf walls).
  for (double resolution : { std::numeric_limits<double>::infinity(), 1e308, 1e-300, 0.0, -0.05,
                             std::numeric_limits<double>::quiet_NaN() })
  {
    ImageWorldOptions bad;
    bad.resolution = resolution;
    try
    {
      loadWorldFromImages("/nonexistent.png", "", bad);
      ADD_FAILURE() << "resolution " << resolution << " accepted";
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find("resolution must be within 0.001..10 m"), std::string::npos) << e.what();
    }
  }
  ImageWorldOptions bad_origin;
  bad_origin.origin_x = std::numeric_limits<double>::infinity();
  EXPECT_THROW(loadWorldFromImages("/nonexistent.png", "", bad_origin), std::invalid_argument);
}

TEST(DoorGraph, DoorsOfOneRegionJoinTheirNearestNotEveryDoor)
{
  // A corridor C (a room here, as in a floor plan) with doorways into A, B and D, and A opening into B.
  const std::vector<Room> rooms{
    { "c", "C", { { 0, 0 }, { 12, 0 }, { 12, 2 }, { 0, 2 } }, { "da", "db", "dd" } },
    { "a", "A", { { 0, 2 }, { 4, 2 }, { 4, 6 }, { 0, 6 } }, { "da", "dab" } },
    { "b", "B", { { 4, 2 }, { 8, 2 }, { 8, 6 }, { 4, 6 } }, { "db", "dab" } },
    { "d", "D", { { 8, 2 }, { 12, 2 }, { 12, 6 }, { 8, 6 } }, { "dd" } },
  };
  const std::vector<Doorway> doorways{ { "da", { 1, 2 }, { 2, 2 }, "a", true },
                                       { "db", { 5, 2 }, { 6, 2 }, "b", true },
                                       { "dd", { 9, 2 }, { 10, 2 }, "d", true },
                                       { "dab", { 4, 4 }, { 4, 5 }, "a", true } };
  const World world("rooms into rooms", { fixtures::box("outer", 0, 0, 12, 6) }, rooms, doorways);
  std::set<std::set<std::string>> got;
  for (const auto& [a, b] : neighbouringDoors(world))
    got.insert({ a, b });
  const std::set<std::set<std::string>> expected{
    { "door_da", "door_db" }, { "door_db", "door_dd" },  // along C; da-dd passes db
    { "door_da", "door_dab" }, { "door_db", "door_dab" }  // through A and through B
  };
  EXPECT_EQ(got, expected);
}

TEST(DoorGraph, TheDefaultFloorsCorridorJoinsDoorsToTheirNeighboursAndIsConnected)
{
  const World world = loadWorld("../../../maps/eb_floor3.world.yaml");
  const auto pairs = neighbouringDoors(world);
  std::map<std::string, std::set<std::string>> next;
  for (const auto& [a, b] : pairs)
  {
    next[a].insert(b);
    next[b].insert(a);
  }
  EXPECT_TRUE(next["door_d312"].count("door_d315")) << "facing each other at the west end";
  EXPECT_TRUE(next["door_d330"].count("door_d325")) << "facing each other";
  EXPECT_FALSE(next["door_d312"].count("door_d360")) << "the corridor's two ends";
  size_t doors = 0;
  for (const Locale& l : world.locales())
    if (l.type == LocaleType::kDoor)
    {
      ++doors;
      EXPECT_GE(next[l.id].size(), 1u) << l.id;
      EXPECT_LE(next[l.id].size(), 4u) << l.id;
    }
  std::set<std::string> reached{ "door_d312" };
  for (std::vector<std::string> open{ "door_d312" }; !open.empty();)
  {
    const std::string at = open.back();
    open.pop_back();
    for (const std::string& n : next[at])
      if (reached.insert(n).second)
        open.push_back(n);
  }
  EXPECT_EQ(reached.size(), doors) << "every door reachable along the corridor";
}
