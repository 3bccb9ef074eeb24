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
#include <optional>
#include <utility>
#include <vector>

#include "locale_core/pose2d.h"

namespace locale_import
{
using locale_core::Pose2D;
using locale_core::Vec2;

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

/// A matcher's answer for one pair of windows: how alike their maps are and where the fit puts the
/// query window's frame (its centre scan's) in the candidate window's frame.
struct WindowMatch
{
  bool matched = false;  ///< false: the pair was not matched (no similarity, no fit)
  double similarity = 0.0;
  Pose2D fit;
};

/**
 * @brief Each query's similarities standardised among its own candidates: (s - mean) / sd over the
 * matched pairs of its row (`matches[query][candidate]`; sd 0: 0). How far a pair stands out from all
 * that query matches: a window of a plain corridor is alike to every corridor, and its best match stands
 * out little. Uses nothing the query does not have when it is matched.
 */
void standardisePerQuery(std::vector<std::vector<WindowMatch>>& matches);

/// A run of consecutive pairs that must agree on one fit of one pass onto the other.
struct RunOptions
{
  int length = 2;               ///< pairs in the run, the pair itself included: the history looked back over
  double tolerance_m = 0.5;     ///< how far each pair's fit, carried to the pair itself, may lie from its fit
  double tolerance_deg = 5.0;   ///< and how far turned
  int min_agreeing = 2;         ///< pairs of the run that must agree, the pair itself included (length: all)
  /// @throws std::invalid_argument for a length under 1, a min_agreeing outside [1, length] or a tolerance
  /// that is not >= 0.
  void validate() const;
};

/**
 * @brief How surely query window q revisits candidate c, judged over a run of pairs: (q - u, c - u) for u
 * in [0, length) (the place passed the same way) or (q - u, c + u) (the other way round). Each pair's fit
 * is carried to the pair (q, c) by the motion between the windows of each pass (`windows`' poses, used only
 * relative to each other: what odometry gives over a few metres), and it agrees if the carried fit lies
 * within the tolerances of (q, c)'s own: one rigid placement of one pass onto the other, not a corridor
 * that looks like any corridor at whatever offset suits each window. A pair that was not matched or lies
 * beyond the drive's ends does not agree; where the passes part (a place passed the other way round shares
 * a few metres of view) the rest of the run does not either. The score is the sum of the agreeing pairs'
 * similarities over the run's length, the better of the two directions: evidence gathered along the
 * history. None when (q, c) was not matched or fewer than min_agreeing pairs agree.
 * `matches[a][b]`: window a (query) matched with window b.
 */
std::optional<double> consistentRunScore(const std::vector<std::vector<WindowMatch>>& matches,
                                         const std::vector<DriveWindow>& windows, std::size_t q, std::size_t c,
                                         const RunOptions& options);

/// Each window's path in its own frame: its scans' positions seen from its centre scan (`poses` as for
/// windowsAlong), what the window's own odometry gives.
std::vector<std::vector<Vec2>> localPaths(const std::vector<DriveWindow>& windows, const std::vector<Pose2D>& poses);

/**
 * @brief Whether a fit (the query window's frame in the candidate window's) claims the same place by
 * RevisitTruth's rule: placed by the fit, the query's centre lies within `radius` m of the candidate's
 * path, or the candidate's centre within `radius` m of the query's path. Two passes whose maps overlap
 * but which the fit itself puts further apart (a corridor seen from either end) are not a revisit.
 * Paths as localPaths gives them.
 */
bool fitClaimsSamePlace(const Pose2D& fit, const std::vector<Vec2>& query_path,
                        const std::vector<Vec2>& candidate_path, double radius);

}  // namespace locale_import
