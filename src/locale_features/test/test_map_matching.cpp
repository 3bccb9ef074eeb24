#include <gtest/gtest.h>

#include <cmath>

#include "locale_core/locale_map_io.h"
#include "locale_features/map_matching.h"

using namespace locale_features;

namespace
{
/// A w x h room outline (certainty 12) centred at (cx, cy), rotated by `deg` about the grid centre, and a
/// vision map with one edge post on its back wall at `post` (fraction of the width).
std::map<std::string, locale_core::HimmGrid> room(double w, double h, double cx, double cy, double deg,
                                                  double post = 0.3)
{
  locale_core::HimmGrid sonar, vision;
  const double a = deg * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
  auto put = [&](locale_core::HimmGrid& g, double u, double v, uint8_t value) {
    const double x = cx + u, y = cy + v;  // room-relative point, then rotated about the grid centre
    const double rx = 49.5 + c * (x - 49.5) - s * (y - 49.5), ry = 49.5 + s * (x - 49.5) + c * (y - 49.5);
    const locale_core::CellIndex cell{ static_cast<int>(std::lround(rx)), static_cast<int>(std::lround(ry)) };
    if (g.contains(cell))
      g.set(cell, value);
  };
  for (double t = -0.5; t <= 0.5; t += 0.005)
  {
    put(sonar, t * w, -h / 2, 12);
    put(sonar, t * w, h / 2, 12);
    put(sonar, -w / 2, t * h, 12);
    put(sonar, w / 2, t * h, 12);
  }
  for (double t = 0.0; t <= 1.0; t += 0.05)
    put(vision, (post - 0.5) * w, h / 2 - t, 6);
  return { { "sonar", sonar }, { "vision", vision } };
}
}  // namespace

TEST(MapMatching, FindsTheRotationAndShiftOfTheSameRoom)
{
  const MatchOptions options;
  const PreparedMaps a = prepareMaps(room(40, 25, 49.5, 49.5, 0.0), options);
  const PreparedMaps b = prepareMaps(room(40, 25, 53.5, 47.5, 10.0), options);  // moved and turned
  const MatchResult r = matchMaps(a, b, options);
  EXPECT_NEAR(r.rotation_deg, -10.0, 2.0) << "b turned back onto a";
  EXPECT_GT(r.similarity[0], 0.8);
  EXPECT_GT(r.similarity[1], 0.5) << "the vision post lines up once the sonar map does";
  const MatchResult self = matchMaps(a, a, options);
  EXPECT_NEAR(self.similarity[0], 1.0, 1e-6);
  EXPECT_EQ(self.rotation_deg, 0.0);
  EXPECT_EQ(self.shift_x, 0);
  EXPECT_EQ(self.shift_y, 0);
}

TEST(MapMatching, FrequencyDomainSearchAgreesWithMatchTemplate)
{
  MatchOptions options;
  options.sensors = { "sonar" };
  cv::RNG rng(7);
  auto noisy = [&](std::map<std::string, locale_core::HimmGrid> maps) {
    for (int k = 0; k < 300; ++k)  // stray echoes all over the map
      maps["sonar"].set({ rng.uniform(0, 100), rng.uniform(0, 100) }, static_cast<uint8_t>(rng.uniform(1, 16)));
    maps.erase("vision");
    return maps;
  };
  auto clean = [](std::map<std::string, locale_core::HimmGrid> maps) {
    maps.erase("vision");
    return maps;
  };
  // Noisy maps, and clean rooms off the grid's centre as a room locale's grid has them (18 m into the
  // room): a shift that leaves the template over the empty part has a window with next to nothing in it.
  const std::vector<PreparedMaps> sets{ prepareMaps(noisy(room(40, 25, 49.5, 49.5, 0.0)), options),
                                        prepareMaps(noisy(room(40, 25, 56.5, 44.5, 12.0)), options),
                                        prepareMaps(noisy(room(22, 30, 40.5, 60.5, -6.0)), options),
                                        prepareMaps(noisy(room(60, 60, 49.5, 49.5, 3.0)), options),
                                        prepareMaps(clean(room(30, 24, 49.5, 80.5, 0.0)), options),
                                        prepareMaps(clean(room(26, 20, 47.5, 84.5, 4.0)), options),
                                        prepareMaps(clean(room(16, 16, 80.5, 82.5, -8.0)), options) };
  for (const PreparedMaps& a : sets)
    for (const PreparedMaps& b : sets)
    {
      const MatchResult ours = matchMaps(a, b, options), reference = matchTemplateAlignment(a, b, options);
      EXPECT_NEAR(ours.similarity[0], reference.similarity[0], 1e-5);
      EXPECT_EQ(ours.rotation_deg, reference.rotation_deg);
      EXPECT_EQ(ours.shift_x, reference.shift_x);
      EXPECT_EQ(ours.shift_y, reference.shift_y);
    }
}

TEST(MapMatching, NearlyEmptyWindowsOfARealRoomMapDoNotWin)
{
  // Two room map sets of the NLB floor plan (test/data). In single precision the transforms' rounding
  // gave the window at shift (-20, 20), which holds next to nothing of room 2's map, a similarity of 1.
  MatchOptions options;
  auto load = [](const std::string& name) {
    return locale_core::loadLocaleMapSet(std::string(LOCALE_FEATURES_TEST_DATA) + "/" + name);
  };
  const PreparedMaps a = prepareMaps(load("room_room2_run04"), options), b = prepareMaps(load("room_room3_run01"), options);
  const MatchResult ours = matchMaps(a, b, options), reference = matchTemplateAlignment(a, b, options);
  EXPECT_NEAR(ours.similarity[0], reference.similarity[0], 1e-5);
  EXPECT_LT(ours.similarity[0], 0.8);
  EXPECT_EQ(ours.rotation_deg, reference.rotation_deg);
  EXPECT_EQ(ours.shift_x, reference.shift_x);
  EXPECT_EQ(ours.shift_y, reference.shift_y);
}

TEST(MapMatching, OtherRoomsAndOtherPostersAreFartherAway)
{
  const MatchOptions options;
  const std::vector<PreparedMaps> sets{ prepareMaps(room(40, 25, 49.5, 49.5, 0.0), options),
                                        prepareMaps(room(40, 25, 50.5, 49.5, 4.0), options),
                                        prepareMaps(room(40, 25, 49.5, 49.5, 0.0, 0.8), options),
                                        prepareMaps(room(22, 30, 49.5, 49.5, 0.0), options) };
  int reports = 0;
  const cv::Mat D = matchDistanceMatrix(sets, options, {}, [&](int, int) { ++reports; });
  EXPECT_GT(reports, 0);
  for (int i = 0; i < 4; ++i)
  {
    EXPECT_EQ(D.at<double>(i, i), 0.0);
    for (int j = 0; j < 4; ++j)
      EXPECT_EQ(D.at<double>(i, j), D.at<double>(j, i));
  }
  EXPECT_LT(D.at<double>(0, 1), D.at<double>(0, 2)) << "same room, same poster: nearest";
  EXPECT_LT(D.at<double>(0, 2), D.at<double>(0, 3)) << "a twin room with another poster beats another room";
}

TEST(MapMatching, ARoomSeenInPartMatchesOverWhatBothSensed)
{
  // The whole room: its walls and the free floor inside (certainty 1); the part: the left half of it only.
  std::map<std::string, locale_core::HimmGrid> whole = room(40, 25, 49.5, 49.5, 0.0), part;
  locale_core::HimmGrid& sonar = whole["sonar"];
  for (int y = 38; y <= 61; ++y)
    for (int x = 30; x <= 69; ++x)
      if (sonar.at(x, y) == 0)
        sonar.set({ x, y }, 1);
  part = whole;
  for (int y = 0; y < 100; ++y)
    for (int x = 50; x < 100; ++x)
      part["sonar"].set({ x, y }, 0);
  MatchOptions plain;
  plain.sensors = { "sonar" };
  plain.max_shift_cells = 10;  // 2 m: the room's halves, 4 m apart, cannot be shifted onto each other
  MatchOptions overlap = plain;
  overlap.sensed_overlap_only = true;
  overlap.overlap_weight = 0.0;
  const double seen_in_part = matchMaps(prepareMaps(whole, plain), prepareMaps(part, plain), plain).similarity[0];
  const MatchResult shared = matchMaps(prepareMaps(whole, overlap), prepareMaps(part, overlap), overlap);
  EXPECT_LT(seen_in_part, 0.85) << "the walls the part never saw count against it";
  EXPECT_GT(shared.similarity[0], 0.97);
  EXPECT_EQ(shared.rotation_deg, 0.0);
  EXPECT_EQ(shared.shift_x, 0);
  // The overlap weight lowers a match over half of the smaller map's sensed area, not one over all of it.
  overlap.overlap_weight = 1.0;
  const PreparedMaps whole_prepared = prepareMaps(whole, overlap);
  EXPECT_NEAR(matchMaps(whole_prepared, whole_prepared, overlap).similarity[0], 1.0, 1e-6);
  EXPECT_GT(matchMaps(whole_prepared, prepareMaps(part, overlap), overlap).similarity[0], 0.9)
      << "the part's own sensed area is all shared";
  // The room's two halves share too little at every shift of the search: no match.
  std::map<std::string, locale_core::HimmGrid> other_half = whole;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 50; ++x)
      other_half["sonar"].set({ x, y }, 0);
  overlap.min_overlap = 0.9;
  EXPECT_EQ(matchMaps(prepareMaps(part, overlap), prepareMaps(other_half, overlap), overlap).similarity[0], 0.0);
  overlap.min_overlap = 1.5;
  EXPECT_THROW(prepareMaps(whole, overlap), std::invalid_argument);
}

TEST(MapMatching, BadInputIsRefusedByName)
{
  MatchOptions options;
  std::map<std::string, locale_core::HimmGrid> no_sonar{ { "vision", locale_core::HimmGrid() } };
  EXPECT_THROW(prepareMaps(no_sonar, options), std::invalid_argument);
  options.align_sensor = "lidar";
  EXPECT_THROW(prepareMaps(room(40, 25, 49.5, 49.5, 0.0), options), std::invalid_argument);
  MatchOptions step;
  step.rotation_step_deg = 0.0;
  EXPECT_THROW(prepareMaps(room(40, 25, 49.5, 49.5, 0.0), step), std::invalid_argument);
  // An empty map set matches nothing: similarity 0, not NaN.
  const MatchOptions plain;
  const PreparedMaps empty = prepareMaps({ { "sonar", locale_core::HimmGrid() } }, plain);
  const MatchResult r = matchMaps(prepareMaps(room(40, 25, 49.5, 49.5, 0.0), plain), empty, plain);
  EXPECT_EQ(r.similarity[0], 0.0);
}
