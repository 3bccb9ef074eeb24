#include "locale_features/shape.h"

#include <cmath>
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
