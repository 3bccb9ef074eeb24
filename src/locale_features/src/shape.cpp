#include "locale_features/shape.h"

#include <cmath>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "locale_core/atomic_file.h"

namespace locale_features
{
Preprocessed preprocess(const locale_core::HimmGrid& grid, const PreprocessOptions& o)
{
  const cv::Mat cells(grid.height(), grid.width(), CV_8UC1, const_cast<uint8_t*>(grid.cells().data()));
  Preprocessed p;
  p.sensed = cells > 0;
  p.occupied = cells >= o.occupied_threshold;
  cv::bitwise_xor(p.sensed, p.occupied, p.free_and_anomalies);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(p.free_and_anomalies, labels, stats, centroids, 4, CV_32S);
  int largest = 0;
  for (int k = 1; k < n; ++k)
    if (largest == 0 || stats.at<int>(k, cv::CC_STAT_AREA) > stats.at<int>(largest, cv::CC_STAT_AREA))
      largest = k;
  p.free_space = largest > 0 ? (labels == largest) : cv::Mat::zeros(cells.size(), CV_8UC1);
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(o.kernel, o.kernel));
  cv::dilate(p.free_space, p.dilated, kernel, cv::Point(-1, -1), o.iterations);
  cv::erode(p.dilated, p.smoothed, kernel, cv::Point(-1, -1), o.iterations);
  return p;
}

cv::Mat roomRegion(const locale_core::HimmGrid& grid, const ConfineOptions& o)
{
  for (double d : { o.seal_m, o.wall_reach_m, o.seed_x_m, o.seed_y_m, o.seed_reach_m })
    if (!std::isfinite(d))
      throw std::invalid_argument("confining a room: its distances and seed must be finite");
  if (!(o.seal_m >= 0.0) || !(o.wall_reach_m >= 0.0))
    throw std::invalid_argument("confining a room: seal_m and wall_reach_m must be >= 0, got " +
                                std::to_string(o.seal_m) + " and " + std::to_string(o.wall_reach_m));
  const locale_core::GridGeometry& g = grid.geometry();
  const cv::Mat cells(grid.height(), grid.width(), CV_8UC1, const_cast<uint8_t*>(grid.cells().data()));
  const cv::Mat everything(cells.size(), CV_8UC1, cv::Scalar(255));
  const auto element = [&](int shape, double metres) {
    const int r = static_cast<int>(std::lround(metres / g.resolution));
    return cv::getStructuringElement(shape, cv::Size(2 * r + 1, 2 * r + 1));
  };
  // Square, so that growing back what the walls enclose restores a room's corners.
  const cv::Mat seal = element(cv::MORPH_RECT, o.seal_m);
  cv::Mat sealed;
  cv::dilate(cells >= o.occupied_threshold, sealed, seal);
  cv::Mat labels;
  const int n = cv::connectedComponents(~sealed, labels, 4, CV_32S);
  std::vector<bool> outside(static_cast<size_t>(n), false);
  outside[0] = true;  // the sealed walls themselves
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x)
      if (y == 0 || x == 0 || y == labels.rows - 1 || x == labels.cols - 1)
        outside[static_cast<size_t>(labels.at<int>(y, x))] = true;
  cv::Mat enclosed = cv::Mat::zeros(cells.size(), CV_8UC1);
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x)
      if (!outside[static_cast<size_t>(labels.at<int>(y, x))])
        enclosed.at<uint8_t>(y, x) = 255;
  if (cv::countNonZero(enclosed) == 0)
    return everything;
  // Grown back to the walls; pieces a desk split apart join again. The piece nearest the seed is the room.
  cv::Mat grown;
  cv::dilate(enclosed, grown, seal);
  const int pieces = cv::connectedComponents(grown, labels, 4, CV_32S);
  const double seed_col = (o.seed_x_m - g.origin_x) / g.resolution - 0.5;
  const double seed_row = (o.seed_y_m - g.origin_y) / g.resolution - 0.5;
  std::vector<double> distance(static_cast<size_t>(pieces), std::numeric_limits<double>::infinity());
  std::vector<int> area(static_cast<size_t>(pieces), 0);
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x)
    {
      const auto label = static_cast<size_t>(labels.at<int>(y, x));
      distance[label] = std::min(distance[label], std::hypot(x - seed_col, y - seed_row) * g.resolution);
      ++area[label];
    }
  // The largest piece within seed_reach_m of the seed (a strip between two walls near the doorway is
  // smaller than the room), else the nearest.
  int nearest = 0;
  for (int k = 1; k < pieces; ++k)
  {
    const bool near = distance[k] <= o.seed_reach_m, nearest_near = nearest > 0 && distance[nearest] <= o.seed_reach_m;
    if (nearest == 0 || (near && (!nearest_near || area[k] > area[nearest])) ||
        (!near && !nearest_near && distance[k] < distance[nearest]))
      nearest = k;
  }
  cv::Mat region;
  cv::dilate(labels == nearest, region, element(cv::MORPH_ELLIPSE, o.wall_reach_m));
  return region;
}

std::map<std::string, locale_core::HimmGrid> confineToRoom(const std::map<std::string, locale_core::HimmGrid>& maps,
                                                           const std::string& by, const ConfineOptions& options)
{
  const auto it = maps.find(by);
  if (it == maps.end())
    throw std::invalid_argument("confining a room: the map set has no '" + by + "' map");
  const cv::Mat region = roomRegion(it->second, options);
  std::map<std::string, locale_core::HimmGrid> out;
  for (const auto& [sensor, grid] : maps)
  {
    if (grid.geometry() != it->second.geometry())
      throw std::invalid_argument("confining a room: its '" + sensor + "' map and its '" + by +
                                  "' map have different geometries");
    std::vector<uint8_t> cells = grid.cells();
    for (size_t i = 0; i < cells.size(); ++i)
      if (region.data[i] == 0)
        cells[i] = 0;
    locale_core::HimmGrid confined(grid.geometry());
    confined.assign(std::move(cells));
    out.emplace(sensor, std::move(confined));
  }
  return out;
}

void writeFigure41(const Preprocessed& p, const std::string& path, int scale)
{
  std::vector<cv::Mat> panels;
  for (const cv::Mat* m : { &p.sensed, &p.occupied, &p.free_and_anomalies, &p.free_space, &p.dilated, &p.smoothed })
  {
    cv::Mat up, big;
    cv::flip(*m, up, 0);  // north up
    cv::resize(255 - up, big, cv::Size(), scale, scale, cv::INTER_NEAREST);  // set cells dark, as the thesis
    cv::copyMakeBorder(big, big, 4, 4, 4, 4, cv::BORDER_CONSTANT, cv::Scalar(128));
    panels.push_back(big);
  }
  cv::Mat figure;
  cv::hconcat(panels, figure);
  locale_core::writeFileAtomically(path, [&](const std::string& tmp) { return cv::imwrite(tmp, figure); });
}

std::array<double, 7> standardMoments(const locale_core::HimmGrid& grid)
{
  std::array<double, 7> n{};
  const Moments m = computeMoments(grid, Centroid::kSensedMask);
  if (m.empty())
    return n;
  // The major axis from B(i,j): the same centroid, every sensed cell weighing 1.
  locale_core::HimmGrid binary(grid.geometry());
  std::vector<uint8_t> ones(grid.cells().size());
  for (size_t k = 0; k < ones.size(); ++k)
    ones[k] = grid.cells()[k] ? 1 : 0;
  binary.assign(ones);
  const Moments b = computeMoments(binary, Centroid::kSensedMask);
  const double theta = 0.5 * std::atan2(2.0 * b.mu[1][1], b.mu[2][0] - b.mu[0][2]);
  const double c = std::cos(theta), s = std::sin(theta);
  auto choose = [](int n_, int k) {
    double r = 1;
    for (int i = 1; i <= k; ++i)
      r = r * (n_ - k + i) / i;
    return r;
  };
  auto phi = [&](int p, int q) {  // equation 4.3
    double sum = 0.0;
    for (int r = 0; r <= p; ++r)
      for (int t = 0; t <= q; ++t)
        sum += ((q - t) % 2 ? -1.0 : 1.0) * choose(p, r) * choose(q, t) * std::pow(c, p - r + t) *
               std::pow(s, q - t + r) * m.mu[p - r + q - t][r + t];
    return sum;
  };
  const double phi00 = m.mu[0][0];
  const int orders[7][2] = { { 2, 0 }, { 1, 1 }, { 0, 2 }, { 3, 0 }, { 2, 1 }, { 1, 2 }, { 0, 3 } };
  for (int k = 0; k < 7; ++k)
  {
    const int p = orders[k][0], q = orders[k][1];
    n[k] = phi(p, q) / std::pow(phi00, 1.0 + 0.5 * (p + q));
  }
  return n;
}

std::vector<double> fourierDescriptorsOfSamples(const std::vector<cv::Point2d>& samples, int count)
{
  const int N = static_cast<int>(samples.size());
  std::vector<double> out(static_cast<size_t>(std::max(0, count)), 0.0);
  if (N < 3)
    return out;
  // psi: the tangent angle of each step, unwrapped; phi = psi - 2 pi k / N removes its rising part.
  std::vector<double> intrinsic(N);
  double previous = 0.0, unwrapped = 0.0;
  for (int k = 0; k < N; ++k)
  {
    const cv::Point2d d = samples[(k + 1) % N] - samples[k];
    const double angle = std::atan2(d.y, d.x);
    unwrapped = k == 0 ? angle : unwrapped + std::remainder(angle - previous, 2 * M_PI);
    previous = angle;
    intrinsic[k] = unwrapped - 2 * M_PI * k / N;
  }
  cv::Mat spectrum;
  cv::dft(cv::Mat(intrinsic).reshape(1, 1), spectrum, cv::DFT_COMPLEX_OUTPUT);
  for (int n = 1; n <= count && n < N; ++n)
    out[n - 1] = std::hypot(spectrum.at<cv::Vec2d>(0, n)[0], spectrum.at<cv::Vec2d>(0, n)[1]);
  return out;
}

std::vector<double> fourierDescriptors(const Preprocessed& panels, int count, int sample_count)
{
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(panels.smoothed.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty())
    return std::vector<double>(static_cast<size_t>(count), 0.0);
  const auto& boundary = *std::max_element(contours.begin(), contours.end(), [](const auto& a, const auto& b) {
    return cv::contourArea(a) < cv::contourArea(b);
  });
  // Equally spaced samples by arc length around the closed boundary.
  std::vector<double> length{ 0.0 };
  for (size_t i = 0; i < boundary.size(); ++i)
    length.push_back(length.back() + cv::norm(boundary[(i + 1) % boundary.size()] - boundary[i]));
  const double total = length.back();
  std::vector<cv::Point2d> samples;
  size_t segment = 0;
  for (int k = 0; k < sample_count && total > 0; ++k)
  {
    const double at = total * k / sample_count;
    while (segment + 1 < length.size() - 1 && length[segment + 1] <= at)
      ++segment;
    const cv::Point2d a = boundary[segment], b = boundary[(segment + 1) % boundary.size()];
    const double f = (at - length[segment]) / std::max(1e-12, length[segment + 1] - length[segment]);
    samples.push_back(a + (b - a) * f);
  }
  return fourierDescriptorsOfSamples(samples, count);
}

}  // namespace locale_features
