#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "corridor.h"
#include "locale_topology/belief_filter.h"

using namespace locale_topology;

namespace
{
std::vector<double> certainAt(const LocaleDatabase& db, const std::string& id)
{
  std::vector<double> b(db.locales().size(), 0.0);
  b[db.indexOf(id)] = 1.0;
  return b;
}
double sum(const std::vector<double>& v)
{
  return std::accumulate(v.begin(), v.end(), 0.0);
}
}  // namespace

TEST(BeliefFilter, MovingAlongTheCorridorFavoursTheLocalesAhead)
{
  const LocaleDatabase db = corridorDatabase();
  BeliefFilter f(db);
  f.setBelief(certainAt(db, "door_1"));
  f.predict(5.0, 0.0);  // 5 m east
  const auto& b = f.belief();
  const double ahead = b[db.indexOf("door_2")], here = b[db.indexOf("door_1")], behind = b[db.indexOf("door_0")];
  EXPECT_GT(ahead, here);
  EXPECT_GT(here, behind);
  EXPECT_GT(ahead, 3.0 * behind) << "ahead much more likely than behind";
  EXPECT_NEAR(sum(b), 1.0, 1e-12);
  for (double v : b)
    EXPECT_GT(v, 0.0) << "the uniform floor keeps every locale possible";
}

TEST(BeliefFilter, AdjacentLocalesShareMass)
{
  const LocaleDatabase db = corridorDatabase();
  MotionModel sharp;  // motion alone keeps the mass at the door
  sharp.sigma_m = 0.3;
  MotionModel none = sharp;
  none.adjacency_share = 0.0;
  BeliefFilter with(db, sharp), without(db, none);
  with.setBelief(certainAt(db, "door_2"));
  without.setBelief(certainAt(db, "door_2"));
  with.predict(0.0, 0.0);
  without.predict(0.0, 0.0);
  const int room = db.indexOf("room_2"), far_room = db.indexOf("room_0");
  EXPECT_GT(with.belief()[room], without.belief()[room]) << "the door's room gains from the door";
  EXPECT_GT(with.belief()[room], 5.0 * with.belief()[far_room]);
  EXPECT_GT(with.belief()[db.indexOf("door_3")], without.belief()[db.indexOf("door_3")]) << "so does the next door";
}

TEST(BeliefFilter, RecognitionsSharpenTheBeliefAndAKidnappedRobotRecovers)
{
  const LocaleDatabase db = corridorDatabase();
  BeliefFilter f(db);
  auto likelihood = [&](const std::string& id) {  // a confident but not perfect classifier
    std::vector<double> l(db.locales().size(), 0.02);
    l[db.indexOf(id)] = 0.9;
    return l;
  };
  f.update(likelihood("door_1"));
  const double first = f.belief()[db.indexOf("door_1")];
  f.predict(0.0, 0.0);
  f.update(likelihood("door_1"));
  EXPECT_GT(f.belief()[db.indexOf("door_1")], first) << "a second agreeing recognition sharpens";
  EXPECT_EQ(f.mostLikely(), db.indexOf("door_1"));

  // Kidnapped to door_3 while the filter expects door_1 (no motion seen): within two recognitions.
  int recognitions = 0;
  while (f.mostLikely() != db.indexOf("door_3") && recognitions < 5)
  {
    f.predict(0.0, 0.0);
    f.update(likelihood("door_3"));
    ++recognitions;
  }
  EXPECT_LE(recognitions, 2);

  // A belief that rules out everything the observation allows: the observation wins.
  MotionModel strict;
  strict.uniform_floor = 0.0;
  BeliefFilter g(db, strict);
  g.setBelief(certainAt(db, "door_0"));
  std::vector<double> only_room3(db.locales().size(), 0.0);
  only_room3[db.indexOf("room_3")] = 1.0;
  g.update(only_room3);
  EXPECT_EQ(g.mostLikely(), db.indexOf("room_3"));
}

// Recognised at the end of door 2's pattern, 1.6 m along the corridor towards door 3 and 1.2 m out from
// the doorway, the robot then enters room 2. Moved from door 2's own position, the mass would land
// 1.6 m towards room 1; moved from where the robot stood, it lands in room 2.
TEST(BeliefFilter, APredictionMovesTheMassFromWhereTheRecognitionPlacedTheRobot)
{
  const LocaleDatabase db = corridorDatabase();
  MotionModel model;
  model.room_depth_m = 2.0;
  BeliefFilter from_locales(db, model), from_robot(db, model);
  from_locales.setBelief(certainAt(db, "door_2"));
  from_robot.setBelief(certainAt(db, "door_2"));
  std::vector<std::pair<double, double>> robot;
  for (const Locale& l : db.locales())  // 1.6 m east of each locale's origin, 1.2 m out of its doorway
    robot.emplace_back(l.frame.x + 1.6, l.frame.y - 1.2);
  from_robot.setRobotPositions(robot);
  from_locales.predict(-1.6, 1.95);  // back west and 0.75 m into the room
  from_robot.predict(-1.6, 1.95);
  const auto room = [&db](const BeliefFilter& f, const std::string& id) { return f.belief()[db.indexOf(id)]; };
  EXPECT_GT(room(from_robot, "room_2"), room(from_locales, "room_2"));
  EXPECT_GT(room(from_robot, "room_2"), 10.0 * room(from_robot, "room_1"))
      << "the neighbouring room, 5 m away, stays unlikely";
  EXPECT_GT(room(from_locales, "room_1"), room(from_robot, "room_1"));
  // The positions serve one prediction: the next one moves the mass from the locales again.
  BeliefFilter again(db, model);
  again.setBelief(from_robot.belief());
  from_robot.predict(0.0, 0.0);
  again.predict(0.0, 0.0);
  for (size_t i = 0; i < db.locales().size(); ++i)
    EXPECT_NEAR(from_robot.belief()[i], again.belief()[i], 1e-12);
  EXPECT_THROW(from_robot.setRobotPositions({ { 0.0, 0.0 } }), std::invalid_argument);
  robot[0].first = std::nan("");
  EXPECT_THROW(from_robot.setRobotPositions(robot), std::invalid_argument);
}

TEST(BeliefFilter, BadInputIsRefused)
{
  const LocaleDatabase db = corridorDatabase();
  BeliefFilter f(db);
  EXPECT_THROW(f.update({ 1.0, 2.0 }), std::invalid_argument);
  EXPECT_THROW(f.update(std::vector<double>(8, 0.0)), std::invalid_argument);
  std::vector<double> nan(8, 1.0);
  nan[3] = std::nan("");
  EXPECT_THROW(f.update(nan), std::invalid_argument);
  EXPECT_THROW(f.predict(std::nan(""), 0.0), std::invalid_argument);
  MotionModel bad;
  bad.sigma_m = 0.0;
  EXPECT_THROW(BeliefFilter(db, bad), std::invalid_argument);
  const LocaleDatabase empty;
  EXPECT_THROW(BeliefFilter{ empty }, std::invalid_argument);
}

TEST(BeliefFilter, ASeedPositionFavoursTheLocalesNearIt)
{
  const LocaleDatabase db = corridorDatabase();
  BeliefFilter f(db);
  f.seedNear(10.2, 0.3, 0.5);  // by door_2; its room's position is 2 m north
  const auto& b = f.belief();
  EXPECT_EQ(std::max_element(b.begin(), b.end()) - b.begin(), db.indexOf("door_2"));
  EXPECT_GT(b[db.indexOf("door_2")], 0.99);
  f.seedNear(10.0, 1.0, 0.5);  // between the doorway and the room: both likely
  EXPECT_NEAR(f.belief()[db.indexOf("door_2")], f.belief()[db.indexOf("room_2")], 1e-9);
  EXPECT_NEAR(sum(b), 1.0, 1e-12);
  f.seedNear(10.0, 0.0, 10.0);  // a vague seed spreads over the neighbours
  EXPECT_GT(f.belief()[db.indexOf("door_1")], 0.1);
  f.seedNear(1e4, 1e4, 0.5);  // far from everything: the nearest still wins, nothing underflows to all 0
  EXPECT_NEAR(sum(f.belief()), 1.0, 1e-12);
  EXPECT_EQ(std::max_element(f.belief().begin(), f.belief().end()) - f.belief().begin(), db.indexOf("room_3"));
  EXPECT_THROW(f.seedNear(std::nan(""), 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(f.seedNear(0.0, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(f.seedNear(0.0, 0.0, INFINITY), std::invalid_argument);
}

TEST(BeliefFilter, ThePositionEstimateIsTheBeliefsMeanAndSpread)
{
  const LocaleDatabase db = corridorDatabase();
  BeliefFilter f(db);
  std::vector<double> b(db.locales().size(), 0.0);
  b[db.indexOf("door_2")] = 1.0;
  f.setBelief(b);
  auto e = f.positionEstimate(0.5);
  EXPECT_NEAR(e.x, f.positions()[db.indexOf("door_2")].first, 1e-12);
  EXPECT_NEAR(e.y, f.positions()[db.indexOf("door_2")].second, 1e-12);
  EXPECT_NEAR(e.cov_xx, 0.25, 1e-12);
  EXPECT_NEAR(e.cov_xy, 0.0, 1e-12);
  // Split between two locales: the mean halfway, the variance a quarter of their distance squared.
  b[db.indexOf("door_1")] = 1.0;
  f.setBelief(b);
  e = f.positionEstimate(0.0);
  const auto p1 = f.positions()[db.indexOf("door_1")], p2 = f.positions()[db.indexOf("door_2")];
  EXPECT_NEAR(e.x, (p1.first + p2.first) / 2, 1e-12);
  EXPECT_NEAR(e.cov_xx, (p1.first - p2.first) * (p1.first - p2.first) / 4, 1e-9);
  // The last recognition's robot positions take the locales' place.
  std::vector<std::pair<double, double>> robot = f.positions();
  robot[db.indexOf("door_1")] = { 100.0, 50.0 };
  robot[db.indexOf("door_2")] = { 100.0, 50.0 };
  f.setRobotPositions(robot);
  e = f.positionEstimate(0.0);
  EXPECT_NEAR(e.x, 100.0, 1e-12);
  EXPECT_NEAR(e.y, 50.0, 1e-12);
  EXPECT_NEAR(e.cov_yy, 0.0, 1e-12);
  EXPECT_THROW(f.positionEstimate(-1.0), std::invalid_argument);
  EXPECT_THROW(f.positionEstimate(NAN), std::invalid_argument);
}

TEST(BeliefFilter, NormalisedEntropyGoesFromSureToUniform)
{
  EXPECT_DOUBLE_EQ(normalisedEntropy({ 1.0, 0.0, 0.0, 0.0 }), 0.0);
  EXPECT_NEAR(normalisedEntropy({ 0.25, 0.25, 0.25, 0.25 }), 1.0, 1e-12);
  EXPECT_NEAR(normalisedEntropy({ 0.5, 0.5, 0.0, 0.0 }), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(normalisedEntropy({ 1.0 }), 1.0);
}

TEST(BeliefFilter, TheMotionModelCanBeTunedLive)
{
  const LocaleDatabase db = corridorDatabase();
  BeliefFilter f(db);
  f.setBelief(certainAt(db, "door_1"));
  MotionModel wide;
  wide.sigma_m = 20.0;
  wide.uniform_floor = 0.0;
  f.setMotionModel(wide);
  EXPECT_DOUBLE_EQ(f.motionModel().sigma_m, 20.0);
  EXPECT_DOUBLE_EQ(f.belief()[db.indexOf("door_1")], 1.0) << "the belief is kept";
  f.predict(0.0, 0.0);
  EXPECT_LT(f.belief()[db.indexOf("door_1")], 0.5) << "a wide model spreads a standing robot's belief";
  MotionModel bad = wide;
  bad.sigma_m = 0.0;
  EXPECT_THROW(f.setMotionModel(bad), std::invalid_argument);
  bad = wide;
  bad.room_depth_m += 1.0;
  EXPECT_THROW(f.setMotionModel(bad), std::invalid_argument);
  EXPECT_DOUBLE_EQ(f.motionModel().sigma_m, 20.0) << "a refused model changes nothing";
}
