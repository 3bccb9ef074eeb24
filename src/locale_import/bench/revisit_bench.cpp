// Benchmark, not a test: recognition of revisited places on a real robot's log (a CARMEN log with
// SLAM-corrected poses and the pose graph's loop-closure edges, such as ../shared/data/logs/mit-cscail.log).
// The drive is cut into windows of a few metres of path; each window's laser HIMM map (in the frame of its
// centre scan) is matched against the maps of all windows far enough back; the best match is right when
// it shows the same place (locale_import::RevisitTruth: one window's path passes within 1.5 m of the
// other's centre, or a loop edge joins their scans). Ours: the alignment searched over the full circle (a
// place passed the other way round) and 8 m each way, judged over the history of the last 10 pairs of
// consecutive windows, of which at least 2 must agree on one fit of one pass onto the other
// (locale_import::consistentRunScore), and whose fit puts the two windows at one place by the
// truth's own rule (fitClaimsSamePlace: the fit, not the poses); the peer: the lab's aligned_1nn search (+-20 degrees,
// 4 m) of one window, on the same maps. The poses place each window's scans in its own map, give the
// motion between a pass's consecutive windows (odometry's few metres) and the ground truth: no matcher
// sees where a window is.
// Prints recall at 99 % and 100 % precision and the time per query.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "locale_core/atomic_file.h"
#include "locale_core/bench_report.h"
#include "locale_core/command_line.h"
#include "locale_core/locale_map_io.h"
#include "locale_core/parallel.h"
#include "locale_features/map_matching.h"
#include "locale_import/carmen_log.h"
#include "locale_import/revisits.h"
#include "locale_import/scan_keypoints.h"
#include "locale_import/scan_replay.h"

namespace
{
using locale_core::optionNumber;

const char* kUsage =
    "usage: revisit_bench LOG [--plot PR.png] [--maps DIR] [--answers CSV] [--window M] [--step M] [--gap M]\n"
    "                     [--radius M] [--matcher keypoints|grid] [--sequence N] [--agreeing N]\n"
    "                     [--tolerance-m M] [--tolerance-deg D] [--claim-place 0|1] [--pairs-alone 0|1]\n"
    "                     [--features N] [--blur PX] [--ransac-px PX] [--min-inliers N]\n"
    "                     [--max-shift CELLS] [--standardise 0|1] [--overlap-only 0|1] [--min-overlap F]\n"
    "                     [--overlap-weight W] [--range-limit M] [--no-return-clear M]\n"
    "  LOG          a CARMEN log with corrected scan poses and EDGE2 loop edges (absent: one line, exit 0)\n"
    "  --matcher    ours: keypoints (default: ORB keypoints of each window's echoes, a RANSAC fit, its inliers)\n"
    "               or grid (the laser HIMM maps aligned over the full circle and 8 m each way)\n"
    "  --pairs-alone  keypoints: a candidate without an agreeing run still answers, below every one with\n"
    "               (by its own inliers; default 1)\n"
    "  --features, --blur, --ransac-px, --min-inliers  keypoints: ORB keypoints a window keeps (500), the\n"
    "               end-point image's blur (2 px of 0.05 m), the fit's inlier distance (3 px), inliers a\n"
    "               match needs (8)\n"
    "  --plot       the precision-recall curves of both matchers as a PNG\n"
    "  --maps DIR   also save each window's map (map set window_<k>) for a look at them\n"
    "  --answers CSV  each query's best match by our matcher: windows, score, right, distance of centres\n"
    "  --window     m of path a window spans (default 8); --step: m between windows (default 2)\n"
    "  --gap        m of path a candidate lies before the query at least (default 10)\n"
    "  --radius     m from a window's centre within which another's path shows its place (default 1.5)\n"
    "  --claim-place  ours: a revisit only where its fit places the windows so (default 1)\n"
    "  --standardise  grid: each query's similarities standardised among its candidates (default 1)\n"
    "  --sequence   ours: pairs of windows in a row a match is judged over (default 10; 1: the pair alone)\n"
    "  --agreeing   ours: of those, the pairs whose fits must agree, the pair itself included (default 2)\n"
    "  --tolerance-m, --tolerance-deg  ours: how far the run's fits may disagree (default 0.5 m, 5 degrees)\n"
    "  --max-shift  grid: the alignment's shift searched each way, 0.2 m cells (default 40: 8 m)\n"
    "  --overlap-only, --min-overlap, --overlap-weight  grid: the similarity over what both maps sensed\n"
    "               (MatchOptions' sensed_overlap_only, default 0, min_overlap 0.3, overlap_weight 0.5)\n"
    "  --range-limit, --no-return-clear  the laser map's limits (log_to_maps' options; default 10 and 0)\n";

struct Matcher
{
  std::string name;
  locale_features::MatchOptions options;
};

/// The pose of b's frame in a's frame that matchMaps' fit of b onto a stands for: b turned about the grid's
/// centre, then shifted by whole cells.
locale_import::Pose2D fitPose(const locale_features::MatchResult& fit, const locale_core::GridGeometry& grid)
{
  const double theta = fit.rotation_deg * M_PI / 180.0, c = std::cos(theta), s = std::sin(theta);
  const double gx = grid.origin_x + 0.5 * grid.width * grid.resolution,
               gy = grid.origin_y + 0.5 * grid.height * grid.resolution;
  return { gx - (c * gx - s * gy) + fit.shift_x * grid.resolution,
           gy - (s * gx + c * gy) + fit.shift_y * grid.resolution, theta };
}

/// Every query's similarity to each of its candidates by `matcher` and the fit it is at (row: query window,
/// column: candidate), both threads of the machine; the time per query.
struct Similarities
{
  std::vector<std::vector<locale_import::WindowMatch>> matches;
  double ms_per_query = 0.0;
};

/// Every query matched with each of its candidates (both threads of the machine): `forQuery(q)` readies
/// the query and gives the matcher of its candidates, `(c) -> WindowMatch`. The time per query: that and
/// `seconds[q]`, what the query's own preparation took before.
template <typename ForQuery>
Similarities matchQueries(const std::vector<locale_import::DriveWindow>& windows, double gap,
                          std::vector<double> seconds, const ForQuery& forQuery)
{
  Similarities out;
  out.matches.assign(windows.size(), std::vector<locale_import::WindowMatch>(windows.size()));
  std::vector<bool> asked(windows.size(), false);
  locale_core::parallelFor(static_cast<int>(windows.size()), [&](int k, bool) {
    const std::size_t q = static_cast<std::size_t>(k);
    const std::vector<std::size_t> candidates = locale_import::candidatesOf(windows, q, gap);
    if (candidates.empty())
      return;
    const auto t0 = std::chrono::steady_clock::now();
    const auto match = forQuery(q);
    for (std::size_t c : candidates)
      out.matches[q][c] = match(c);
    seconds[q] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    asked[q] = true;
  });
  double total = 0.0;
  int queries = 0;
  for (std::size_t q = 0; q < windows.size(); ++q)
    if (asked[q])
    {
      total += seconds[q];
      ++queries;
    }
  out.ms_per_query = queries == 0 ? 0.0 : 1e3 * total / queries;
  return out;
}

/// Every query's similarity to each of its candidates by the grid `matcher` and the fit it is at.
Similarities matchAll(const Matcher& matcher, const std::vector<locale_core::HimmGrid>& maps,
                      const std::vector<locale_import::DriveWindow>& windows, double gap)
{
  std::vector<locale_features::PreparedMaps> references(maps.size());
  locale_core::parallelFor(static_cast<int>(maps.size()), [&](int k, bool) {
    const std::size_t i = static_cast<std::size_t>(k);
    references[i] = locale_features::prepareMaps({ { "laser", maps[i] } }, matcher.options, false);
  });
  return matchQueries(windows, gap, std::vector<double>(windows.size(), 0.0), [&](std::size_t q) {
    auto query = std::make_shared<locale_features::PreparedMaps>(
        locale_features::prepareMaps({ { "laser", maps[q] } }, matcher.options));
    return [&, q, query](std::size_t c) {
      const locale_features::MatchResult fit = locale_features::matchMaps(references[c], *query, matcher.options);
      return locale_import::WindowMatch{ true, fit.similarity[0], fitPose(fit, maps[q].geometry()) };
    };
  });
}

/// The same by keypoints: every window's end points described once, then each query's keypoints matched
/// to its candidates'. The time per query: its own description and its matching.
Similarities matchAllKeypoints(const locale_import::KeypointOptions& options, const locale_import::CarmenLog& log,
                               const std::vector<locale_import::DriveWindow>& windows, double gap)
{
  std::vector<locale_import::WindowKeypoints> described(windows.size());
  std::vector<double> seconds(windows.size(), 0.0);
  locale_core::parallelFor(static_cast<int>(windows.size()), [&](int k, bool) {
    const std::size_t i = static_cast<std::size_t>(k);
    const auto t0 = std::chrono::steady_clock::now();
    described[i] = locale_import::describeEndpoints(
        locale_import::endpointImage(locale_import::windowEndpoints(log, windows[i], options), options), options);
    seconds[i] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  });
  return matchQueries(windows, gap, seconds, [&](std::size_t q) {
    return [&, q](std::size_t c) { return locale_import::matchKeypoints(described[q], described[c], options); };
  });
}

/// Each query's best candidate by locale_import::consistentRunScore (a run of 1: the pair alone). With
/// `paths` (localPaths), a candidate whose fit does not claim the same place (fitClaimsSamePlace within
/// `radius`) is passed over. With `pairs_alone_below` > 0 a candidate whose run does not agree still
/// answers, scored by its own similarity, and every agreeing run's score is multiplied by it first: so that
/// it ranks above all of those (it must exceed any pair's similarity). A query no candidate scores for
/// answers with the lowest score, never right.
std::vector<locale_import::RevisitAnswer> answerAll(const std::vector<std::vector<locale_import::WindowMatch>>& matches,
                                                    const std::vector<locale_import::DriveWindow>& windows,
                                                    const locale_import::RevisitTruth& truth, double gap,
                                                    const locale_import::RunOptions& run,
                                                    const std::vector<std::vector<locale_import::Vec2>>* paths,
                                                    double radius, double pairs_alone_below = 0.0)
{
  std::vector<locale_import::RevisitAnswer> out;
  for (std::size_t q = 0; q < windows.size(); ++q)
  {
    const std::vector<std::size_t> candidates = locale_import::candidatesOf(windows, q, gap);
    if (candidates.empty())
      continue;
    locale_import::RevisitAnswer a;
    a.query = q;
    a.score = -std::numeric_limits<double>::infinity();
    bool answered = false;
    for (std::size_t c : candidates)
    {
      a.has_revisit = a.has_revisit || truth.samePlace(q, c);
      std::optional<double> score = locale_import::consistentRunScore(matches, windows, q, c, run);
      if (pairs_alone_below > 0.0 && matches[q][c].matched)
        score = score ? pairs_alone_below * *score + matches[q][c].similarity : matches[q][c].similarity;
      if (!score || (paths && !locale_import::fitClaimsSamePlace(matches[q][c].fit, (*paths)[q], (*paths)[c], radius)))
        continue;
      if (!answered || *score > a.score)
      {
        a.score = *score;
        a.best = c;
        answered = true;
      }
    }
    a.right = answered && truth.samePlace(q, a.best);
    out.push_back(a);
  }
  return out;
}

using Curve = std::vector<locale_import::PrecisionRecallPoint>;

void plot(const std::string& path, const std::vector<std::pair<const char*, Curve>>& curves)
{
  const int size = 480, margin = 50;
  cv::Mat image(size, size, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto at = [&](double recall, double precision) {
    return cv::Point(margin + static_cast<int>(recall * (size - 2 * margin)),
                     size - margin - static_cast<int>(precision * (size - 2 * margin)));
  };
  cv::rectangle(image, at(0, 0), at(1, 1), cv::Scalar(0, 0, 0));
  for (int k = 1; k < 10; ++k)
  {
    cv::line(image, at(k / 10.0, 0), at(k / 10.0, 1), cv::Scalar(225, 225, 225));
    cv::line(image, at(0, k / 10.0), at(1, k / 10.0), cv::Scalar(225, 225, 225));
  }
  const cv::Scalar colours[] = { cv::Scalar(200, 60, 20), cv::Scalar(30, 30, 210) };
  for (std::size_t c = 0; c < curves.size(); ++c)
  {
    cv::Point last = at(0, 1);
    for (const auto& p : curves[c].second)
    {
      const cv::Point here = at(p.recall, p.precision);
      cv::line(image, last, here, colours[c % 2], 2, cv::LINE_AA);
      last = here;
    }
    cv::putText(image, curves[c].first, cv::Point(margin + 10, margin + 20 + 20 * static_cast<int>(c)),
                cv::FONT_HERSHEY_SIMPLEX, 0.5, colours[c % 2], 1, cv::LINE_AA);
  }
  for (int k = 0; k <= 2; ++k)
  {
    const std::string tick = k == 0 ? "0" : k == 1 ? "0.5" : "1";
    cv::putText(image, tick, at(k / 2.0, 0) + cv::Point(-8, 18), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0));
    cv::putText(image, tick, at(0, k / 2.0) + cv::Point(-28, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0));
  }
  cv::putText(image, "recall", cv::Point(size / 2 - 25, size - 15), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0));
  cv::putText(image, "precision", cv::Point(5, margin - 15), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0));
  locale_core::writeFileAtomically(path, [&](const std::string& tmp) { return cv::imwrite(tmp, image); });
}

void writeAnswers(const std::string& path, const std::vector<locale_import::RevisitAnswer>& answers,
                  const std::vector<locale_import::DriveWindow>& windows)
{
  std::ostringstream out;
  out << "query,best,score,right,has_revisit,centre_distance_m\n";
  for (const auto& a : answers)
  {
    const auto &p = windows[a.query].pose, &q = windows[a.best].pose;
    out << a.query << ',' << a.best << ',' << a.score << ',' << a.right << ',' << a.has_revisit << ','
        << std::hypot(p.x - q.x, p.y - q.y) << '\n';
  }
  locale_core::writeTextFileAtomically(path, out.str());
}

}  // namespace

int main(int argc, char** argv)
{
  if (locale_core::answeredHelp(argc, argv, kUsage))
    return 0;
  if (argc < 2 || argc % 2 != 0)
  {
    std::cerr << kUsage;
    return 2;
  }
  const std::string log_path = argv[1];
  std::string plot_path, maps_dir, answers_path;
  double window = 8.0, step = 2.0, gap = 10.0, radius = 1.5;
  locale_import::RunOptions run;
  run.length = 10;
  run.min_agreeing = 2;
  bool agreeing_given = false;
  bool claim_place = true, standardise = true, pairs_alone = true, keypoints = true;
  locale_import::KeypointOptions keypoint_options;
  locale_features::MatchOptions ours_options;
  ours_options.max_shift_cells = 40;
  ours_options.sensed_overlap_only = false;
  locale_import::ReplayOptions replay;
  replay.limits.range_limit = 10.0;
  replay.limits.no_return_clear = 0.0;
  try
  {
    for (int i = 2; i + 1 < argc; i += 2)
    {
      const std::string option = argv[i], value = argv[i + 1];
      if (option == "--plot")
        plot_path = value;
      else if (option == "--maps")
        maps_dir = value;
      else if (option == "--answers")
        answers_path = value;
      else if (option == "--window")
        window = optionNumber(option, value);
      else if (option == "--step")
        step = optionNumber(option, value);
      else if (option == "--gap")
        gap = optionNumber(option, value);
      else if (option == "--radius")
        radius = optionNumber(option, value);
      else if (option == "--sequence")
        run.length = static_cast<int>(optionNumber(option, value));
      else if (option == "--agreeing")
      {
        run.min_agreeing = static_cast<int>(optionNumber(option, value));
        agreeing_given = true;
      }
      else if (option == "--tolerance-m")
        run.tolerance_m = optionNumber(option, value);
      else if (option == "--tolerance-deg")
        run.tolerance_deg = optionNumber(option, value);
      else if (option == "--overlap-only")
        ours_options.sensed_overlap_only = optionNumber(option, value) != 0.0;
      else if (option == "--min-overlap")
        ours_options.min_overlap = optionNumber(option, value);
      else if (option == "--overlap-weight")
        ours_options.overlap_weight = optionNumber(option, value);
      else if (option == "--matcher")
      {
        if (value != "keypoints" && value != "grid")
          throw std::invalid_argument("--matcher is keypoints or grid, got '" + value + "'");
        keypoints = value == "keypoints";
      }
      else if (option == "--pairs-alone")
        pairs_alone = optionNumber(option, value) != 0.0;
      else if (option == "--features")
        keypoint_options.features = static_cast<int>(optionNumber(option, value));
      else if (option == "--blur")
        keypoint_options.blur_px = optionNumber(option, value);
      else if (option == "--ransac-px")
        keypoint_options.ransac_px = optionNumber(option, value);
      else if (option == "--min-inliers")
        keypoint_options.min_inliers = static_cast<int>(optionNumber(option, value));
      else if (option == "--standardise")
        standardise = optionNumber(option, value) != 0.0;
      else if (option == "--claim-place")
        claim_place = optionNumber(option, value) != 0.0;
      else if (option == "--max-shift")
        ours_options.max_shift_cells = static_cast<int>(optionNumber(option, value));
      else if (option == "--range-limit")
        replay.limits.range_limit = optionNumber(option, value);
      else if (option == "--no-return-clear")
        replay.limits.no_return_clear = optionNumber(option, value);
      else
        throw std::invalid_argument("unknown option " + option);
    }
    replay.limits.validate();
    keypoint_options.range_limit = replay.limits.range_limit > 0.0 ? replay.limits.range_limit : 1e9;
    keypoint_options.validate();
    if (!agreeing_given)
      run.min_agreeing = std::min(run.min_agreeing, run.length);  // --sequence 1: the pair alone
    run.validate();
  }
  catch (const std::invalid_argument& e)
  {
    std::cerr << "revisit_bench: " << e.what() << "\n" << kUsage;
    return 2;
  }
  std::ifstream in(log_path);
  if (!in)
  {
    std::printf("revisit_bench: no log at %s: skipped\n", log_path.c_str());
    return 0;
  }
  const locale_import::CarmenLog log = locale_import::readCarmenLog(in);
  in.clear();
  in.seekg(0);
  const auto loop_edges = locale_import::readLoopEdges(in);
  if (log.skipped > 0)
    std::fprintf(stderr, "revisit_bench: %s: %zu malformed lines skipped (%s)\n", log_path.c_str(), log.skipped,
                 log.problems.empty() ? "" : log.problems.front().c_str());
  if (log.scans.empty())
  {
    std::fprintf(stderr, "revisit_bench: %s: no laser scans\n", log_path.c_str());
    return 1;
  }
  std::vector<locale_import::Pose2D> poses;
  for (const auto& s : log.scans)
    poses.push_back(s.laser_pose);
  const auto windows = locale_import::windowsAlong(poses, window, step);

  // Each window's laser map in the frame of its centre scan's laser: 20 m x 20 m around it.
  std::vector<locale_core::HimmGrid> maps(windows.size());
  locale_core::parallelFor(static_cast<int>(windows.size()), [&](int k, bool) {
    const locale_import::DriveWindow& w = windows[static_cast<std::size_t>(k)];
    locale_import::CarmenLog part;
    part.params = log.params;
    part.scans.assign(log.scans.begin() + static_cast<long>(w.first),
                      log.scans.begin() + static_cast<long>(w.last) + 1);
    locale_import::ReplayOptions o = replay;
    o.frame = w.pose;
    locale_import::replayScans(part, o, &maps[static_cast<std::size_t>(k)]);
  });
  if (!maps_dir.empty())
    for (std::size_t k = 0; k < maps.size(); ++k)
      locale_core::saveLocaleMaps(maps_dir, "window_" + std::to_string(k), { { "laser", maps[k] } });
  const locale_import::RevisitTruth truth(windows, poses, loop_edges, radius);

  Matcher ours{ std::string(keypoints ? "keypoints" : "grid, full circle") + ", " + std::to_string(run.min_agreeing) +
                    " of " + std::to_string(run.length) + " pairs agreeing" +
                    (keypoints ? (pairs_alone ? ", pairs alone below" : "") : (standardise ? ", standardised" : "")),
                ours_options },
      peer{ "aligned_1nn (+-20 deg)", {} };
  for (Matcher* m : { &ours, &peer })
  {
    m->options.align_sensor = "laser";
    m->options.sensors = { "laser" };
    m->options.thresholds = { 8 };
  }
  ours.options.max_rotation_deg = 180.0;
  ours.options.rotation_step_deg = 3.0;
  Similarities by_ours, by_peer;
  try  // the matcher checks its options (--max-shift, --min-overlap, ...) when it prepares the maps
  {
    by_ours = keypoints ? matchAllKeypoints(keypoint_options, log, windows, gap) : matchAll(ours, maps, windows, gap);
    by_peer = matchAll(peer, maps, windows, gap);
  }
  catch (const std::invalid_argument& e)
  {
    std::fprintf(stderr, "revisit_bench: %s\n", e.what());
    return 2;
  }
  locale_import::RunOptions alone_run;
  alone_run.length = 1;
  alone_run.min_agreeing = 1;
  const auto paths = locale_import::localPaths(windows, poses);
  auto ours_matches = by_ours.matches;
  if (standardise && !keypoints)
    locale_import::standardisePerQuery(ours_matches);
  // An agreeing run's score (inliers summed over the run) times this ranks above every pair alone.
  const double below = keypoints && pairs_alone ? keypoint_options.features + 1.0 : 0.0;
  const auto answers_a =
      answerAll(ours_matches, windows, truth, gap, run, claim_place ? &paths : nullptr, radius, below);
  const auto answers_b = answerAll(by_peer.matches, windows, truth, gap, alone_run, nullptr, radius);
  const auto curve_a = locale_import::precisionRecall(answers_a), curve_b = locale_import::precisionRecall(answers_b);
  std::size_t revisiting = 0;
  for (const auto& q : answers_a)
    revisiting += q.has_revisit;
  std::fprintf(stderr,
               "revisit_bench: %zu scans, %zu loop edges, %zu windows of %.1f m, %zu queries (%zu revisit a place)\n",
               log.scans.size(), loop_edges.size(), windows.size(), window, answers_a.size(), revisiting);
  const auto alone = answerAll(by_ours.matches, windows, truth, gap, alone_run, nullptr, radius);
  const std::string alone_name = std::string(keypoints ? "keypoints" : "grid, full circle") + ", one window";
  for (const auto& [name, answers] : { std::make_pair(ours.name.c_str(), &answers_a),
                                       std::make_pair(alone_name.c_str(), &alone),
                                       std::make_pair(peer.name.c_str(), &answers_b) })
  {
    std::size_t right = 0, centres_close = 0;
    for (const auto& q : *answers)
    {
      right += q.right;
      centres_close += q.right && truth.centresClose(q.query, q.best);
    }
    std::fprintf(stderr,
                 "revisit_bench: %s: best match right for %zu of the %zu revisits (%zu with centres within %.1f m), "
                 "recall %.3f at 99 %% precision\n",
                 name, right, revisiting, centres_close, radius,
                 locale_import::recallAtPrecision(locale_import::precisionRecall(*answers), 0.99));
  }
  // A file that cannot be written is named; the other one and the bench lines below still count.
  const auto save = [](const std::function<void()>& write) {
    try
    {
      write();
    }
    catch (const std::runtime_error& e)
    {
      std::fprintf(stderr, "revisit_bench: %s\n", e.what());
    }
  };
  if (!answers_path.empty())
    save([&] { writeAnswers(answers_path, answers_a, windows); });
  if (!plot_path.empty())
    save([&] { plot(plot_path, { { ours.name.c_str(), curve_a }, { peer.name.c_str(), curve_b } }); });
  locale_core::printBenchLine("real_log_revisit_recall_at_99", locale_import::recallAtPrecision(curve_a, 0.99),
                              locale_import::recallAtPrecision(curve_b, 0.99), "fraction", "aligned_1nn");
  locale_core::printBenchLine("real_log_revisit_recall_at_100", locale_import::recallAtPrecision(curve_a, 1.0),
                              locale_import::recallAtPrecision(curve_b, 1.0), "fraction", "aligned_1nn");
  locale_core::printBenchLine("real_log_revisit_query_ms", by_ours.ms_per_query, by_peer.ms_per_query, "ms",
                              "aligned_1nn", false);
  return 0;
}
