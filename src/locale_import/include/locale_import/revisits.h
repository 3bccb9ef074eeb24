#pragma once
/**
 * @file revisits.h
 * @brief Recognition of revisited places along one drive: the drive cut into windows of a few metres of
 * path, which windows show the same place (one's path passes close to the other's centre, or a
 * loop-closure edge joins their scans), and the precision-recall of a matcher that names, for each window, its best match among the
 * windows far enough back in time.
 */
#include <cstddef>
#include <istream>
#include <utility>
#include <vector>

#include "locale_core/pose2d.h"

namespace locale_import
{
using locale_core::Pose2D;

/// The loop-closure edges of a pose graph written after a log (`EDGE2 a b dx dy dtheta ...` lines after a
/// `#LOOP EDGES` comment): pairs of scan indices, each pair once with the smaller index first.
std::vector<std::pair<std::size_t, std::size_t>> readLoopEdges(std::istream& in);

/// A stretch of the drive: scans [first, last] (indices in log order) and its centre scan's pose.
struct DriveWindow
{
  std::size_t first = 0, last = 0, centre = 0;
  Pose2D pose;          ///< of the centre scan
  double path_at = 0.0; ///< m of path from the drive's start to the centre scan
};

/**
 * @brief Windows of `length` m of path, a new one every `step` m, along the poses in order (scan k at
 * poses[k]). @throws std::invalid_argument for a length or step that is not > 0.
 */
std::vector<DriveWindow> windowsAlong(const std::vector<Pose2D>& poses, double length, double step);

/**
 * @brief Which windows show the same place as which: one's path passes within `radius` m of the other's
 * centre (the robot was there again; windows of a few metres that overlap on one corridor count, as do two
 * passes crossing at a junction), or a loop edge joins a scan of each. `poses`: every scan's, as for
 * windowsAlong. centresClose: the stricter rule of the two centres within `radius` m of each other.
 */
class RevisitTruth
{
public:
  RevisitTruth(const std::vector<DriveWindow>& windows, const std::vector<Pose2D>& poses,
               const std::vector<std::pair<std::size_t, std::size_t>>& loop_edges, double radius);
  bool samePlace(std::size_t a, std::size_t b) const { return same_[a][b]; }
  bool centresClose(std::size_t a, std::size_t b) const;

private:
  std::vector<Pose2D> centres_;          // per window, its centre scan's pose
  std::vector<std::vector<bool>> same_;  // per window pair
  double radius_;
};

/// The windows a query may be matched with: those whose centre lies at least `gap` m of path before its own.
std::vector<std::size_t> candidatesOf(const std::vector<DriveWindow>& windows, std::size_t query, double gap);

/// One query's answer: its best-scoring candidate, whether that is the same place, and whether it had one.
struct RevisitAnswer
{
  std::size_t query = 0, best = 0;
  double score = 0.0;      ///< the matcher's similarity of the best candidate; higher is surer
  bool right = false;      ///< the best candidate shows the same place
  bool has_revisit = false;///< some candidate shows the same place
};

struct PrecisionRecallPoint
{
  double threshold = 0.0;  ///< answers scoring at least this are accepted
  double precision = 1.0, recall = 0.0;
};

/// The curve over every threshold the answers' scores give, highest first. Recall: of the queries that had
/// a revisit, the share whose accepted best match was right; precision: of the accepted, the share right.
std::vector<PrecisionRecallPoint> precisionRecall(const std::vector<RevisitAnswer>& answers);

/// The highest recall at a precision of at least `precision` (0 when none reaches it).
double recallAtPrecision(const std::vector<PrecisionRecallPoint>& curve, double precision);

}  // namespace locale_import
