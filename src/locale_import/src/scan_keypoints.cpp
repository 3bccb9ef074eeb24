#include "locale_import/scan_keypoints.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace locale_import
{
void KeypointOptions::validate() const
{
  const auto need = [](bool ok, const std::string& what) {
    if (!ok)
      throw std::invalid_argument("keypoints: " + what);
  };
  need(resolution >= 0.005 && resolution <= 1.0, "resolution must be within 0.005..1 m, got " + std::to_string(resolution));
  need(half_extent > 0.0 && half_extent / resolution <= 4096.0, "half_extent must be > 0 and at most 4096 pixels");
  need(range_limit > 0.0 && std::isfinite(range_limit), "range_limit must be > 0 m");
  need(blur_px >= 0.0 && blur_px <= 20.0, "blur_px must be within 0..20");
  need(features >= 10 && features <= 100000, "features must be within 10..100000");
  need(ransac_px > 0.0 && ransac_px <= 100.0, "ransac_px must be within (0, 100]");
  need(min_inliers >= 3, "min_inliers must be >= 3 (a rigid fit needs 2 points and one to check it)");
  need(max_scale_error > 0.0 && max_scale_error < 1.0, "max_scale_error must be within (0, 1)");
}

std::vector<Vec2> windowEndpoints(const CarmenLog& log, const DriveWindow& window, const KeypointOptions& options)
{
  std::vector<Vec2> out;
  const Pose2D& centre = window.pose;
  const double c = std::cos(centre.theta), s = std::sin(centre.theta);
  for (std::size_t i = window.first; i <= window.last && i < log.scans.size(); ++i)
  {
    const CarmenScan& scan = log.scans[i];
    for (std::size_t b = 0; b < scan.ranges.size(); ++b)
    {
      const double r = scan.ranges[b];
      if (!(r > 0.0 && r < options.range_limit))
        continue;
      const double a = scan.laser_pose.theta + scan.start_angle + static_cast<double>(b) * scan.angular_resolution;
      const double dx = scan.laser_pose.x + r * std::cos(a) - centre.x, dy = scan.laser_pose.y + r * std::sin(a) - centre.y;
      out.push_back({ c * dx + s * dy, -s * dx + c * dy });
    }
  }
  return out;
}

cv::Mat endpointImage(const std::vector<Vec2>& points, const KeypointOptions& options)
{
  const int size = static_cast<int>(std::lround(2.0 * options.half_extent / options.resolution));
  cv::Mat image(size, size, CV_8UC1, cv::Scalar(0));
  for (const Vec2& p : points)
  {
    const double u = (p.x + options.half_extent) / options.resolution, v = (p.y + options.half_extent) / options.resolution;
    if (u >= 0.0 && v >= 0.0 && u < size && v < size)
      image.at<uint8_t>(static_cast<int>(v), static_cast<int>(u)) = 255;
  }
  if (options.blur_px > 0.0)
    cv::GaussianBlur(image, image, cv::Size(0, 0), options.blur_px);
  cv::normalize(image, image, 0, 255, cv::NORM_MINMAX);
  return image;
}

WindowKeypoints describeEndpoints(const cv::Mat& image, const KeypointOptions& options)
{
  WindowKeypoints out;
  cv::ORB::create(options.features)->detectAndCompute(image, cv::noArray(), out.keypoints, out.descriptors);
  return out;
}

WindowMatch matchKeypoints(const WindowKeypoints& query, const WindowKeypoints& candidate, const KeypointOptions& options)
{
  WindowMatch out;
  if (query.descriptors.rows < options.min_inliers || candidate.descriptors.rows < options.min_inliers)
    return out;
  std::vector<cv::DMatch> pairs;
  cv::BFMatcher(cv::NORM_HAMMING, /*crossCheck=*/true).match(query.descriptors, candidate.descriptors, pairs);
  if (static_cast<int>(pairs.size()) < options.min_inliers)
    return out;
  std::vector<cv::Point2f> from, to;
  for (const cv::DMatch& m : pairs)
  {
    from.push_back(query.keypoints[static_cast<std::size_t>(m.queryIdx)].pt);
    to.push_back(candidate.keypoints[static_cast<std::size_t>(m.trainIdx)].pt);
  }
  std::vector<uchar> inlier;
  const cv::Mat M = cv::estimateAffinePartial2D(from, to, inlier, cv::RANSAC, options.ransac_px, 2000, 0.99);
  if (M.empty())
    return out;
  const double a = M.at<double>(0, 0), b = M.at<double>(1, 0);
  int inliers = 0;
  for (uchar k : inlier)
    inliers += k != 0;
  if (std::abs(std::hypot(a, b) - 1.0) > options.max_scale_error || inliers < options.min_inliers)
    return out;
  // Pixels are (p + half_extent) / resolution in both windows: p_c = R p_q + t with t from the pixel shift.
  const double theta = std::atan2(b, a), c = std::cos(theta), s = std::sin(theta), h = options.half_extent;
  out.matched = true;
  out.similarity = inliers;
  out.fit = { options.resolution * M.at<double>(0, 2) + (c * h - s * h) - h,
              options.resolution * M.at<double>(1, 2) + (s * h + c * h) - h, theta };
  return out;
}

}  // namespace locale_import
