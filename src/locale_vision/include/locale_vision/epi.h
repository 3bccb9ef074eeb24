/**
 * @file epi.h
 * @brief Motion vision on epipolar-plane images (thesis sections 3.2.3 and 3.2.4): one-dimensional
 * rows from camera images, edge traces through the EPI, and the located points they give.
 *
 * Free of ROS. The camera is one-dimensional: P pixels, focal ratio f = P / (2 tan(phi / 2)).
 * Points come out in the camera frame (REP-103 body axes): x along the optical axis (depth),
 * y to the camera's left.
 */
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

namespace locale_vision
{
struct CameraModel
{
  int width = 256;         ///< P, pixels
  double focal = 246.0;    ///< f, pixels
  /// @throws std::invalid_argument for a width below 3 or a field of view outside (0, pi).
  static CameraModel fromFieldOfView(int width, double field_of_view);
  /// Image coordinate r of column u: pixels right of the centre of view.
  double offset(double column) const { return column + 0.5 - width / 2.0; }
};

/**
 * @brief The mean of the middle `rows` scanlines of a mono8 image: one row of the EPI
 * (arithmetic averaging, as on ROME: it keeps strong vertical edges and suppresses noise).
 * @throws std::invalid_argument for a size that does not match.
 */
std::vector<float> averageScanlines(const uint8_t* pixels, int width, int height, int step, int rows);

/// An edge of one EPI row after the Prewitt operator, thresholding and thinning.
struct EdgePoint
{
  int column = 0;
  int polarity = 0;       ///< +1 dark to bright (left to right), -1 bright to dark
  float strength = 0.0f;  ///< |gradient|
};

/**
 * @brief 1 x 3 Prewitt operator [-1 0 1] along the row, threshold on |gradient|, thinning to the
 * local maxima of |gradient| among same-polarity neighbours: one-pixel edges.
 */
std::vector<EdgePoint> detectEdges(const std::vector<float>& row, float threshold);

/// A point located by motion vision, in the camera frame at `time`.
struct LocatedPoint
{
  double depth = 0.0;    ///< m along the optical axis
  double lateral = 0.0;  ///< m to the camera's left
  double time = 0.0;     ///< s: the EPI row the point refers to
  int row = 0;           ///< that row's index in the EPI (see rowTimes)
};

struct LmvOptions
{
  int scanline_rows = 8;          ///< middle scanlines averaged into an EPI row
  float edge_threshold = 10.0f;   ///< |gradient| in grey levels (Prewitt over two pixels)
  int window_rows = 20;           ///< EPI rows per window; traces are fitted when a window is full
  int min_trace_rows = 8;         ///< shorter traces are rejected
  int link_radius = 3;            ///< pixels from a trace's predicted position (its own velocity) an edge may lie
  int first_link_radius = 8;      ///< pixels a trace of one point may move to its second
  double max_fit_rms = 0.8;       ///< pixels: traces that are not straight lines are rejected
  double min_speed = 0.05;        ///< m/s lateral: slower and the EPI restarts
  double max_turn_rate = 0.3;     ///< rad/s: faster turns restart the EPI (slower ones are derotated)
  /// Fraction by which the speed may change within a window. Depth comes from the distance travelled,
  /// so this only guards the tracking; measured on the default world, 1.0 gave 20% more points at
  /// higher accuracy (93% within 0.4 m of a surface) than 0.5.
  double max_speed_change = 1.0;
  double min_depth = 0.3;         ///< m
  double max_depth = 6.0;         ///< m: near-vertical traces (far points) are rejected; measured: beyond 6 m
                                  ///< fewer than 85% of points land within 0.4 m of a surface
  /// @throws std::invalid_argument naming the field.
  void validate() const;
};

/// What happened to the rows and traces so far.
struct MotionVisionStats
{
  long rows_added = 0;
  long resets_turning = 0, resets_slow = 0, resets_speed_change = 0;
  long traces_fitted = 0;
  long rejected_short = 0, rejected_not_straight = 0, rejected_direction = 0, rejected_far = 0,
       rejected_near = 0;
  long points_located = 0;
};

/// One trace through the EPI (for fitting and for the debug image).
struct Trace
{
  std::vector<int> rows;
  std::vector<double> columns;
  int polarity = 0;
  bool used = false;  ///< gave a located point
};

/**
 * @brief Lateral-motion vision for a side-looking camera moving straight at near-constant speed.
 *
 * Rows are added with the camera's lateral velocity (m/s along its own +y, i.e. to its left) and its
 * heading (rad, from odometry). The EPI is parametrised by the lateral distance s travelled rather
 * than by time: r = -f (y0 - s) / depth, so depth = f / (dr/ds), which is the thesis's
 * y = f v / (dr/dt) when v is constant and stays right when it is not quite. Columns are derotated
 * by the heading change since the window began, so gentle turns do not bend the traces. When a
 * window is full its traces are fitted, and each straight, long enough trace moving the right way
 * gives a point.
 */
class LateralMotionEpi
{
public:
  explicit LateralMotionEpi(const CameraModel& camera, const LmvOptions& options = LmvOptions());

  /// @return the points located by a window this row completed (usually none).
  std::vector<LocatedPoint> addRow(double time, const std::vector<float>& row, double lateral_velocity,
                                   double heading);
  void reset();

  const MotionVisionStats& stats() const { return stats_; }
  const CameraModel& camera() const { return camera_; }
  /// The current window, for debug images: its rows, their times, and its traces so far.
  const std::vector<std::vector<float>>& rows() const { return rows_; }
  const std::vector<double>& rowTimes() const { return times_; }
  const std::vector<Trace>& traces() const { return traces_; }
  /// The traces of the last completed window, each marked used or abandoned.
  const std::vector<Trace>& lastWindowTraces() const { return last_traces_; }

private:
  std::vector<LocatedPoint> fitWindow();

  CameraModel camera_;
  LmvOptions options_;
  MotionVisionStats stats_;
  std::vector<std::vector<float>> rows_;
  std::vector<double> times_, speeds_;
  std::vector<double> travelled_;  // s: lateral distance since the window began, per row
  std::vector<double> turned_;     // heading change since the window began, per row
  double heading0_ = 0.0;
  /// The derotated image coordinate r of a column in row `index`.
  double derotated(double column, int index) const;
  std::vector<Trace> traces_;
  std::vector<int> active_;  // indices of traces that reached the previous row
  std::vector<Trace> last_traces_;
};

struct FmvOptions
{
  LmvOptions tracking;             ///< edges, windows, trace length, linking, motion checks
  double max_misalignment = 5.0 * M_PI / 180.0;  ///< rad: a centre of expansion further off is rejected
  double max_hyperbola_rms = 1.0;  ///< pixels: traces that are not hyperbolas are rejected
  double min_offset = 4.0;         ///< pixels from the centre of expansion: nearer, a trace hardly moves
  void validate() const;
};

/**
 * @brief Forward-motion vision (Brooks, thesis section 3.2.4) for a forward-looking camera that may
 * be misaligned from the direction of motion by a few degrees.
 *
 * Rows are added with the forward speed and the heading. The EPI is parametrised by the distance
 * travelled s. Each window, the centre of expansion C_E is estimated from every trace's R and R' at
 * two distances, C_E = (R'0 R1 - R'1 R0 + R'1 R'0 (s1 - s0)) / (R'0 - R'1), the median taken and
 * refined (within 10 pixels) to the C_E for which all traces together are best hyperbolas;
 * then each trace, a hyperbola r = f2 x2 / y2 with r = R - C_E and y2 falling by s, is fitted as a
 * line 1/r = a + b s, and gives y2, x2 and the point's (x, y) by the thesis's formulas.
 */
class ForwardMotionEpi
{
public:
  explicit ForwardMotionEpi(const CameraModel& camera, const FmvOptions& options = FmvOptions());
  std::vector<LocatedPoint> addRow(double time, const std::vector<float>& row, double forward_speed, double heading);
  void reset();
  const MotionVisionStats& stats() const { return stats_; }
  const CameraModel& camera() const { return camera_; }
  /// The last window's centre of expansion, pixels from the image's left end (NaN before one).
  double centreOfExpansion() const { return centre_; }
  const std::vector<Trace>& lastWindowTraces() const { return last_traces_; }
  const std::vector<std::vector<float>>& rows() const { return rows_; }

private:
  std::vector<LocatedPoint> fitWindow();

  CameraModel camera_;
  FmvOptions options_;
  MotionVisionStats stats_;
  std::vector<std::vector<float>> rows_;
  std::vector<double> times_, speeds_, travelled_;
  double heading0_ = 0.0;
  std::vector<Trace> traces_, last_traces_;
  std::vector<int> active_;
  double centre_;
};

}  // namespace locale_vision
