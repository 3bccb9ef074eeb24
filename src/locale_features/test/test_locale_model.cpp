#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "locale_features/locale_model.h"

using namespace locale_features;

namespace
{
/// The outline (certainty 12) of a w x h room centred on the grid, only where x lies in [from, to] of
/// the width (fractions, 0 left, 1 right): what a visit that saw that part of it mapped.
MapSet roomPart(double w, double h, double from, double to)
{
  locale_core::HimmGrid sonar;
  auto put = [&](double u, double v) {
    const locale_core::CellIndex cell{ static_cast<int>(std::lround(49.5 + u)), static_cast<int>(std::lround(49.5 + v)) };
    if (sonar.contains(cell))
      sonar.set(cell, 12);
  };
  for (double t = from; t <= to + 1e-9; t += 0.005)
  {
    put((t - 0.5) * w, -h / 2);
    put((t - 0.5) * w, h / 2);
  }
  for (double t = -0.5; t <= 0.5; t += 0.005)
  {
    if (from <= 0.0)
      put(-w / 2, t * h);
    if (to >= 1.0)
      put(w / 2, t * h);
  }
  return { { "sonar", sonar } };
}
}  // namespace

TEST(LocaleModel, FusionIsTheMeanOfTheVisitsThatSensedACell)
{
  locale_core::HimmGrid a, b, c;
  a.set({ 1, 1 }, 15);
  b.set({ 1, 1 }, 2);   // seen free once, certain once: (15 + 2) / 2 rounds to 9
  a.set({ 2, 2 }, 12);  // only one visit saw it: kept
  c.set({ 3, 3 }, 1);
  const locale_core::HimmGrid f = fuseVisits({ &a, &b, &c });
  EXPECT_EQ(f.at(1, 1), 9);
  EXPECT_EQ(f.at(2, 2), 12);
  EXPECT_EQ(f.at(3, 3), 1);
  EXPECT_EQ(f.at(4, 4), 0);
  EXPECT_THROW(fuseVisits({}), std::invalid_argument);
  locale_core::GridGeometry small;
  small.width = 50;
  const locale_core::HimmGrid other(small);
  EXPECT_THROW(fuseVisits({ &a, &other }), std::invalid_argument);
}

TEST(LocaleModel, APartialVisitIsNearestTheModelOfItsLocale)
{
  // Locale 0: a 40 x 24 cell room, its visits each saw a different 60 % of it. Locale 1: a 30 x 30 room
  // seen whole. The query saw the middle of locale 0 only, as no training visit did.
  std::vector<MapSet> sets = { roomPart(40, 24, 0.0, 0.6), roomPart(40, 24, 0.4, 1.0), roomPart(30, 30, 0.0, 1.0),
                               roomPart(30, 30, 0.0, 1.0), roomPart(40, 24, 0.2, 0.8) };
  const std::vector<int> y = { 0, 0, 1, 1, 0 };
  MatchOptions options;
  options.sensors = { "sonar" };
  const LocaleModelClassifier classifier(sets, y, 2, options);
  const auto models = classifier.models({ 0, 1, 2, 3, 0 });
  ASSERT_EQ(models.size(), 2u);
  EXPECT_EQ(classifier.nearest(models, 4), 0);
  EXPECT_EQ(classifier.nearest(models, 2), 1);
  const std::vector<double> d = classifier.distances(models, 4);
  EXPECT_LT(d[0], d[1]);

  const auto only_one = classifier.models({ 2 });
  EXPECT_TRUE(std::isinf(classifier.distances(only_one, 4)[0])) << "a class without training patterns has no model";
  EXPECT_EQ(classifier.nearest(only_one, 4), 1);
  EXPECT_EQ(classifier.nearest(classifier.models({}), 4), -1);
  EXPECT_THROW(classifier.models({ 7 }), std::out_of_range);
  EXPECT_THROW(LocaleModelClassifier(sets, { 0, 1 }, 2, options), std::invalid_argument);
  EXPECT_THROW(LocaleModelClassifier(sets, { 0, 0, 1, 1, 2 }, 2, options), std::invalid_argument);
}

// A visit's maps turned round and shifted (a pass the other way, a frame off) are put back onto another
// visit's by the fit of a full-circle search, so the model fuses one room, not two drawn across each other.
TEST(LocaleModel, AVisitIsAlignedOntoAnotherBeforeFusion)
{
  // A room with a cupboard along its west end, so that a half turn does not fit it.
  MapSet a = roomPart(40, 24, 0.0, 1.0);
  for (int y = 42; y <= 57; ++y)
    for (int x = 33; x <= 36; ++x)
      a["sonar"].set({ x, y }, 12);
  MapSet b;
  {
    locale_core::HimmGrid turned;
    for (int y = 0; y < 100; ++y)
      for (int x = 0; x < 100; ++x)
      {
        const int u = 99 - x + 4, v = 99 - y - 3;  // turned 180 degrees about the centre, moved 4 and -3 cells
        if (u >= 0 && u < 100 && v >= 0 && v < 100 && a.at("sonar").at(x, y) > 0)
          turned.set({ u, v }, 12);
      }
    b["sonar"] = turned;
  }
  MatchOptions circle;
  circle.sensors = { "sonar" };
  circle.max_rotation_deg = 180.0;
  circle.rotation_step_deg = 3.0;
  const MatchResult fit = matchMaps(prepareMaps(a, circle, false), prepareMaps(b, circle), circle);
  EXPECT_NEAR(std::abs(fit.rotation_deg), 180.0, 3.0);
  const MapSet back = alignOnto(b, fit);
  int walls = 0, matched = 0, before = 0;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x)
      if (a.at("sonar").at(x, y) > 0)
      {
        ++walls;
        bool near = false, near_before = false;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
          {
            near = near || (back.at("sonar").contains({ x + dx, y + dy }) && back.at("sonar").at(x + dx, y + dy) > 0);
            near_before = near_before || (b.at("sonar").contains({ x + dx, y + dy }) && b.at("sonar").at(x + dx, y + dy) > 0);
          }
        matched += near;
        before += near_before;
      }
  EXPECT_GT(matched, 0.9 * walls) << "the walls lie on each other again";
  EXPECT_LT(before, 0.5 * walls) << "they did not before";

  // The classifier fuses a visit onto another it fits within the query search's turn: with the full
  // circle searched, the turned visit joins the other's model and a third visit is near that one model.
  // With the +-20 degrees of the lab, it is a model of its own (a doorway passed the other way).
  const std::vector<MapSet> sets = { a, b, roomPart(30, 30, 0.0, 1.0), roomPart(30, 30, 0.0, 1.0), a };
  MatchOptions options;
  options.sensors = { "sonar" };
  const auto by_direction = LocaleModelClassifier(sets, { 0, 0, 1, 1, 0 }, 2, options).models({ 0, 1, 2, 3 });
  EXPECT_EQ(by_direction[0].size(), 2u) << "a model per direction";
  EXPECT_EQ(by_direction[1].size(), 1u);
  options.max_rotation_deg = 180.0;
  options.rotation_step_deg = 3.0;
  const LocaleModelClassifier classifier(sets, { 0, 0, 1, 1, 0 }, 2, options);
  const auto models = classifier.models({ 0, 1, 2, 3 });
  ASSERT_EQ(models[0].size(), 1u) << "one model, the turned visit aligned onto the other";
  EXPECT_EQ(classifier.nearest(models, 4), 0);
  EXPECT_LT(classifier.distances(models, 4)[0], 0.2);
}
