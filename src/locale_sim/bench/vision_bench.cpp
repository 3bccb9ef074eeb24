// Benchmark, not a test: motion vision's accuracy against the simulator's ground truth, and its speed.
//  - {lmv,fmv}_range_error: per true-range band, the median and 90th percentile of |located range -
//    true range along the same bearing|, and the share of points within 0.4 m of a surface the
//    cameras see; scripted explorations of six rooms, placed with the true pose.
//  - lmv_edge_stage: the EPI edge stage per row, ours against OpenCV (filter2D with the Prewitt kernel,
//    threshold, non-maximum suppression by dilate and compare), rows/s.
//  - lmv_core_share_30hz: the whole LMV pipeline for one 256-pixel camera at 30 Hz, % of one core,
//    against the 10% budget (ratio > 1: within it).
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <deque>
#include <random>

#include "locale_core/bench_report.h"
#include "locale_core/command_line.h"
#include "locale_sim/dataset.h"
#include "locale_sim/exploration.h"
#include "locale_world/world_io.h"
#include "locale_vision/epi.h"

using namespace locale_sim;
using namespace locale_world;

namespace
{
struct Sample
{
  double true_range, error, surface_distance;
};

class AccuracyProbe : public SensorSink
{
public:
  AccuracyProbe(const World& world, const RobotDescription& robot) : world_(world), robot_(robot)
  {
    const auto camera = locale_vision::CameraModel::fromFieldOfView(robot.cameras.width, robot.cameras.fov);
    for (size_t k = 0; k < robot.cameras.cameras.size(); ++k)
    {
      lmv_.emplace_back(camera);
      fmv_.emplace_back(camera);
    }
  }
  void onMotion(double time, const Pose2D&, const Pose2D& truth, double speed, double) override
  {
    speed_ = speed;
    history_.emplace_back(time, truth);
    while (history_.size() > 1000)
      history_.pop_front();
  }
  void onCamera(double time, const CameraImage& image) override
  {
    const Pose2D mount = robot_.cameras.cameras[image.index].mount;
    const auto row = locale_vision::averageScanlines(image.pixels.data(), image.width, image.height, image.width, 8);
    const double heading = history_.back().second.theta + mount.theta;
    const bool side = looksSideways(mount);
    const auto points = side ? lmv_[image.index].addRow(time, row, -speed_ * std::sin(mount.theta), heading)
                             : fmv_[image.index].addRow(time, row, speed_ * std::cos(mount.theta), heading);
    for (const auto& p : points)
    {
      const Pose2D camera = at(p.time).compose(mount);
      const double bearing = camera.theta + std::atan2(p.lateral, p.depth), range = std::hypot(p.depth, p.lateral);
      RayHit hit;
      if (!world_.castRay(camera.position(), bearing, 30.0, robot_.cameras.mount_height, &hit))
        continue;
      const Vec2 located = camera.position() + direction(bearing) * range;
      (side ? lmv_samples : fmv_samples)
          .push_back({ hit.distance, std::abs(range - hit.distance),
                       world_.clearance(located, robot_.cameras.mount_height, 5.0) });
    }
  }
  std::vector<Sample> lmv_samples, fmv_samples;

private:
  Pose2D at(double time) const
  {
    for (auto it = history_.rbegin(); it != history_.rend(); ++it)
      if (it->first <= time + 1e-9)
        return it->second;
    return history_.front().second;
  }
  const World& world_;
  const RobotDescription& robot_;
  std::vector<locale_vision::LateralMotionEpi> lmv_;
  std::vector<locale_vision::ForwardMotionEpi> fmv_;
  std::deque<std::pair<double, Pose2D>> history_;
  double speed_ = 0.0;
};

void report(const char* method, std::vector<Sample> samples)
{
  int on_surface = 0;
  for (const Sample& s : samples)
    on_surface += s.surface_distance <= 0.4;
  for (const auto& [lo, hi, band] : { std::make_tuple(0.0, 2.0, "0-2m"), std::make_tuple(2.0, 5.0, "2-5m"),
                                      std::make_tuple(5.0, 10.0, "5-10m") })
  {
    std::vector<double> errors;
    for (const Sample& s : samples)
      if (s.true_range >= lo && s.true_range < hi)
        errors.push_back(s.error);
    std::sort(errors.begin(), errors.end());
    const auto pick = [&](double q) { return errors.empty() ? -1.0 : errors[static_cast<size_t>(q * (errors.size() - 1))]; };
    std::printf("{\"bench\": \"%s_range_error\", \"band\": \"%s\", \"points\": %zu, \"median_m\": %.3f, "
                "\"p90_m\": %.3f}\n",
                method, band, errors.size(), pick(0.5), pick(0.9));
  }
  std::printf("{\"bench\": \"%s_on_surface\", \"points\": %zu, \"within_0.4m\": %.3f}\n", method, samples.size(),
              samples.empty() ? 0.0 : static_cast<double>(on_surface) / samples.size());
  std::fflush(stdout);
}

double seconds(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

const char* kUsage = "usage: vision_bench WORLD.yaml ROBOT.yaml\n";
}  // namespace

int main(int argc, char** argv)
{
  if (locale_core::answeredHelp(argc, argv, kUsage))
    return 0;
  if (argc < 3)
  {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const World world = loadWorld(argv[1]);
  const RobotDescription robot = loadRobotDescription(argv[2]);

  AccuracyProbe probe(world, robot);
  for (const char* id : { "room_eb325", "room_eb340", "room_eb360", "room_eb330", "room_eb320", "room_eb350" })
    for (int run = 0; run < 3; ++run)
    {
      const ExplorationPlan plan = planExploration(world, world.locale(id), run, 1);
      Simulator sim(world, robot, plan.start);  // every camera
      WaypointFollower follower(plan);
      while (!follower.done())
        sim.run(1.0, &probe, &follower);
    }
  report("lmv", probe.lmv_samples);
  report("fmv", probe.fmv_samples);

  // Speed: the same camera rows through our edge stage and OpenCV's.
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> noise(-2.0f, 2.0f);
  std::vector<std::vector<float>> rows(2000, std::vector<float>(256));
  for (size_t k = 0; k < rows.size(); ++k)
    for (int u = 0; u < 256; ++u)
      rows[k][u] = ((u + static_cast<int>(k)) / 17 % 2 ? 180.0f : 60.0f) + noise(rng);
  const int repeat = 25;
  size_t ours_edges = 0, cv_edges = 0;
  auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < repeat; ++r)
    for (const auto& row : rows)
      ours_edges += locale_vision::detectEdges(row, 10.0f).size();
  const double ours_rate = repeat * rows.size() / seconds(t0);
  const cv::Mat kernel = (cv::Mat_<float>(1, 3) << -1, 0, 1);
  cv::Mat gradient, magnitude, strong, dilated, peaks;
  t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < repeat; ++r)
    for (const auto& row : rows)
    {
      const cv::Mat input(1, 256, CV_32F, const_cast<float*>(row.data()));
      cv::filter2D(input, gradient, CV_32F, kernel, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
      magnitude = cv::abs(gradient);
      cv::threshold(magnitude, strong, 10.0, 0.0, cv::THRESH_TOZERO);
      cv::dilate(strong, dilated, cv::Mat::ones(1, 3, CV_8U));
      peaks = (strong == dilated) & (strong > 0);
      cv_edges += static_cast<size_t>(cv::countNonZero(peaks));
    }
  const double cv_rate = repeat * rows.size() / seconds(t0);
  std::fprintf(stderr, "vision_bench: edges per row: ours %.1f, OpenCV %.1f\n", double(ours_edges) / (repeat * rows.size()),
               double(cv_edges) / (repeat * rows.size()));
  locale_core::printBenchLine("lmv_edge_stage", ours_rate, cv_rate, "rows/s",
                              "OpenCV filter2D (Prewitt), threshold, dilate-and-compare non-maximum suppression");

  // The whole pipeline for one camera: scanline averaging, edges, linking, fits.
  const auto camera = locale_vision::CameraModel::fromFieldOfView(256, robot.cameras.fov);
  locale_vision::LateralMotionEpi epi(camera);
  std::vector<uint8_t> image(256 * 32);
  t0 = std::chrono::steady_clock::now();
  const int frames = 20000;
  for (int k = 0; k < frames; ++k)
  {
    for (int v = 0; v < 32; ++v)
      for (int u = 0; u < 256; ++u)
        image[v * 256 + u] = static_cast<uint8_t>(((u + 2 * (k % 20)) / 17) % 2 ? 180 : 60);
    const auto row = locale_vision::averageScanlines(image.data(), 256, 32, 256, 8);
    epi.addRow(k / 30.0, row, 0.3, 0.0);
  }
  const double per_frame = seconds(t0) / frames;
  locale_core::printBenchLine("lmv_core_share_30hz", per_frame * 30.0 * 100.0, 10.0, "% of one core",
                              "the budget: 10% of one core for one 256-pixel camera at 30 Hz", false);
  std::fprintf(stderr, "vision_bench: %.1f us per frame, %.3f%% of one core at 30 Hz\n", per_frame * 1e6,
               per_frame * 30.0 * 100.0);
  return 0;
}
