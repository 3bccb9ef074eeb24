#include "locale_vision/epi.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace locale_vision
{
CameraModel CameraModel::fromFieldOfView(int width, double field_of_view)
{
  if (width < 3)
    throw std::invalid_argument("camera width must be at least 3 pixels, got " + std::to_string(width));
  if (!(field_of_view > 0.0 && field_of_view < M_PI))
    throw std::invalid_argument("camera field of view must be within (0, pi) rad");
  return CameraModel{ width, width / (2.0 * std::tan(field_of_view / 2.0)) };
}

std::vector<float> averageScanlines(const uint8_t* pixels, int width, int height, int step, int rows)
{
  if (width < 1 || height < 1 || step < width)
    throw std::invalid_argument("image of " + std::to_string(width) + " x " + std::to_string(height) + ", step " +
                                std::to_string(step) + " is not a mono8 image");
  rows = std::max(1, std::min(rows, height));
  const int first = (height - rows) / 2;
  std::vector<float> row(width, 0.0f);
  for (int v = first; v < first + rows; ++v)
    for (int u = 0; u < width; ++u)
      row[u] += pixels[static_cast<size_t>(v) * step + u];
  for (float& x : row)
    x /= rows;
  return row;
}

std::vector<EdgePoint> detectEdges(const std::vector<float>& row, float threshold)
{
  const int n = static_cast<int>(row.size());
  std::vector<float> gradient(n, 0.0f);
  for (int u = 1; u + 1 < n; ++u)
    gradient[u] = row[u + 1] - row[u - 1];  // Prewitt [-1 0 1]
  std::vector<EdgePoint> edges;
  for (int u = 1; u + 1 < n; ++u)
  {
    const float g = gradient[u], a = std::abs(g);
    if (a < threshold)
      continue;
    // Thinning: keep the strongest pixel of a run of same-polarity gradient; ties go left.
    const bool left_weaker = !(gradient[u - 1] * g > 0 && std::abs(gradient[u - 1]) >= a);
    const bool right_weaker = !(gradient[u + 1] * g > 0 && std::abs(gradient[u + 1]) > a);
    if (left_weaker && right_weaker)
      edges.push_back(EdgePoint{ u, g > 0 ? 1 : -1, a });
  }
  return edges;
}

void LmvOptions::validate() const
{
  auto require = [](bool ok, const char* what) {
    if (!ok)
      throw std::invalid_argument(std::string("LMV option ") + what);
  };
  require(scanline_rows >= 1, "scanline_rows must be >= 1");
  require(edge_threshold > 0.0f, "edge_threshold must be > 0");
  require(window_rows >= 3, "window_rows must be >= 3");
  require(min_trace_rows >= 3 && min_trace_rows <= window_rows, "min_trace_rows must be within 3..window_rows");
  require(link_radius >= 1, "link_radius must be >= 1");
  require(first_link_radius >= link_radius, "first_link_radius must be >= link_radius");
  require(max_fit_rms > 0.0, "max_fit_rms must be > 0");
  require(min_speed > 0.0, "min_speed must be > 0");
  require(max_turn_rate > 0.0, "max_turn_rate must be > 0");
  require(max_speed_change > 0.0, "max_speed_change must be > 0");
  require(max_depth > min_depth && min_depth > 0.0, "needs 0 < min_depth < max_depth");
}

LateralMotionEpi::LateralMotionEpi(const CameraModel& camera, const LmvOptions& options)
  : camera_(camera), options_(options)
{
  options_.validate();
}

void LateralMotionEpi::reset()
{
  rows_.clear();
  times_.clear();
  speeds_.clear();
  travelled_.clear();
  turned_.clear();
  traces_.clear();
  active_.clear();
}

double LateralMotionEpi::derotated(double column, int index) const
{
  // The camera turned left by turned_[index]: a fixed direction now appears that much further right.
  return camera_.focal * std::tan(std::atan(camera_.offset(column) / camera_.focal) - turned_[index]);
}

std::vector<LocatedPoint> LateralMotionEpi::addRow(double time, const std::vector<float>& row, double lateral_velocity,
                                                   double heading)
{
  if (static_cast<int>(row.size()) != camera_.width)
    throw std::invalid_argument("EPI row of " + std::to_string(row.size()) + " pixels, the camera has " +
                                std::to_string(camera_.width));
  double turn_rate = 0.0;
  if (!times_.empty() && time > times_.back())
    turn_rate = std::remainder(heading - (turned_.back() + heading0_), 2 * M_PI) / (time - times_.back());
  // LMV needs straight, near-constant motion: anything else starts the EPI afresh.
  if (std::abs(turn_rate) > options_.max_turn_rate)
  {
    stats_.resets_turning += !rows_.empty();
    reset();
    return {};
  }
  if (std::abs(lateral_velocity) < options_.min_speed)
  {
    stats_.resets_slow += !rows_.empty();
    reset();
    return {};
  }
  if (!speeds_.empty() &&
      std::abs(lateral_velocity - speeds_.front()) > options_.max_speed_change * std::abs(speeds_.front()))
  {
    ++stats_.resets_speed_change;
    reset();
  }
  const int index = static_cast<int>(rows_.size());
  if (index == 0)
  {
    heading0_ = heading;
    travelled_.push_back(0.0);
    turned_.push_back(0.0);
  }
  else
  {
    const double dt = time - times_.back();
    travelled_.push_back(travelled_.back() + 0.5 * (lateral_velocity + speeds_.back()) * dt);
    turned_.push_back(std::remainder(heading - heading0_, 2 * M_PI));
  }
  rows_.push_back(row);
  times_.push_back(time);
  speeds_.push_back(lateral_velocity);
  ++stats_.rows_added;

  // Link this row's edges to the traces that reached the previous row: nearest, same polarity.
  std::vector<int> next_active;
  std::vector<bool> taken(traces_.size(), false);
  for (const EdgePoint& e : detectEdges(row, options_.edge_threshold))
  {
    int best = -1;
    double best_distance = 1e9;
    const double r = derotated(e.column, index);
    for (int t : active_)
    {
      const Trace& trace = traces_[t];
      if (taken[t] || trace.polarity != e.polarity)
        continue;
      // Predict from the trace's own velocity once it has one: near points move many pixels a row.
      const size_t n = trace.rows.size();
      const double last = derotated(trace.columns[n - 1], trace.rows[n - 1]);
      const double predicted = n >= 2 ? 2 * last - derotated(trace.columns[n - 2], trace.rows[n - 2]) : last;
      const double radius = n >= 2 ? options_.link_radius : options_.first_link_radius;
      const double d = std::abs(predicted - r);
      if (d <= radius && d < best_distance)
      {
        best = t;
        best_distance = d;
      }
    }
    if (best < 0)
    {
      traces_.push_back(Trace{ { index }, { static_cast<double>(e.column) }, e.polarity, false });
      taken.push_back(true);
      next_active.push_back(static_cast<int>(traces_.size()) - 1);
    }
    else
    {
      traces_[best].rows.push_back(index);
      traces_[best].columns.push_back(e.column);
      taken[best] = true;
      next_active.push_back(best);
    }
  }
  active_ = next_active;
  if (static_cast<int>(rows_.size()) < options_.window_rows)
    return {};
  std::vector<LocatedPoint> points = fitWindow();
  last_traces_ = traces_;
  reset();
  return points;
}

std::vector<LocatedPoint> LateralMotionEpi::fitWindow()
{
  std::vector<LocatedPoint> points;
  for (Trace& trace : traces_)
  {
    const size_t n = trace.rows.size();
    if (static_cast<int>(n) < options_.min_trace_rows)
    {
      ++stats_.rejected_short;
      continue;
    }
    // Least squares r = a + b s over the trace's rows (r derotated, s the lateral distance).
    double ss = 0, sr = 0, sss = 0, ssr = 0;
    for (size_t i = 0; i < n; ++i)
    {
      const double x = travelled_[trace.rows[i]], r = derotated(trace.columns[i], trace.rows[i]);
      ss += x;
      sr += r;
      sss += x * x;
      ssr += x * r;
    }
    const double denom = n * sss - ss * ss;
    if (!(denom > 1e-12))
    {
      ++stats_.rejected_short;  // no lateral motion across the trace
      continue;
    }
    const double b = (n * ssr - ss * sr) / denom, a = (sr - b * ss) / n;
    double residual = 0.0;
    for (size_t i = 0; i < n; ++i)
    {
      const double e = derotated(trace.columns[i], trace.rows[i]) - (a + b * travelled_[trace.rows[i]]);
      residual += e * e;
    }
    ++stats_.traces_fitted;
    if (std::sqrt(residual / n) > options_.max_fit_rms)
    {
      ++stats_.rejected_not_straight;
      continue;
    }
    // A camera moving to its left by s sees a still point move right: dr/ds = f / depth, whichever way it moves.
    // A near-vertical trace is a far point whatever the sign of its tiny slope.
    if (std::abs(b) < camera_.focal / options_.max_depth)
    {
      ++stats_.rejected_far;
      continue;
    }
    const double depth = camera_.focal / b;
    if (depth < 0.0)
    {
      ++stats_.rejected_direction;
      continue;
    }
    if (depth < options_.min_depth)
    {
      ++stats_.rejected_near;
      continue;
    }
    // The point in the window's first orientation, then in the camera as it was at the trace's last row.
    const int last = trace.rows.back();
    const double lateral0 = -depth * (a + b * travelled_[last]) / camera_.focal;
    const double c = std::cos(turned_[last]), s = std::sin(turned_[last]);
    points.push_back(LocatedPoint{ c * depth + s * lateral0, -s * depth + c * lateral0, times_[last], last });
    trace.used = true;
    ++stats_.points_located;
  }
  return points;
}

}  // namespace locale_vision
