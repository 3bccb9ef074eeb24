// Benchmark, not a test: the 24 features of a three-map locale (three 100 x 100 grids), ours against
// OpenCV's cv::moments plus cv::HuMoments on the same maps, in one run (microseconds per vector); and the
// lab's aligned map matching of two such map sets, ours against the search by cv::matchTemplate.
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cstdio>
#include <random>
#include <string>

#include "locale_core/bench_report.h"
#include "locale_core/command_line.h"
#include "locale_features/features.h"
#include "locale_features/map_matching.h"

namespace
{
const char* kUsage =
    "usage: features_bench\n"
    "  the 24 features of a three-map locale, ours against cv::moments + cv::HuMoments, and the\n"
    "  aligned map matching of two map sets, ours against cv::matchTemplate; one JSON bench line each\n";
}  // namespace

int main(int argc, char** argv)
{
  if (locale_core::answeredHelp(argc, argv, kUsage))
    return 0;
  if (argc > 1)
  {
    std::fputs(kUsage, stderr);
    return 2;
  }
  // Map-like grids: about a third of the cells sensed, free cells light, walls heavy.
  std::mt19937 rng(24);
  std::uniform_int_distribution<int> coin(0, 99), cv(1, 15);
  std::map<std::string, locale_core::HimmGrid> maps;
  for (const char* sensor : { "sonar", "vision", "infrared" })
  {
    locale_core::HimmGrid g;
    for (int y = 20; y < 80; ++y)
      for (int x = 15; x < 85; ++x)
        if (coin(rng) < 45)
          g.set(locale_core::CellIndex{ x, y }, static_cast<uint8_t>(cv(rng)));
    maps.emplace(sensor, g);
  }
  const locale_features::FeatureOptions options;
  const int repeat = 20000;
  double checksum = 0.0;
  auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < repeat; ++r)
    checksum += locale_features::computeFeatureValues(maps, options, nullptr)[1];
  const double ours = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / repeat * 1e6;

  std::vector<cv::Mat> images;
  for (const auto& [name, g] : maps)
    images.emplace_back(g.height(), g.width(), CV_8UC1, const_cast<uint8_t*>(g.cells().data()));
  double cv_checksum = 0.0;
  t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < repeat; ++r)
    for (const cv::Mat& image : images)
    {
      const cv::Moments m = cv::moments(image, false);
      double hu[7];
      cv::HuMoments(m, hu);
      cv_checksum += m.m00 + hu[0];
    }
  const double peer = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / repeat * 1e6;
  std::fprintf(stderr, "features_bench: checksums %.6g / %.6g\n", checksum, cv_checksum);
  locale_core::printBenchLine("locale_features_24", ours, peer, "us per feature vector",
                              "OpenCV cv::moments + cv::HuMoments on the same three maps", false);

  // Two map sets of the lab's search (sonar aligns, +-20 degrees, shifts of +-20 cells); the second a
  // copy of the first with cells moved, so the best alignment is not at the first angle tried.
  locale_features::MatchOptions match;
  match.sensors = { "sonar" };
  match.max_shift_cells = 20;
  auto moved = maps;
  for (int y = 0; y + 3 < 100; ++y)
    for (int x = 0; x + 2 < 100; ++x)
      moved["sonar"].set(locale_core::CellIndex{ x, y }, maps["sonar"].at(locale_core::CellIndex{ x + 2, y + 3 }));
  const locale_features::PreparedMaps a = locale_features::prepareMaps(maps, match),
                                      b = locale_features::prepareMaps(moved, match);
  const int pairs = 200;
  double similarity = 0.0, cv_similarity = 0.0;
  t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < pairs; ++r)
    similarity += locale_features::matchMaps(a, b, match).similarity[0];
  const double ours_match = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / pairs * 1e3;
  t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < pairs; ++r)
    cv_similarity += locale_features::matchTemplateAlignment(a, b, match).similarity[0];
  const double peer_match = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / pairs * 1e3;
  std::fprintf(stderr, "features_bench: similarities %.6f / %.6f\n", similarity / pairs, cv_similarity / pairs);
  locale_core::printBenchLine("map_matching_pair", ours_match, peer_match, "ms per pair of map sets",
                              "the same search by cv::matchTemplate (TM_CCORR_NORMED) at every angle", false);
  return 0;
}
