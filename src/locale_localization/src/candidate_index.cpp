#include "locale_localization/candidate_index.h"

#include <nanoflann.hpp>
#include <opencv2/core.hpp>

#include <cmath>
#include <stdexcept>

namespace locale_localization
{
Eigen::VectorXd globalDescriptor(const std::map<std::string, locale_core::HimmGrid>& maps,
                                 const std::vector<std::string>& sensors)
{
  constexpr int kFrequencies = 8;  // the lowest spatial frequencies each way: the layout at metres' scale
  std::vector<double> values;
  for (const std::string& sensor : sensors)
  {
    const auto it = maps.find(sensor);
    if (it == maps.end())
    {
      values.insert(values.end(), static_cast<size_t>(kFrequencies) * (2 * kFrequencies - 1), 0.0);
      continue;
    }
    const locale_core::HimmGrid& g = it->second;
    cv::Mat cells(g.height(), g.width(), CV_64F);
    for (int y = 0; y < g.height(); ++y)
      for (int x = 0; x < g.width(); ++x)
        cells.at<double>(y, x) = static_cast<double>(g.at(x, y)) / locale_core::kMaxCertainty;
    cv::Mat spectrum;
    cv::dft(cells, spectrum, cv::DFT_COMPLEX_OUTPUT);
    // |F(u, v)| is the same for the map shifted anywhere; F(-u, -v) is F(u, v)'s conjugate.
    for (int v = 0; v < kFrequencies; ++v)
      for (int u = -(kFrequencies - 1); u < kFrequencies; ++u)
      {
        const cv::Vec2d f = spectrum.at<cv::Vec2d>(v, (u + g.width()) % g.width());
        values.push_back(std::log1p(std::hypot(f[0], f[1])));
      }
  }
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

std::map<std::string, locale_core::HimmGrid> coarseMaps(const std::map<std::string, locale_core::HimmGrid>& maps,
                                                       int factor)
{
  std::map<std::string, locale_core::HimmGrid> out;
  for (const auto& [sensor, g] : maps)
  {
    if (factor < 1 || g.width() % factor != 0 || g.height() % factor != 0)
      throw std::invalid_argument("coarse maps: a factor of " + std::to_string(factor) + " does not divide the " +
                                  sensor + " grid's " + std::to_string(g.width()) + " x " +
                                  std::to_string(g.height()) + " cells");
    locale_core::GridGeometry geometry = g.geometry();
    geometry.width /= factor;
    geometry.height /= factor;
    geometry.resolution *= factor;
    locale_core::HimmGrid coarse(geometry);
    for (int y = 0; y < g.height(); ++y)
      for (int x = 0; x < g.width(); ++x)
      {
        const locale_core::CellIndex c{ x / factor, y / factor };
        coarse.set(c, std::max(coarse.at(c), g.at(x, y)));
      }
    out.emplace(sensor, std::move(coarse));
  }
  return out;
}

struct CandidateIndex::Tree
{
  using Adaptor = nanoflann::KDTreeEigenMatrixAdaptor<Eigen::MatrixXd>;
  Tree(const Eigen::MatrixXd& points) : adaptor(points.cols(), std::cref(points)) { adaptor.index->buildIndex(); }
  Adaptor adaptor;
};

CandidateIndex::CandidateIndex(const Eigen::MatrixXd& descriptors)
{
  if (descriptors.rows() == 0 || descriptors.cols() == 0)
    throw std::invalid_argument("candidate index: no descriptors");
  if (!descriptors.allFinite())
    throw std::invalid_argument("candidate index: a descriptor value is not finite");
  mean_ = descriptors.colwise().mean();
  const Eigen::MatrixXd centred = descriptors.rowwise() - mean_;
  scale_ = (centred.array().square().colwise().sum() / std::max<Eigen::Index>(1, descriptors.rows() - 1)).sqrt();
  for (Eigen::Index c = 0; c < scale_.size(); ++c)
    if (!(scale_(c) > 1e-12))
      scale_(c) = 1.0;  // a constant column (an empty sensor everywhere): it tells nothing apart
  points_ = centred.array().rowwise() / scale_.array();
  tree_ = std::make_unique<Tree>(points_);
}

CandidateIndex::~CandidateIndex() = default;

std::vector<int> CandidateIndex::nearest(const Eigen::VectorXd& descriptor, int k) const
{
  if (descriptor.size() != points_.cols() || !descriptor.allFinite() || k < 1)
    throw std::invalid_argument("candidate index: a query needs " + std::to_string(points_.cols()) +
                                " finite values and k >= 1");
  const Eigen::RowVectorXd query = (descriptor.transpose() - mean_).array() / scale_.array();
  const size_t n = static_cast<size_t>(std::min<Eigen::Index>(k, points_.rows()));
  std::vector<Eigen::Index> rows(n);
  std::vector<double> squared(n);
  const size_t found = tree_->adaptor.index->knnSearch(query.data(), n, rows.data(), squared.data());
  return std::vector<int>(rows.begin(), rows.begin() + static_cast<long>(found));
}

}  // namespace locale_localization
