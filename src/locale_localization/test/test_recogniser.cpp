#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <unistd.h>

#include "locale_core/locale_map_io.h"
#include "locale_localization/recogniser.h"

using namespace locale_localization;
namespace fs = std::filesystem;

namespace
{
/// A w x h rectangle of walls (certainty 12) with its lower-left corner at (x0, y0) cells, and one vision
/// edge post on its top wall at `post` cells from the left.
std::map<std::string, locale_core::HimmGrid> box(int x0, int y0, int w, int h, int post)
{
  locale_core::HimmGrid sonar, vision;
  for (int x = x0; x <= x0 + w; ++x)
  {
    sonar.set({ x, y0 }, 12);
    sonar.set({ x, y0 + h }, 12);
  }
  for (int y = y0; y <= y0 + h; ++y)
  {
    sonar.set({ x0, y }, 12);
    sonar.set({ x0 + w, y }, 12);
  }
  for (int y = y0 + h - 4; y <= y0 + h; ++y)
    vision.set({ x0 + post, y }, 6);
  return { { "sonar", sonar }, { "vision", vision } };
}

struct Fixture
{
  std::string dir = "/tmp/locale_recogniser_test_" + std::to_string(::getpid());
  locale_topology::LocaleDatabase db;

  Fixture()
  {
    fs::create_directories(dir);
    using locale_topology::Locale;
    using locale_topology::LocaleType;
    struct Spec
    {
      const char* id;
      LocaleType type;
      int w, h, post;
    };
    for (const Spec& s : { Spec{ "door_a", LocaleType::kDoor, 40, 25, 8 }, Spec{ "door_b", LocaleType::kDoor, 22, 30, 15 },
                           Spec{ "room_a", LocaleType::kRoom, 30, 30, 5 } })
    {
      Locale l;
      l.id = s.id;
      l.type = s.type;
      for (int run = 0; run < 3; ++run)  // three visits, each a little off
      {
        const std::string name = std::string(s.id) + "_run" + std::to_string(run);
        std::vector<locale_core::SensorGrid> grids;
        for (auto& [sensor, grid] : box(30 + run, 35 - run, s.w, s.h, s.post))
          grids.push_back({ sensor, grid });
        locale_core::saveLocaleMaps(dir, name, grids);
        l.patterns.push_back(name);
      }
      db.addLocale(l);
    }
  }
  ~Fixture() { fs::remove_all(dir); }
};
}  // namespace

TEST(LocaleRecogniser, RecognisesAKnownLocaleAndRejectsAnUnknownOne)
{
  const Fixture f;
  const LocaleRecogniser recogniser(f.db, f.dir);
  EXPECT_EQ(recogniser.patterns(), 9);
  EXPECT_GT(recogniser.defaultThreshold(), 0.0);

  const Recognition a = recogniser.recognise(box(33, 31, 40, 25, 8), "");  // a fourth visit of door_a
  EXPECT_EQ(a.nearest, f.db.indexOf("door_a"));
  EXPECT_FALSE(a.unknown);
  EXPECT_DOUBLE_EQ(a.likelihood[a.nearest], 1.0);
  EXPECT_LT(a.likelihood[f.db.indexOf("door_b")], 0.5);

  // Only doors compete with the hint "door"; the room gets the small other-type likelihood.
  const Recognition as_door = recogniser.recognise(box(33, 31, 40, 25, 8), "door");
  EXPECT_EQ(as_door.nearest, f.db.indexOf("door_a"));
  EXPECT_LT(as_door.likelihood[f.db.indexOf("room_a")], 0.01);
  // With the hint "room", only the room competes, and door_a's map is far from it: unknown.
  const Recognition as_room = recogniser.recognise(box(33, 31, 40, 25, 8), "room");
  EXPECT_EQ(as_room.nearest, f.db.indexOf("room_a"));
  EXPECT_TRUE(as_room.unknown);
  // Unknown, but the hint still says what was mapped: the doors stay unlikely.
  EXPECT_DOUBLE_EQ(as_room.likelihood[f.db.indexOf("room_a")], 1.0);
  EXPECT_LT(as_room.likelihood[f.db.indexOf("door_a")], 0.01);

  // A shape never seen: unknown, its likelihood tempered (unknown_evidence 0.5): half the evidence a map
  // within the rejection distance would give, the nearest still first.
  const Recognition unknown = recogniser.recognise(box(20, 45, 60, 12, 50), "");
  EXPECT_TRUE(unknown.unknown);
  const double nearest = unknown.distance[unknown.nearest];
  for (size_t c = 0; c < unknown.likelihood.size(); ++c)
    EXPECT_NEAR(unknown.likelihood[c], std::exp(-0.5 * (unknown.distance[c] - nearest) / 0.05), 1e-12) << c;
  EXPECT_LT(*std::min_element(unknown.likelihood.begin(), unknown.likelihood.end()), 1.0);
  // unknown_evidence 0: no information at all.
  RecogniserOptions told_nothing;
  told_nothing.unknown_evidence = 0.0;
  for (double l : LocaleRecogniser(f.db, f.dir, told_nothing).recognise(box(20, 45, 60, 12, 50), "").likelihood)
    EXPECT_DOUBLE_EQ(l, 1.0);
  for (double bad : { -0.1, 1.5, std::nan("") })
  {
    RecogniserOptions out_of_range;
    out_of_range.unknown_evidence = bad;
    EXPECT_THROW(LocaleRecogniser(f.db, f.dir, out_of_range), std::invalid_argument) << bad;
  }

  EXPECT_THROW(recogniser.recognise(box(33, 31, 40, 25, 8), "hall"), std::invalid_argument);
}

// Each type by its own matching: rooms over what both maps sensed (a room seen in part), doors over the
// whole grid.
TEST(LocaleRecogniser, MatchesRoomsSeenInPartOverWhatBothSensed)
{
  const Fixture f;
  auto half = box(31, 34, 30, 30, 5);  // a fourth visit of room_a that saw only its left half
  for (auto& [sensor, grid] : half)
    for (int y = 0; y < grid.height(); ++y)
      for (int x = 46; x < grid.width(); ++x)
        grid.set({ x, y }, 0);
  RecogniserOptions whole, rooms_over_overlap;
  whole.room_match.sensed_overlap_only = false;
  whole.door_match.sensed_overlap_only = false;
  rooms_over_overlap = whole;
  rooms_over_overlap.room_match.sensed_overlap_only = true;
  const LocaleRecogniser over_whole(f.db, f.dir, whole);
  const LocaleRecogniser by_overlap(f.db, f.dir, rooms_over_overlap);
  const int room = f.db.indexOf("room_a");
  const Recognition seen_in_part = by_overlap.recognise(half, "room");
  EXPECT_LT(seen_in_part.distance[room], over_whole.recognise(half, "room").distance[room] - 0.1);
  EXPECT_EQ(seen_in_part.nearest, room);
  // Doors are unchanged by the rooms' option.
  EXPECT_DOUBLE_EQ(by_overlap.recognise(box(33, 31, 40, 25, 8), "door").distance[f.db.indexOf("door_a")],
                   over_whole.recognise(box(33, 31, 40, 25, 8), "door").distance[f.db.indexOf("door_a")]);

  RecogniserOptions mismatched;
  mismatched.room_match.sensors = { "sonar" };
  EXPECT_THROW(LocaleRecogniser(f.db, f.dir, mismatched), std::invalid_argument);
}

TEST(LocaleRecogniser, AMissingPatternIsNamed)
{
  Fixture f;
  f.db.retrainLocale("door_b", { "door_b_run0", "no_such_run" }, 0.0);
  try
  {
    LocaleRecogniser recogniser(f.db, f.dir);
    FAIL();
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("door_b"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("no_such_run"), std::string::npos);
  }
}

// The localizer carries the robot's place in a live grid over to each locale's frame through where that
// locale's training grids lie (a room's 8 m into the room).
TEST(LocaleRecogniser, KnowsWhereEachLocalesTrainingGridsLie)
{
  Fixture f;
  locale_core::GridGeometry room_grid;
  room_grid.origin_y = -2.0;
  std::vector<locale_core::SensorGrid> grids;
  for (const auto& [sensor, grid] : box(30, 35, 30, 30, 5))
  {
    locale_core::HimmGrid shifted(room_grid);
    for (int y = 0; y < grid.height(); ++y)
      for (int x = 0; x < grid.width(); ++x)
        if (grid.at(x, y) > 0)
          shifted.set({ x, y }, grid.at(x, y));
    grids.push_back({ sensor, shifted });
  }
  locale_core::saveLocaleMaps(f.dir, "room_c_run0", grids);
  locale_topology::Locale room_c, door_c;
  room_c.id = "room_c";
  room_c.type = locale_topology::LocaleType::kRoom;
  room_c.patterns = { "room_c_run0" };
  door_c.id = "door_c";
  f.db.addLocale(room_c);
  f.db.addLocale(door_c);
  const LocaleRecogniser recogniser(f.db, f.dir);
  double x = 0.0, y = 0.0;
  ASSERT_TRUE(recogniser.patternOrigin(f.db.indexOf("door_a"), &x, &y));
  EXPECT_DOUBLE_EQ(x, -10.0);
  EXPECT_DOUBLE_EQ(y, -10.0);
  ASSERT_TRUE(recogniser.patternOrigin(f.db.indexOf("room_c"), &x, &y));
  EXPECT_DOUBLE_EQ(x, -10.0);
  EXPECT_DOUBLE_EQ(y, -2.0);
  EXPECT_FALSE(recogniser.patternOrigin(f.db.indexOf("door_c"), &x, &y)) << "no patterns, no grid";
}

TEST(LocaleRecogniser, TheDecisionCanBeTunedWithoutReloading)
{
  const Fixture f;
  LocaleRecogniser recogniser(f.db, f.dir);
  const double at_95 = recogniser.defaultThreshold();
  const auto query = box(33, 31, 40, 25, 8);
  const double door_b_at_05 = recogniser.recognise(query, "").likelihood[f.db.indexOf("door_b")];
  recogniser.setDecision(0.5, 0.0, 0.0);
  EXPECT_LE(recogniser.defaultThreshold(), at_95) << "the smallest same-locale distance";
  EXPECT_DOUBLE_EQ(recogniser.options().temperature, 0.5);
  EXPECT_GT(recogniser.recognise(query, "").likelihood[f.db.indexOf("door_b")], door_b_at_05)
      << "a warmer likelihood is flatter";
  recogniser.setDecision(0.05, 0.95, 0.0);
  EXPECT_DOUBLE_EQ(recogniser.defaultThreshold(), at_95);
  EXPECT_THROW(recogniser.setDecision(0.0, 0.5, 0.0), std::invalid_argument);
  EXPECT_THROW(recogniser.setDecision(0.05, 1.5, 0.0), std::invalid_argument);
  EXPECT_THROW(recogniser.setDecision(0.05, 0.95, -0.1), std::invalid_argument);
  EXPECT_THROW(recogniser.setDecision(0.05, 0.95, std::nan("")), std::invalid_argument);
  EXPECT_DOUBLE_EQ(recogniser.defaultThreshold(), at_95) << "a refused change changes nothing";
}

TEST(LocaleRecogniser, NoMapWithinTheRejectionFloorIsRejected)
{
  const Fixture f;
  LocaleRecogniser recogniser(f.db, f.dir);
  const auto never_seen = box(20, 45, 60, 12, 50);
  const Recognition learned = recogniser.recognise(never_seen, "");
  ASSERT_TRUE(learned.unknown);
  const double nearest = learned.distance[learned.nearest];
  recogniser.setDecision(0.05, 0.95, nearest + 0.01);
  const Recognition floored = recogniser.recognise(never_seen, "");
  EXPECT_FALSE(floored.unknown) << "within the floor";
  EXPECT_DOUBLE_EQ(floored.threshold, nearest + 0.01);
  EXPECT_EQ(floored.nearest, learned.nearest);
  recogniser.setDecision(0.05, 0.95, 0.0);
  EXPECT_TRUE(recogniser.recognise(never_seen, "").unknown) << "the learned rule alone again";
  RecogniserOptions bad;
  bad.min_rejection_distance = -1.0;
  EXPECT_THROW(LocaleRecogniser(f.db, f.dir, bad), std::invalid_argument);
}

TEST(CandidateIndex, NearestRowsFirstAllWhenFewerAndBadQueriesNamed)
{
  Eigen::MatrixXd d(4, 2);
  d << 0, 0, 10, 0, 0, 10, 10, 10;
  const CandidateIndex index(d);
  EXPECT_EQ(index.size(), 4);
  const std::vector<int> two = index.nearest(Eigen::Vector2d(9, 1), 2);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0], 1) << "(10, 0) is nearest to (9, 1)";
  EXPECT_EQ(index.nearest(Eigen::Vector2d(1, 1), 10).size(), 4u);
  EXPECT_THROW(index.nearest(Eigen::Vector3d(1, 1, 1), 1), std::invalid_argument);
  EXPECT_THROW(index.nearest(Eigen::Vector2d(NAN, 1), 1), std::invalid_argument);
  EXPECT_THROW(index.nearest(Eigen::Vector2d(1, 1), 0), std::invalid_argument);
  EXPECT_THROW(CandidateIndex(Eigen::MatrixXd(0, 2)), std::invalid_argument);
}

TEST(CandidateIndex, TheDescriptorDoesNotChangeWhenTheMapShiftsAndCoarseMapsKeepWalls)
{
  const Eigen::VectorXd here = globalDescriptor(box(30, 35, 40, 25, 8), { "sonar", "vision" });
  const Eigen::VectorXd moved = globalDescriptor(box(12, 50, 40, 25, 8), { "sonar", "vision" });
  const Eigen::VectorXd other = globalDescriptor(box(30, 35, 22, 30, 15), { "sonar", "vision" });
  ASSERT_EQ(here.size(), moved.size());
  EXPECT_LT((here - moved).norm(), 1e-9) << "a shift within the grid changes no magnitude";
  EXPECT_GT((here - other).norm(), 1.0);
  EXPECT_EQ(globalDescriptor({}, { "sonar" }).size(), here.size() / 2) << "a missing map: zeros of the same size";

  const auto coarse = coarseMaps(box(30, 35, 40, 25, 8), 4);
  const locale_core::HimmGrid& sonar = coarse.at("sonar");
  EXPECT_EQ(sonar.width(), 25);
  EXPECT_DOUBLE_EQ(sonar.geometry().resolution, 0.8);
  EXPECT_EQ(sonar.at(30 / 4, 40 / 4), 12) << "the west wall's cells are the greatest of their blocks";
  EXPECT_EQ(sonar.at(12, 12), 0) << "inside the box nothing was sensed";
  EXPECT_THROW(coarseMaps(box(30, 35, 40, 25, 8), 3), std::invalid_argument);
}

TEST(LocaleRecogniser, TheCandidateStageFindsWhatExhaustiveMatchingFinds)
{
  const Fixture f;
  const LocaleRecogniser exhaustive(f.db, f.dir);
  RecogniserOptions all_candidates;
  all_candidates.candidates = 9;  // every pattern: the same alignments
  all_candidates.coarse_candidates = 9;
  const LocaleRecogniser same(f.db, f.dir, all_candidates);
  RecogniserOptions few;
  few.candidates = 1;
  few.coarse_candidates = 3;
  const LocaleRecogniser staged(f.db, f.dir, few);
  for (const auto& query : { box(33, 31, 40, 25, 8), box(31, 36, 22, 30, 15), box(29, 34, 30, 30, 5) })
  {
    const Recognition e = exhaustive.recognise(query, ""), s = same.recognise(query, ""), k = staged.recognise(query, "");
    EXPECT_EQ(s.nearest, e.nearest);
    for (size_t c = 0; c < e.distance.size(); ++c)
      EXPECT_NEAR(s.distance[c], e.distance[c], 1e-12);
    EXPECT_EQ(k.nearest, e.nearest) << "the nearest pattern is among the candidates";
    EXPECT_NEAR(k.distance[k.nearest], e.distance[e.nearest], 1e-12);
    for (size_t c = 0; c < e.distance.size(); ++c)  // the others lie as far as the farthest candidate, not inf
      EXPECT_TRUE(std::isfinite(k.distance[c]));
  }
  RecogniserOptions bad;
  bad.candidates = 5;
  bad.coarse_candidates = 2;
  EXPECT_THROW(LocaleRecogniser(f.db, f.dir, bad), std::invalid_argument);
}
