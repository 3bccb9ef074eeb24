#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

#include "locale_core/locale_map_io.h"
#include "locale_core/occupancy_values.h"

namespace fs = std::filesystem;
using namespace locale_core;

namespace
{
class TempDir
{
public:
  TempDir()
  {
    path_ = fs::temp_directory_path() / ("locale_core_io_" + std::to_string(::getpid()) + "_" +
                                         std::to_string(counter_++));
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string str() const { return path_.string(); }
  fs::path path() const { return path_; }

private:
  static inline int counter_ = 0;
  fs::path path_;
};

HimmGrid randomGrid(unsigned seed, const GridGeometry& geometry = GridGeometry())
{
  HimmGrid grid(geometry);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> value(0, 15);
  std::vector<uint8_t> cells(grid.cells().size());
  for (auto& c : cells)
    c = static_cast<uint8_t>(value(rng));
  grid.assign(cells);
  return grid;
}

std::vector<SensorGrid> threeFrames()
{
  GridGeometry g;
  g.width = 37;  // not square, to catch a transposed image
  g.height = 23;
  g.origin_x = -1.5;
  g.origin_y = 2.25;
  return { SensorGrid{ "sonar", randomGrid(1, g) }, SensorGrid{ "infrared", randomGrid(2, g) },
           SensorGrid{ "bumper", randomGrid(3, g) } };
}
}  // namespace

TEST(LocaleMapIo, RoundTripIsBitIdentical)
{
  TempDir dir;
  const auto frames = threeFrames();
  const auto written = saveLocaleMaps(dir.str(), "eb312_run03", frames);
  EXPECT_EQ(written.size(), 3u * 2u + 2u);
  EXPECT_EQ(written.back(), (dir.path() / "eb312_run03.yaml").string()) << "manifest written last";
  const auto loaded = loadLocaleMaps(dir.str(), "eb312_run03");
  ASSERT_EQ(loaded.size(), 3u);
  for (size_t k = 0; k < 3; ++k)
  {
    EXPECT_EQ(loaded[k].sensor, frames[k].sensor);
    EXPECT_TRUE(loaded[k].grid == frames[k].grid) << "frame " << k;
  }
}

TEST(LocaleMapIo, MapServerFramesRoundTripAndUseRawOccupancy)
{
  TempDir dir;
  const auto frames = threeFrames();
  saveLocaleMaps(dir.str(), "room", frames);
  for (const auto& f : frames)
  {
    const HimmGrid loaded = loadMapServerFrame((dir.path() / ("room_" + f.sensor + ".yaml")).string());
    EXPECT_TRUE(loaded == f.grid) << f.sensor;
  }
  // Top-left pixel of the PGM is cell (0, height - 1) and holds its occupancy value (255 unknown).
  std::ifstream pgm(dir.path() / "room_sonar.pgm", std::ios::binary);
  std::string magic;
  int w, h, maxval;
  pgm >> magic >> w >> h >> maxval;
  pgm.get();
  const int first = pgm.get();
  const uint8_t cv = frames[0].grid.at(0, frames[0].grid.height() - 1);
  EXPECT_EQ(magic, "P5");
  EXPECT_EQ(first, cv == 0 ? 255 : occupancyFromCertainty(cv));
}

TEST(LocaleMapIo, NoTemporaryFilesRemainAndResaveReplaces)
{
  TempDir dir;
  auto frames = threeFrames();
  saveLocaleMaps(dir.str(), "door", frames);
  frames[0].grid.clear();
  saveLocaleMaps(dir.str(), "door", frames);
  for (const auto& entry : fs::directory_iterator(dir.path()))
    EXPECT_EQ(entry.path().filename().string().find(".partial-"), std::string::npos) << entry.path();
  EXPECT_EQ(loadLocaleMaps(dir.str(), "door")[0].grid.countSensed(), 0);
}

TEST(LocaleMapIo, CorruptOrMissingFilesNameTheFile)
{
  TempDir dir;
  saveLocaleMaps(dir.str(), "lab", threeFrames());
  {
    std::ofstream garbage(dir.path() / "lab.tiff", std::ios::binary | std::ios::trunc);
    garbage << "this is not a tiff";
  }
  try
  {
    loadLocaleMaps(dir.str(), "lab");
    FAIL() << "a corrupt image must not load";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("lab.tiff"), std::string::npos) << e.what();
  }
  try
  {
    loadLocaleMaps(dir.str(), "no_such_locale");
    FAIL() << "a missing manifest must not load";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("no_such_locale.yaml"), std::string::npos) << e.what();
  }
  {
    std::ofstream bad(dir.path() / "broken.yaml");
    bad << "format_version: [unclosed";
  }
  EXPECT_THROW(loadLocaleMaps(dir.str(), "broken"), std::runtime_error);
  // Found by fuzzing (make fuzz): a manifest that is a scalar or a list got yaml-cpp's message alone.
  for (const char* body : { "just a scalar", "[1, 2]" })
  {
    {
      std::ofstream bad(dir.path() / "scalar.yaml", std::ios::trunc);
      bad << body;
    }
    try
    {
      loadLocaleMaps(dir.str(), "scalar");
      FAIL() << "a manifest that is not a mapping must not load";
    }
    catch (const std::runtime_error& e)
    {
      EXPECT_NE(std::string(e.what()).find("scalar.yaml: expected a mapping with key 'format_version'"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(LocaleMapIo, RejectsBadNamesAndMixedGeometry)
{
  TempDir dir;
  EXPECT_THROW(saveLocaleMaps(dir.str(), "../escape", threeFrames()), std::invalid_argument);
  EXPECT_THROW(saveLocaleMaps(dir.str(), "", threeFrames()), std::invalid_argument);
  EXPECT_THROW(saveLocaleMaps(dir.str(), "ok", {}), std::invalid_argument);
  auto frames = threeFrames();
  frames.push_back(SensorGrid{ "odd", HimmGrid() });
  EXPECT_THROW(saveLocaleMaps(dir.str(), "ok", frames), std::invalid_argument);
}

TEST(LocaleMapIo, ReadsTheCommittedFixture)
{
  // A 3-frame map saved once by this code and committed: later versions must keep reading it.
  const auto grids = loadLocaleMaps(LOCALE_CORE_TEST_DATA, "fixture_room");
  ASSERT_EQ(grids.size(), 3u);
  EXPECT_EQ(grids[0].sensor, "sonar");
  EXPECT_EQ(grids[0].grid.at(55, 50), 3);
  EXPECT_EQ(grids[0].grid.at(54, 50), 1);
  EXPECT_EQ(grids[0].grid.countSensed(), 6);
}
