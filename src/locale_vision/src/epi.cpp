#include "locale_vision/epi.h"

#include <algorithm>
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

namespace
{
/// Least squares y = a + b x; returns false if x does not vary. rms gets the residual's RMS.
bool fitLine(const std::vector<double>& x, const std::vector<double>& y, double* a, double* b, double* rms)
{
  const size_t n = x.size();
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t i = 0; i < n; ++i)
  {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  const double denom = n * sxx - sx * sx;
  if (!(denom > 1e-12))
    return false;
  *b = (n * sxy - sx * sy) / denom;
  *a = (sy - *b * sx) / n;
  double e2 = 0;
  for (size_t i = 0; i < n; ++i)
    e2 += std::pow(y[i] - (*a + *b * x[i]), 2);
  *rms = std::sqrt(e2 / n);
  return true;
}

/**
 * Continues each trace that reached the previous row with this row's nearest edge of the same
 * polarity, near the trace's position predicted from its own velocity (`position` maps a column of
 * a row to the coordinate the traces move in); other edges start traces. @return the traces that
 * reached this row.
 */
template <class Position>
std::vector<int> linkEdges(const std::vector<EdgePoint>& edges, int index, const LmvOptions& o,
                           std::vector<Trace>* traces, const std::vector<int>& active, Position position)
{
  std::vector<int> next_active;
  std::vector<bool> taken(traces->size(), false);
  for (const EdgePoint& e : edges)
  {
    const double here = position(e.column, index);
    int best = -1;
    double best_distance = 1e9;
    for (int t : active)
    {
      const Trace& trace = (*traces)[t];
      if (taken[t] || trace.polarity != e.polarity)
        continue;
      const size_t n = trace.rows.size();
      const double last = position(trace.columns[n - 1], trace.rows[n - 1]);
      const double predicted = n >= 2 ? 2 * last - position(trace.columns[n - 2], trace.rows[n - 2]) : last;
      const double d = std::abs(predicted - here);
      if (d <= (n >= 2 ? o.link_radius : o.first_link_radius) && d < best_distance)
      {
        best = t;
        best_distance = d;
      }
    }
    if (best < 0)
    {
      traces->push_back(Trace{ { index }, { static_cast<double>(e.column) }, e.polarity, false });
      taken.push_back(true);
      next_active.push_back(static_cast<int>(traces->size()) - 1);
    }
    else
    {
      (*traces)[best].rows.push_back(index);
      (*traces)[best].columns.push_back(e.column);
      taken[best] = true;
      next_active.push_back(best);
    }
  }
  return next_active;
}
}  // namespace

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

  // Link this row's edges to the traces that reached the previous row, in derotated coordinates.
  active_ = linkEdges(detectEdges(row, options_.edge_threshold), index, options_, &traces_, active_,
                      [this](double column, int row_index) { return derotated(column, row_index); });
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
    std::vector<double> lateral(n), column(n);
    for (size_t i = 0; i < n; ++i)
    {
      lateral[i] = travelled_[trace.rows[i]];
      column[i] = derotated(trace.columns[i], trace.rows[i]);
    }
    double a, b, rms;
    if (!fitLine(lateral, column, &a, &b, &rms))
    {
      ++stats_.rejected_short;  // no lateral motion across the trace
      continue;
    }
    ++stats_.traces_fitted;
    if (rms > options_.max_fit_rms)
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

namespace locale_vision
{
namespace
{
/// Least squares y = a + b (x - x0) + c (x - x0)^2: the value a and slope b at x0.
bool fitQuadratic(const std::vector<double>& x, const std::vector<double>& y, double x0, double* value, double* slope)
{
  const size_t n = x.size();
  if (n < 3)
    return false;
  double m[3][4] = {};
  for (size_t i = 0; i < n; ++i)
  {
    const double d = x[i] - x0, p[3] = { 1.0, d, d * d };
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
        m[r][c] += p[r] * p[c];
      m[r][3] += p[r] * y[i];
    }
  }
  for (int col = 0; col < 3; ++col)  // Gauss-Jordan with partial pivoting on the 3x3 normal equations
  {
    int pivot = col;
    for (int r = col + 1; r < 3; ++r)
      if (std::abs(m[r][col]) > std::abs(m[pivot][col]))
        pivot = r;
    if (std::abs(m[pivot][col]) < 1e-12)
      return false;
    for (int c = 0; c < 4; ++c)
      std::swap(m[col][c], m[pivot][c]);
    for (int r = 0; r < 3; ++r)
      if (r != col)
      {
        const double k = m[r][col] / m[col][col];
        for (int c = 0; c < 4; ++c)
          m[r][c] -= k * m[col][c];
      }
  }
  *value = m[0][3] / m[0][0];
  *slope = m[1][3] / m[1][1];
  return true;
}
}  // namespace

void FmvOptions::validate() const
{
  tracking.validate();
  if (!(max_misalignment > 0.0 && max_misalignment < M_PI / 4))
    throw std::invalid_argument("FMV option max_misalignment must be within (0, pi/4)");
  if (!(max_hyperbola_rms > 0.0) || !(min_offset >= 0.0))
    throw std::invalid_argument("FMV options max_hyperbola_rms must be > 0 and min_offset >= 0");
}

ForwardMotionEpi::ForwardMotionEpi(const CameraModel& camera, const FmvOptions& options)
  : camera_(camera), options_(options), centre_(std::nan(""))
{
  options_.validate();
}

void ForwardMotionEpi::reset()
{
  rows_.clear();
  times_.clear();
  speeds_.clear();
  travelled_.clear();
  traces_.clear();
  active_.clear();
}

std::vector<LocatedPoint> ForwardMotionEpi::addRow(double time, const std::vector<float>& row, double forward_speed,
                                                   double heading)
{
  if (static_cast<int>(row.size()) != camera_.width)
    throw std::invalid_argument("EPI row of " + std::to_string(row.size()) + " pixels, the camera has " +
                                std::to_string(camera_.width));
  const LmvOptions& o = options_.tracking;
  // FMV needs pure forward translation: a turn or a stop starts afresh.
  if (!times_.empty() && time > times_.back() &&
      std::abs(std::remainder(heading - heading0_, 2 * M_PI)) / (time - times_.front() + 1e-9) > o.max_turn_rate)
  {
    ++stats_.resets_turning;
    reset();
  }
  if (forward_speed < o.min_speed)
  {
    stats_.resets_slow += !rows_.empty();
    reset();
    return {};
  }
  const int index = static_cast<int>(rows_.size());
  if (index == 0)
  {
    heading0_ = heading;
    travelled_.push_back(0.0);
  }
  else
    travelled_.push_back(travelled_.back() + 0.5 * (forward_speed + speeds_.back()) * (time - times_.back()));
  rows_.push_back(row);
  times_.push_back(time);
  speeds_.push_back(forward_speed);
  ++stats_.rows_added;

  // Link as LMV does, in image columns (FMV's traces are hyperbolas about the centre of expansion).
  active_ = linkEdges(detectEdges(row, o.edge_threshold), index, o, &traces_, active_,
                      [](double column, int) { return column; });
  if (static_cast<int>(rows_.size()) < o.window_rows)
    return {};
  std::vector<LocatedPoint> points = fitWindow();
  last_traces_ = traces_;
  reset();
  return points;
}

std::vector<LocatedPoint> ForwardMotionEpi::fitWindow()
{
  const LmvOptions& o = options_.tracking;
  // 1. The centre of expansion from each long trace's R and R' at two distances (its two halves).
  std::vector<double> estimates;
  std::vector<Trace*> candidates;
  for (Trace& trace : traces_)
  {
    if (static_cast<int>(trace.rows.size()) < o.min_trace_rows)
    {
      ++stats_.rejected_short;
      continue;
    }
    candidates.push_back(&trace);
    const size_t n = trace.rows.size(), half = n / 2;
    std::vector<double> s0, r0, s1, r1;
    for (size_t i = 0; i < n; ++i)
    {
      (i < half ? s0 : s1).push_back(travelled_[trace.rows[i]]);
      (i < half ? r0 : r1).push_back(trace.columns[i] + 0.5);  // R: pixels from the image's left end
    }
    // R and R' at each half's middle from a local quadratic: the trace is a hyperbola, and a straight
    // fit to a curve biases both.
    double R0, b0, R1, b1;
    const double t0 = (s0.front() + s0.back()) / 2, t1 = (s1.front() + s1.back()) / 2;
    if (!fitQuadratic(s0, r0, t0, &R0, &b0) || !fitQuadratic(s1, r1, t1, &R1, &b1))
      continue;
    if (std::abs(b0 - b1) < 1e-6)
      continue;  // no acceleration: far or at the centre of expansion
    estimates.push_back((b0 * R1 - b1 * R0 + b1 * b0 * (t1 - t0)) / (b0 - b1));
  }
  std::vector<LocatedPoint> points;
  if (estimates.empty())
    return points;
  std::nth_element(estimates.begin(), estimates.begin() + estimates.size() / 2, estimates.end());
  // The two-time estimates are noisy (R' of integer columns): refine their median to the centre for
  // which all traces together are best hyperbolas, 1/(R - C) linear in s.
  auto misfit = [&](double centre) {
    double total = 0.0;
    for (const Trace* trace : candidates)
    {
      std::vector<double> s, inverse;
      for (size_t i = 0; i < trace->rows.size(); ++i)
      {
        const double r = trace->columns[i] + 0.5 - centre;
        if (std::abs(r) < options_.min_offset)
          return 1e18;
        s.push_back(travelled_[trace->rows[i]]);
        inverse.push_back(1.0 / r);
      }
      double a, b, rms;
      if (!fitLine(s, inverse, &a, &b, &rms))
        continue;
      for (size_t i = 0; i < s.size(); ++i)
        total += std::pow(trace->columns[i] + 0.5 - centre - 1.0 / (a + b * s[i]), 2);
    }
    return total;
  };
  double centre = estimates[estimates.size() / 2], best = misfit(centre);
  for (double step : { 1.0, 0.25, 0.05 })
    for (bool improved = true; improved;)
    {
      improved = false;
      for (double candidate : { centre - step, centre + step })
      {
        const double m = misfit(candidate);
        if (m < best && std::abs(candidate - estimates[estimates.size() / 2]) <= 10.0)
        {
          best = m;
          centre = candidate;
          improved = true;
        }
      }
    }
  const double c = centre - camera_.width / 2.0;  // centre of view to centre of expansion
  if (std::abs(std::atan(c / camera_.focal)) > options_.max_misalignment)
  {
    stats_.rejected_direction += static_cast<long>(candidates.size());
    return points;
  }
  centre_ = centre;
  const double f2 = std::hypot(c, camera_.focal);

  // 2. Each trace as a hyperbola: 1/r = a + b s with r = R - C_E; y2 = -(a + b s) / b.
  for (Trace* trace : candidates)
  {
    std::vector<double> s, inverse;
    bool usable = true;
    for (size_t i = 0; i < trace->rows.size(); ++i)
    {
      const double r = trace->columns[i] + 0.5 - centre;
      if (std::abs(r) < options_.min_offset)
        usable = false;
      s.push_back(travelled_[trace->rows[i]]);
      inverse.push_back(1.0 / r);
    }
    double a, b, rms;
    ++stats_.traces_fitted;
    if (!usable || !fitLine(s, inverse, &a, &b, &rms))
    {
      ++stats_.rejected_far;
      continue;
    }
    // The fit's residual, in pixels.
    double e2 = 0;
    for (size_t i = 0; i < s.size(); ++i)
      e2 += std::pow(trace->columns[i] + 0.5 - centre - 1.0 / (a + b * s[i]), 2);
    if (std::sqrt(e2 / s.size()) > options_.max_hyperbola_rms)
    {
      ++stats_.rejected_not_straight;
      continue;
    }
    const double s_last = s.back();
    const double y2 = -(a + b * s_last) / b;
    if (!(y2 > 0.0))
    {
      ++stats_.rejected_direction;
      continue;
    }
    const double r = 1.0 / (a + b * s_last);
    const double y = y2 + c * r * y2 / (f2 * f2);
    const double x2 = r * y2 / f2;
    const double x = std::copysign(std::sqrt(std::max(0.0, x2 * x2 - (y - y2) * (y - y2))), r);
    if (y > o.max_depth)
    {
      ++stats_.rejected_far;
      continue;
    }
    if (y < o.min_depth)
    {
      ++stats_.rejected_near;
      continue;
    }
    // x grows to the right in the image; the camera frame's lateral axis points left.
    points.push_back(LocatedPoint{ y, -x, times_[trace->rows.back()], trace->rows.back() });
    trace->used = true;
    ++stats_.points_located;
  }
  return points;
}

}  // namespace locale_vision
