#include <gtest/gtest.h>

#include <stdexcept>

#include "locale_core/himm_grid.h"

using locale_core::CellIndex;
using locale_core::GridGeometry;
using locale_core::HimmGrid;

TEST(HimmGrid, DefaultIsThesisGeometryAndNeverSensed)
{
  HimmGrid grid;
  EXPECT_EQ(grid.width(), 100);
  EXPECT_EQ(grid.height(), 100);
  EXPECT_DOUBLE_EQ(grid.geometry().resolution, 0.2);
  EXPECT_EQ(grid.countSensed(), 0);
  EXPECT_EQ(grid.at(0, 0), 0);
  EXPECT_EQ(grid.at(99, 99), 0);
}

TEST(HimmGrid, CellOfUsesOriginAndResolution)
{
  HimmGrid grid;  // origin (-10, -10), 0.2 m
  EXPECT_EQ(grid.cellOf(0.1, 0.1), (CellIndex{ 50, 50 }));
  EXPECT_EQ(grid.cellOf(-10.0, -10.0), (CellIndex{ 0, 0 }));
  EXPECT_EQ(grid.cellOf(-10.05, 9.95), (CellIndex{ -1, 99 }));
  double x, y;
  grid.cellCentre(CellIndex{ 50, 50 }, &x, &y);
  EXPECT_NEAR(x, 0.1, 1e-12);
  EXPECT_NEAR(y, 0.1, 1e-12);
}

TEST(HimmGrid, AddClampsBothEnds)
{
  HimmGrid grid;
  const CellIndex c{ 3, 4 };
  EXPECT_TRUE(grid.add(c, -1));
  EXPECT_EQ(grid.at(c), 1) << "a decrement of a never-sensed cell makes it sensed at the floor 1";
  EXPECT_TRUE(grid.add(c, -5));
  EXPECT_EQ(grid.at(c), 1);
  for (int i = 0; i < 10; ++i)
    grid.add(c, 3);
  EXPECT_EQ(grid.at(c), 15);
  EXPECT_FALSE(grid.add(CellIndex{ 100, 0 }, 3));
  EXPECT_FALSE(grid.add(CellIndex{ -1, 0 }, 3));
  EXPECT_EQ(grid.countSensed(), 1);
}

TEST(HimmGrid, GrowthRateOperatorWeighsNeighboursByHalf)
{
  HimmGrid grid;
  grid.set(CellIndex{ 10, 10 }, 3);
  grid.set(CellIndex{ 11, 10 }, 10);
  grid.set(CellIndex{ 9, 11 }, 5);
  grid.set(CellIndex{ 10, 9 }, 2);
  grid.applyGrowthRateOperator(CellIndex{ 10, 10 });
  // 3 + floor((10 + 5 + 2) / 2) = 3 + 8 = 11
  EXPECT_EQ(grid.at(10, 10), 11);
  grid.applyGrowthRateOperator(CellIndex{ 10, 10 });
  EXPECT_EQ(grid.at(10, 10), 15) << "clamped at 15";
  // At the border, neighbours outside count as 0: 4 + floor(6 / 2) = 7
  grid.set(CellIndex{ 0, 0 }, 4);
  grid.set(CellIndex{ 1, 1 }, 6);
  grid.applyGrowthRateOperator(CellIndex{ 0, 0 });
  EXPECT_EQ(grid.at(0, 0), 7);
}

TEST(HimmGrid, RejectsBadGeometryAndValues)
{
  GridGeometry g;
  g.resolution = 0.0;
  EXPECT_THROW(HimmGrid{ g }, std::invalid_argument);
  g = GridGeometry();
  g.width = -3;
  EXPECT_THROW(HimmGrid{ g }, std::invalid_argument);
  HimmGrid grid;
  EXPECT_THROW(grid.set(CellIndex{ 0, 0 }, 16), std::out_of_range);
  EXPECT_THROW(grid.assign(std::vector<uint8_t>(10, 1)), std::invalid_argument);
}

TEST(HimmGrid, ClearForgetsEverything)
{
  HimmGrid grid;
  grid.add(CellIndex{ 1, 1 }, 3);
  grid.clear();
  EXPECT_EQ(grid.countSensed(), 0);
}
