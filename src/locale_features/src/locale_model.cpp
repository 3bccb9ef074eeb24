#include "locale_features/locale_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace locale_features
{
locale_core::HimmGrid fuseVisits(const std::vector<const locale_core::HimmGrid*>& visits)
{
  if (visits.empty())
    throw std::invalid_argument("fusing visits: no visit to fuse");
  const locale_core::GridGeometry& geometry = visits.front()->geometry();
  const std::size_t cells = visits.front()->cells().size();
  std::vector<int> sum(cells, 0), seen(cells, 0);
  for (const locale_core::HimmGrid* v : visits)
  {
    if (v->geometry() != geometry)
      throw std::invalid_argument("fusing visits: grids of different geometry (" + std::to_string(v->width()) + " x " +
                                  std::to_string(v->height()) + " and " + std::to_string(geometry.width) + " x " +
                                  std::to_string(geometry.height) + ", or placed differently)");
    const std::vector<uint8_t>& c = v->cells();
    for (std::size_t k = 0; k < cells; ++k)
      if (c[k] > 0)
      {
        sum[k] += c[k];
        ++seen[k];
      }
  }
  std::vector<uint8_t> fused(cells, 0);
  for (std::size_t k = 0; k < cells; ++k)
    if (seen[k] > 0)  // rounded to the nearest, and a sensed cell stays sensed
      fused[k] = static_cast<uint8_t>(std::max(1, (2 * sum[k] + seen[k]) / (2 * seen[k])));
  locale_core::HimmGrid out(geometry);
  out.assign(fused);
  return out;
}

MapSet fuseMapSets(const std::vector<const MapSet*>& sets)
{
  if (sets.empty())
    throw std::invalid_argument("fusing map sets: no map set to fuse");
  std::map<std::string, std::vector<const locale_core::HimmGrid*>> by_sensor;
  for (const MapSet* set : sets)
    for (const auto& [sensor, grid] : *set)
      by_sensor[sensor].push_back(&grid);
  MapSet out;
  for (const auto& [sensor, grids] : by_sensor)
    out.emplace(sensor, fuseVisits(grids));
  return out;
}

MapSet alignOnto(const MapSet& b, const MatchResult& fit)
{
  MapSet out;
  for (const auto& [sensor, grid] : b)
  {
    // As matchMaps placed b: turned about the grid centre (OpenCV's angle turns the image frame, whose rows
    // run down: the opposite sign), then shifted by whole cells.
    const cv::Point2f centre((grid.width() - 1) / 2.0f, (grid.height() - 1) / 2.0f);
    cv::Mat turn = cv::getRotationMatrix2D(centre, -fit.rotation_deg, 1.0);
    turn.at<double>(0, 2) += fit.shift_x;
    turn.at<double>(1, 2) += fit.shift_y;
    const cv::Mat cells(grid.height(), grid.width(), CV_8UC1, const_cast<uint8_t*>(grid.cells().data()));
    cv::Mat moved;
    cv::warpAffine(cells, moved, turn, cells.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
    locale_core::HimmGrid aligned(grid.geometry());
    aligned.assign(std::vector<uint8_t>(moved.datastart, moved.dataend));
    out.emplace(sensor, std::move(aligned));
  }
  return out;
}

LocaleModelClassifier::LocaleModelClassifier(std::vector<MapSet> sets, std::vector<int> y, int classes,
                                             MatchOptions options)
  : sets_(std::move(sets)), y_(std::move(y)), classes_(classes), options_(std::move(options))
{
  if (sets_.size() != y_.size())
    throw std::invalid_argument("locale models: " + std::to_string(sets_.size()) + " map sets but " +
                                std::to_string(y_.size()) + " labels");
  for (int label : y_)
    if (label < 0 || label >= classes_)
      throw std::invalid_argument("locale models: label " + std::to_string(label) + " outside 0.." +
                                  std::to_string(classes_ - 1));
  align_ = static_cast<std::size_t>(std::find(options_.sensors.begin(), options_.sensors.end(), options_.align_sensor) -
                                    options_.sensors.begin());
  queries_.reserve(sets_.size());
  for (const MapSet& set : sets_)
    queries_.push_back(prepareMaps(set, options_));
  // Each class's patterns aligned onto one another, within the query search's turn and over the full
  // circle, one class at a time (a set prepared for the full circle holds 121 rotations).
  MatchOptions circle = options_;
  circle.max_rotation_deg = 180.0;
  circle.rotation_step_deg = 3.0;
  fit_.resize(sets_.size());
  for (int k = 0; k < classes_; ++k)
  {
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < sets_.size(); ++i)
      if (y_[i] == k)
        members.push_back(i);
    // A set prepared with its rotations serves as the `a` of matchMaps too.
    std::vector<PreparedMaps> turned;
    for (std::size_t i : members)
      turned.push_back(prepareMaps(sets_[i], circle));
    for (std::size_t a = 0; a < members.size(); ++a)
      for (std::size_t b = 0; b < members.size(); ++b)
        if (a != b)
        {
          PairFit& f = fit_[members[b]][members[a]];
          f.in_range = matchMaps(queries_[members[a]], queries_[members[b]], options_);
          f.full_circle_similarity = matchMaps(turned[a], turned[b], circle).similarity.at(align_);
        }
  }
}

LocaleModelClassifier::Models LocaleModelClassifier::models(const std::vector<int>& training) const
{
  std::vector<std::vector<std::size_t>> of_class(static_cast<std::size_t>(classes_));
  std::vector<bool> taken(sets_.size(), false);
  for (int p : training)
  {
    if (p < 0 || static_cast<std::size_t>(p) >= sets_.size())
      throw std::out_of_range("locale models: training pattern " + std::to_string(p) + " of " +
                              std::to_string(sets_.size()));
    if (taken[static_cast<std::size_t>(p)])
      continue;
    taken[static_cast<std::size_t>(p)] = true;
    of_class[static_cast<std::size_t>(y_[static_cast<std::size_t>(p)])].push_back(static_cast<std::size_t>(p));
  }
  Models out(static_cast<std::size_t>(classes_));
  for (std::size_t k = 0; k < of_class.size(); ++k)
  {
    // Each pattern joins the first model whose first pattern it fits within the query search's turn,
    // aligned onto that one, or starts a model.
    std::vector<std::size_t> reference;
    std::vector<std::vector<MapSet>> members;
    for (std::size_t i : of_class[k])
    {
      std::size_t m = 0;
      const auto fits = [&](std::size_t r) {
        const PairFit& f = fit_[i].at(r);
        return f.in_range.similarity.at(align_) >= f.full_circle_similarity - 0.02;
      };
      while (m < reference.size() && !fits(reference[m]))
        ++m;
      if (m == reference.size())
      {
        reference.push_back(i);
        members.push_back({ sets_[i] });
      }
      else
        members[m].push_back(alignOnto(sets_[i], fit_[i].at(reference[m]).in_range));
    }
    for (const std::vector<MapSet>& model : members)
    {
      std::vector<const MapSet*> pointers;
      for (const MapSet& set : model)
        pointers.push_back(&set);
      out[k].push_back(prepareMaps(fuseMapSets(pointers), options_, false));
    }
  }
  return out;
}

std::vector<double> LocaleModelClassifier::distances(const Models& models, int pattern) const
{
  if (pattern < 0 || static_cast<std::size_t>(pattern) >= queries_.size())
    throw std::out_of_range("locale models: pattern " + std::to_string(pattern) + " of " +
                            std::to_string(queries_.size()));
  std::vector<double> out(models.size(), std::numeric_limits<double>::infinity());
  for (std::size_t k = 0; k < models.size(); ++k)
    for (const PreparedMaps& model : models[k])
      out[k] = std::min(out[k], matchDistance(model, queries_[static_cast<std::size_t>(pattern)], options_));
  return out;
}

int LocaleModelClassifier::nearest(const Models& models, int pattern) const
{
  const std::vector<double> d = distances(models, pattern);
  int best = -1;
  for (std::size_t k = 0; k < d.size(); ++k)
    if (d[k] < std::numeric_limits<double>::infinity() && (best < 0 || d[k] < d[static_cast<std::size_t>(best)]))
      best = static_cast<int>(k);
  return best;
}

}  // namespace locale_features
