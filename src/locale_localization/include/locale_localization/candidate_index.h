#pragma once
/**
 * @file candidate_index.h
 * @brief The candidate stage of recognition that scales (ROS-free): a k-d tree (nanoflann) over one
 * global descriptor per training map set, so that a query is aligned with the few map sets nearest to it
 * instead of with every one of them.
 */
#include <Eigen/Core>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "locale_core/himm_grid.h"

namespace locale_localization
{
/**
 * @brief A map set's global descriptor: per map of `sensors`, log(1 + |F(u, v)|) of its lowest spatial
 * frequencies (|u|, v < 8 of the grid's discrete Fourier transform, certainties scaled to 0..1). The
 * magnitudes do not change when the map shifts, so a map set lies near its own locale's patterns
 * whatever the offset of its frame (what aligned matching searches); a missing map gives zeros.
 */
Eigen::VectorXd globalDescriptor(const std::map<std::string, locale_core::HimmGrid>& maps,
                                 const std::vector<std::string>& sensors);

/**
 * @brief The map set at a `factor` times coarser resolution for a first, cheap alignment: each cell the
 * greatest certainty of the factor x factor cells it covers (a wall stays a wall), same origin.
 * @throws std::invalid_argument for a factor < 1 or one that does not divide the grids' sizes.
 */
std::map<std::string, locale_core::HimmGrid> coarseMaps(const std::map<std::string, locale_core::HimmGrid>& maps,
                                                       int factor);

class CandidateIndex
{
public:
  /// One row per map set. Each column is standardised by its mean and standard deviation over the rows
  /// (a constant column by 1). @throws std::invalid_argument for no rows or a value that is not finite.
  explicit CandidateIndex(const Eigen::MatrixXd& descriptors);
  ~CandidateIndex();
  CandidateIndex(const CandidateIndex&) = delete;
  CandidateIndex& operator=(const CandidateIndex&) = delete;

  /// The rows of the k nearest descriptors (Euclidean, standardised), nearest first; all rows when there
  /// are fewer. @throws std::invalid_argument for a descriptor of another size or not finite, k < 1.
  std::vector<int> nearest(const Eigen::VectorXd& descriptor, int k) const;
  int size() const { return static_cast<int>(points_.rows()); }

private:
  struct Tree;
  Eigen::MatrixXd points_;  ///< standardised rows; the tree refers to it
  Eigen::RowVectorXd mean_, scale_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace locale_localization
