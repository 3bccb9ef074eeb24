#include "locale_topology/belief_filter.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace locale_topology
{
namespace
{
void normalise(std::vector<double>& p, const char* what)
{
  double sum = 0.0;
  for (double v : p)
  {
    if (!(v >= 0.0) || !std::isfinite(v))
      throw std::invalid_argument(std::string(what) + " must be finite and >= 0");
    sum += v;
  }
  if (!(sum > 0.0))
    throw std::invalid_argument(std::string(what) + " must not all be 0");
  for (double& v : p)
    v /= sum;
}

bool finiteNonNegative(double v)
{
  return std::isfinite(v) && v >= 0.0;
}


void validate(const MotionModel& model)
{
  if (!(model.sigma_m > 0.0) || !std::isfinite(model.sigma_m) || !finiteNonNegative(model.sigma_per_metre) ||
      !finiteNonNegative(model.room_depth_m) || !(model.adjacency_share >= 0.0 && model.adjacency_share < 1.0) ||
      !(model.uniform_floor >= 0.0 && model.uniform_floor < 1.0))
    throw std::invalid_argument("motion model: sigma_m > 0, sigma_per_metre and room_depth_m >= 0, "
                                "adjacency_share and uniform_floor within [0, 1) are required");
}
}  // namespace

BeliefFilter::BeliefFilter(const LocaleDatabase& db, const MotionModel& model) : model_(model)
{
  if (db.locales().empty())
    throw std::invalid_argument("a belief filter needs at least one locale");
  validate(model);
  for (const Locale& l : db.locales())
  {
    double x = l.frame.x, y = l.frame.y;
    if (l.type == LocaleType::kRoom)
    {  // the frame's y axis points into the room
      x += -std::sin(l.frame.theta) * model.room_depth_m;
      y += std::cos(l.frame.theta) * model.room_depth_m;
    }
    positions_.emplace_back(x, y);
    std::vector<int> n;
    for (const std::string& id : db.neighbours(l.id))
      n.push_back(db.indexOf(id));
    neighbours_.push_back(n);
  }
  reset();
}

void BeliefFilter::seedNear(double x, double y, double sigma_m)
{
  if (!std::isfinite(x) || !std::isfinite(y) || !(sigma_m > 0.0) || !std::isfinite(sigma_m))
    throw std::invalid_argument("a seed position needs finite x and y and a sigma > 0 m");
  std::vector<double> squared;
  for (const auto& [px, py] : positions_)
    squared.push_back((px - x) * (px - x) + (py - y) * (py - y));
  // Relative to the nearest locale, so that a position far from all of them does not underflow to 0.
  const double nearest = *std::min_element(squared.begin(), squared.end());
  std::vector<double> belief;
  for (double d2 : squared)
    belief.push_back(std::exp(-(d2 - nearest) / (2.0 * sigma_m * sigma_m)));
  setBelief(std::move(belief));
  robot_positions_.clear();
}

void BeliefFilter::setMotionModel(const MotionModel& model)
{
  validate(model);
  if (model.room_depth_m != model_.room_depth_m)
    throw std::invalid_argument("motion model: room_depth_m places the rooms and is fixed at construction");
  model_ = model;
}

void BeliefFilter::reset()
{
  belief_.assign(positions_.size(), 1.0 / positions_.size());
  robot_positions_.clear();
}

void BeliefFilter::setRobotPositions(std::vector<std::pair<double, double>> positions)
{
  if (!positions.empty() && positions.size() != positions_.size())
    throw std::invalid_argument("robot positions for " + std::to_string(positions.size()) + " of " +
                                std::to_string(positions_.size()) + " locales");
  for (const auto& p : positions)
    if (!std::isfinite(p.first) || !std::isfinite(p.second))
      throw std::invalid_argument("a robot position must be finite");
  robot_positions_ = std::move(positions);
}

void BeliefFilter::setBelief(std::vector<double> belief)
{
  if (belief.size() != positions_.size())
    throw std::invalid_argument("a belief of " + std::to_string(belief.size()) + " values for " +
                                std::to_string(positions_.size()) + " locales");
  normalise(belief, "belief values");
  belief_ = std::move(belief);
}

void BeliefFilter::predict(double dx, double dy)
{
  if (!std::isfinite(dx) || !std::isfinite(dy))
    throw std::invalid_argument("a displacement must be finite");
  const size_t n = positions_.size();
  const auto& from = robot_positions_.empty() ? positions_ : robot_positions_;
  const double sigma = model_.sigma_m + model_.sigma_per_metre * std::hypot(dx, dy);
  std::vector<double> moved(n, 0.0);
  for (size_t i = 0; i < n; ++i)
  {
    if (belief_[i] <= 0.0)
      continue;
    const double tx = from[i].first + dx, ty = from[i].second + dy;
    std::vector<double> w(n);
    double total = 0.0;
    for (size_t j = 0; j < n; ++j)
    {
      const double ex = positions_[j].first - tx, ey = positions_[j].second - ty;
      total += w[j] = std::exp(-(ex * ex + ey * ey) / (2.0 * sigma * sigma));
    }
    if (!(total > 0.0))  // the displacement leads far from every locale: stay spread
    {
      std::fill(w.begin(), w.end(), 1.0);
      total = static_cast<double>(n);
    }
    for (size_t j = 0; j < n; ++j)
      moved[j] += belief_[i] * w[j] / total;
  }
  std::vector<double> shared = moved;
  for (size_t i = 0; i < n; ++i)
  {
    if (neighbours_[i].empty())
      continue;
    const double give = model_.adjacency_share * moved[i];
    shared[i] -= give;
    for (int j : neighbours_[i])
      shared[j] += give / neighbours_[i].size();
  }
  for (double& v : shared)
    v = (1.0 - model_.uniform_floor) * v + model_.uniform_floor / n;
  normalise(shared, "belief values");
  belief_ = std::move(shared);
  robot_positions_.clear();  // the mass now stands for the locales it moved to
}

const std::vector<double>& BeliefFilter::update(const std::vector<double>& likelihood)
{
  if (likelihood.size() != positions_.size())
    throw std::invalid_argument("a likelihood of " + std::to_string(likelihood.size()) + " values for " +
                                std::to_string(positions_.size()) + " locales");
  std::vector<double> l = likelihood;
  normalise(l, "likelihoods");  // checks them; the scale does not matter
  std::vector<double> posterior(l.size());
  double sum = 0.0;
  for (size_t i = 0; i < l.size(); ++i)
    sum += posterior[i] = belief_[i] * l[i];
  if (!(sum > 0.0))
    posterior = l;  // the belief ruled out everything the observation allows: trust the observation
  normalise(posterior, "posterior values");
  belief_ = std::move(posterior);
  return belief_;
}

BeliefFilter::PositionEstimate BeliefFilter::positionEstimate(double floor_sigma_m) const
{
  if (!(floor_sigma_m >= 0.0) || !std::isfinite(floor_sigma_m))
    throw std::invalid_argument("a position's floor sigma must be >= 0 m and finite");
  const auto& at = robot_positions_.empty() ? positions_ : robot_positions_;
  PositionEstimate e;
  for (size_t i = 0; i < at.size(); ++i)
  {
    e.x += belief_[i] * at[i].first;
    e.y += belief_[i] * at[i].second;
  }
  for (size_t i = 0; i < at.size(); ++i)
  {
    const double dx = at[i].first - e.x, dy = at[i].second - e.y;
    e.cov_xx += belief_[i] * dx * dx;
    e.cov_xy += belief_[i] * dx * dy;
    e.cov_yy += belief_[i] * dy * dy;
  }
  e.cov_xx += floor_sigma_m * floor_sigma_m;
  e.cov_yy += floor_sigma_m * floor_sigma_m;
  return e;
}

int BeliefFilter::mostLikely() const
{
  return static_cast<int>(std::max_element(belief_.begin(), belief_.end()) - belief_.begin());
}

double normalisedEntropy(const std::vector<double>& belief)
{
  if (belief.size() < 2)
    return 1.0;
  double h = 0.0;
  for (double p : belief)
    if (p > 0.0)
      h -= p * std::log(p);
  return h / std::log(static_cast<double>(belief.size()));
}

}  // namespace locale_topology
