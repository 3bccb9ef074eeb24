#include "locale_import/revisits.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace locale_import
{
std::vector<std::pair<std::size_t, std::size_t>> readLoopEdges(std::istream& in)
{
  std::vector<std::pair<std::size_t, std::size_t>> out;
  bool loops = false;
  std::string line;
  while (std::getline(in, line))
  {
    if (line.rfind("#", 0) == 0)
    {
      loops = line.find("LOOP EDGES") != std::string::npos;
      continue;
    }
    if (!loops || line.rfind("EDGE2 ", 0) != 0)
      continue;
    std::istringstream fields(line.substr(6));
    long long a = -1, b = -1;
    if (!(fields >> a >> b) || a < 0 || b < 0 || a == b)
      continue;  // a malformed edge names no pair
    out.emplace_back(static_cast<std::size_t>(std::min(a, b)), static_cast<std::size_t>(std::max(a, b)));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<DriveWindow> windowsAlong(const std::vector<Pose2D>& poses, double length, double step)
{
  if (!(length > 0.0) || !(step > 0.0))
    throw std::invalid_argument("windows need a length and a step > 0 m, got " + std::to_string(length) + " and " +
                                std::to_string(step));
  std::vector<double> path(poses.size(), 0.0);
  for (std::size_t k = 1; k < poses.size(); ++k)
    path[k] = path[k - 1] + std::hypot(poses[k].x - poses[k - 1].x, poses[k].y - poses[k - 1].y);
  std::vector<DriveWindow> out;
  if (poses.empty())
    return out;
  std::size_t first = 0;
  for (double start = 0.0; start + length <= path.back() + 1e-9; start += step)
  {
    while (first + 1 < poses.size() && path[first] < start)
      ++first;
    DriveWindow w;
    w.first = first;
    w.last = first;
    while (w.last + 1 < poses.size() && path[w.last + 1] <= start + length)
      ++w.last;
    const double middle = start + 0.5 * length;
    w.centre = w.first;
    for (std::size_t k = w.first; k <= w.last; ++k)
      if (std::abs(path[k] - middle) < std::abs(path[w.centre] - middle))
        w.centre = k;
    w.pose = poses[w.centre];
    w.path_at = path[w.centre];
    out.push_back(w);
  }
  return out;
}

RevisitTruth::RevisitTruth(const std::vector<DriveWindow>& windows, const std::vector<Pose2D>& poses,
                           const std::vector<std::pair<std::size_t, std::size_t>>& loop_edges, double radius)
  : same_(windows.size(), std::vector<bool>(windows.size(), false)), radius_(radius)
{
  for (const DriveWindow& w : windows)
    centres_.push_back(w.pose);
  for (const auto& [a, b] : loop_edges)
    for (std::size_t i = 0; i < windows.size(); ++i)
      if (a >= windows[i].first && a <= windows[i].last)
        for (std::size_t j = 0; j < windows.size(); ++j)
          if (b >= windows[j].first && b <= windows[j].last)
            same_[i][j] = same_[j][i] = true;
  for (std::size_t i = 0; i < windows.size(); ++i)
    for (std::size_t j = 0; j < windows.size(); ++j)
    {
      const Pose2D& centre = windows[i].pose;
      for (std::size_t k = windows[j].first; k <= windows[j].last && k < poses.size() && !same_[i][j]; ++k)
        if (std::hypot(poses[k].x - centre.x, poses[k].y - centre.y) <= radius)
          same_[i][j] = same_[j][i] = true;
    }
}

bool RevisitTruth::centresClose(std::size_t a, std::size_t b) const
{
  const Pose2D &p = centres_[a], &q = centres_[b];
  return std::hypot(p.x - q.x, p.y - q.y) <= radius_;
}

std::vector<std::size_t> candidatesOf(const std::vector<DriveWindow>& windows, std::size_t query, double gap)
{
  std::vector<std::size_t> out;
  for (std::size_t j = 0; j < windows.size(); ++j)
    if (windows[j].path_at <= windows[query].path_at - gap)
      out.push_back(j);
  return out;
}

std::vector<PrecisionRecallPoint> precisionRecall(const std::vector<RevisitAnswer>& answers)
{
  std::vector<const RevisitAnswer*> sorted;
  std::size_t revisits = 0;
  for (const RevisitAnswer& a : answers)
  {
    sorted.push_back(&a);
    revisits += a.has_revisit;
  }
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const RevisitAnswer* x, const RevisitAnswer* y) { return x->score > y->score; });
  std::vector<PrecisionRecallPoint> curve;
  std::size_t accepted = 0, right = 0;
  for (std::size_t k = 0; k < sorted.size(); ++k)
  {
    ++accepted;
    right += sorted[k]->right;
    if (k + 1 < sorted.size() && sorted[k + 1]->score == sorted[k]->score)
      continue;  // one threshold accepts all the answers of one score
    PrecisionRecallPoint p;
    p.threshold = sorted[k]->score;
    p.precision = static_cast<double>(right) / static_cast<double>(accepted);
    p.recall = revisits == 0 ? 0.0 : static_cast<double>(right) / static_cast<double>(revisits);
    curve.push_back(p);
  }
  return curve;
}

double recallAtPrecision(const std::vector<PrecisionRecallPoint>& curve, double precision)
{
  double best = 0.0;
  for (const PrecisionRecallPoint& p : curve)
    if (p.precision >= precision - 1e-12)
      best = std::max(best, p.recall);
  return best;
}

void RunOptions::validate() const
{
  if (length < 1)
    throw std::invalid_argument("a run of windows needs a length of at least 1, got " + std::to_string(length));
  if (min_agreeing < 1 || min_agreeing > length)
    throw std::invalid_argument("a run's pairs that must agree must lie in [1, " + std::to_string(length) +
                                "] (its length), got " + std::to_string(min_agreeing));
  if (!(tolerance_m >= 0.0) || !(tolerance_deg >= 0.0))
    throw std::invalid_argument("a run's tolerances must be >= 0, got " + std::to_string(tolerance_m) + " m and " +
                                std::to_string(tolerance_deg) + " degrees");
}

void standardisePerQuery(std::vector<std::vector<WindowMatch>>& matches)
{
  for (auto& row : matches)
  {
    double sum = 0.0, squares = 0.0;
    std::size_t n = 0;
    for (const WindowMatch& m : row)
      if (m.matched)
      {
        sum += m.similarity;
        squares += m.similarity * m.similarity;
        ++n;
      }
    if (n == 0)
      continue;
    const double mean = sum / static_cast<double>(n);
    const double sd = std::sqrt(std::max(0.0, squares / static_cast<double>(n) - mean * mean));
    for (WindowMatch& m : row)
      if (m.matched)
        m.similarity = sd > 0.0 ? (m.similarity - mean) / sd : 0.0;
  }
}

std::optional<double> consistentRunScore(const std::vector<std::vector<WindowMatch>>& matches,
                                         const std::vector<DriveWindow>& windows, std::size_t q, std::size_t c,
                                         const RunOptions& options)
{
  const long n = static_cast<long>(windows.size());
  const double tolerance_rad = options.tolerance_deg * M_PI / 180.0;
  std::optional<double> best;
  if (!matches[q][c].matched)
    return best;
  const Pose2D& own = matches[q][c].fit;
  for (int direction : { 1, -1 })
  {
    double sum = 0.0;
    int agreeing = 0;
    for (long u = 0; u < options.length; ++u)
    {
      const long qq = static_cast<long>(q) - u, cc = static_cast<long>(c) - direction * u;
      if (qq < 0 || cc < 0 || qq >= n || cc >= n || !matches[qq][cc].matched)
        continue;
      const WindowMatch& m = matches[qq][cc];
      // The query window q in candidate window c's frame, by way of the pair (qq, cc).
      const Pose2D carried = windows[c].pose.relative(windows[cc].pose)
                                 .compose(m.fit)
                                 .compose(windows[qq].pose.relative(windows[q].pose));
      const double turn = locale_core::normalizeAngle(carried.theta - own.theta);
      if (std::hypot(carried.x - own.x, carried.y - own.y) <= options.tolerance_m && std::abs(turn) <= tolerance_rad)
      {
        sum += m.similarity;
        ++agreeing;
      }
    }
    if (agreeing >= options.min_agreeing)
    {
      const double score = sum / static_cast<double>(options.length);
      best = best ? std::max(*best, score) : score;
    }
  }
  return best;
}

std::vector<std::vector<Vec2>> localPaths(const std::vector<DriveWindow>& windows, const std::vector<Pose2D>& poses)
{
  std::vector<std::vector<Vec2>> out(windows.size());
  for (std::size_t k = 0; k < windows.size(); ++k)
    for (std::size_t s = windows[k].first; s <= windows[k].last && s < poses.size(); ++s)
    {
      const Pose2D seen = windows[k].pose.relative(poses[s]);
      out[k].push_back({ seen.x, seen.y });
    }
  return out;
}

bool fitClaimsSamePlace(const Pose2D& fit, const std::vector<Vec2>& query_path,
                        const std::vector<Vec2>& candidate_path, double radius)
{
  for (const Vec2& p : candidate_path)  // the query's centre is the fit's position
    if (std::hypot(p.x - fit.x, p.y - fit.y) <= radius)
      return true;
  for (const Vec2& p : query_path)  // the candidate's centre is its frame's origin
  {
    const Pose2D placed = fit.compose(Pose2D{ p.x, p.y, 0.0 });
    if (std::hypot(placed.x, placed.y) <= radius)
      return true;
  }
  return false;
}

}  // namespace locale_import
