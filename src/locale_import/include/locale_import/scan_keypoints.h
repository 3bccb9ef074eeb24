/**
 * @file scan_keypoints.h
 * @brief Places recognised by keypoints of the laser's echoes, verified geometrically: each window of a
 * drive drawn as an image of its scans' end points (in the frame of its centre scan), ORB keypoints and
 * descriptors on it (OpenCV), and two windows matched by their descriptors, then a rigid fit found by
 * RANSAC over the matched keypoints: the inliers are the evidence. In the spirit of FLIRT (Tipaldi and
 * Arras, interest points of 2-D range data with geometric verification): corners, door frames and wall
 * ends are distinctive where a whole corridor is not, and a fit of many of them at once rarely happens
 * by chance between two places. Free of ROS.
 */
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include <vector>

#include "locale_import/carmen_log.h"
#include "locale_import/revisits.h"

namespace locale_import
{
struct KeypointOptions
{
  double resolution = 0.05;      ///< m a pixel of the end-point image
  double half_extent = 10.0;     ///< m from the window's centre to the image's edges (a 20 m square)
  double range_limit = 10.0;     ///< m: echoes at or beyond it (and no-return beams) are not drawn
  double blur_px = 2.0;          ///< Gaussian sigma, pixels: the points become strokes with gradients
  int features = 500;            ///< ORB keypoints a window keeps at most
  double ransac_px = 3.0;        ///< pixels an inlier may lie off the fit (3: 0.15 m)
  int min_inliers = 8;           ///< fewer: no match
  double max_scale_error = 0.08; ///< the fit is a similarity; one that scales by more is no rigid motion
  /// @throws std::invalid_argument naming the first option out of range.
  void validate() const;
};

/// A window's keypoints and their ORB descriptors (one row each).
struct WindowKeypoints
{
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
};

/// The end points of the window's scans (beams with a return short of range_limit) in the frame of its
/// centre scan's laser, from the log's laser poses.
std::vector<Vec2> windowEndpoints(const CarmenLog& log, const DriveWindow& window, const KeypointOptions& options);

/// The points drawn into a (2 half_extent / resolution)-pixel square image, x to the right, y down the
/// rows, blurred and stretched to 0..255; points outside are left out.
cv::Mat endpointImage(const std::vector<Vec2>& points, const KeypointOptions& options);

/// ORB keypoints and descriptors of an end-point image.
WindowKeypoints describeEndpoints(const cv::Mat& image, const KeypointOptions& options);

/**
 * @brief The query's keypoints matched to the candidate's (mutual nearest descriptors, Hamming), a
 * similarity fit of the matched positions by RANSAC: matched when it has at least min_inliers inliers and
 * scales by at most max_scale_error; similarity: the inliers; fit: the query window's frame in the
 * candidate window's frame (revisits.h's WindowMatch).
 */
WindowMatch matchKeypoints(const WindowKeypoints& query, const WindowKeypoints& candidate,
                           const KeypointOptions& options);

}  // namespace locale_import
