#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "locale_core/occupancy_values.h"

using namespace locale_core;

TEST(OccupancyValues, DocumentedEndPoints)
{
  EXPECT_EQ(occupancyFromCertainty(0), -1);
  EXPECT_EQ(occupancyFromCertainty(1), 0);
  EXPECT_EQ(occupancyFromCertainty(2), 7);
  EXPECT_EQ(occupancyFromCertainty(8), 50);
  EXPECT_EQ(occupancyFromCertainty(15), 100);
}

TEST(OccupancyValues, ExactInverseOnEveryCertainty)
{
  std::set<int> seen;
  for (int cv = 0; cv <= 15; ++cv)
  {
    const int occ = occupancyFromCertainty(static_cast<uint8_t>(cv));
    EXPECT_TRUE(seen.insert(occ).second) << "two certainty values map to " << occ;
    EXPECT_EQ(certaintyFromOccupancy(occ), cv);
  }
}

TEST(OccupancyValues, ForeignValuesRoundToNearest)
{
  EXPECT_EQ(certaintyFromOccupancy(3), 1);   // 3 * 14 / 100 = 0.42 -> 0 -> CV 1
  EXPECT_EQ(certaintyFromOccupancy(4), 2);   // 0.56 -> 1 -> CV 2
  EXPECT_EQ(certaintyFromOccupancy(99), 15);
  EXPECT_THROW(certaintyFromOccupancy(101), std::invalid_argument);
  EXPECT_THROW(certaintyFromOccupancy(-2), std::invalid_argument);
  EXPECT_THROW(occupancyFromCertainty(16), std::invalid_argument);
}
