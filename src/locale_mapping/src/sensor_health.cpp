#include "locale_mapping/sensor_health.h"

#include <algorithm>
#include <cstdio>

namespace locale_mapping
{
namespace
{
using Count = unsigned long long;

/// The counters' increase; all of now's after a reset (any counter lower than before).
struct Deltas
{
  Count used, nan, negative, out_of_limits, unknown_frame, stale, no_transform, bad_input, ignored, duplicate;
};

Deltas deltas(const locale_msgs::SensorStatus& b, const locale_msgs::SensorStatus& n)
{
  const bool reset = n.readings_used < b.readings_used || n.rejected_nan < b.rejected_nan ||
                     n.rejected_negative < b.rejected_negative || n.rejected_out_of_limits < b.rejected_out_of_limits ||
                     n.rejected_unknown_frame < b.rejected_unknown_frame || n.rejected_stale < b.rejected_stale ||
                     n.rejected_no_transform < b.rejected_no_transform || n.rejected_bad_input < b.rejected_bad_input ||
                     n.ignored_not_scanning < b.ignored_not_scanning || n.rejected_duplicate < b.rejected_duplicate;
  const locale_msgs::SensorStatus zero;
  const locale_msgs::SensorStatus& from = reset ? zero : b;
  return { n.readings_used - from.readings_used,
           n.rejected_nan - from.rejected_nan,
           n.rejected_negative - from.rejected_negative,
           n.rejected_out_of_limits - from.rejected_out_of_limits,
           n.rejected_unknown_frame - from.rejected_unknown_frame,
           n.rejected_stale - from.rejected_stale,
           n.rejected_no_transform - from.rejected_no_transform,
           n.rejected_bad_input - from.rejected_bad_input,
           n.ignored_not_scanning - from.ignored_not_scanning,
           n.rejected_duplicate - from.rejected_duplicate };
}

std::string rate(double per_second)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f", per_second);
  return text;
}
}  // namespace

unsigned long long arrivals(const locale_msgs::SensorStatus& s)
{
  return s.readings_used + s.rejected_nan + s.rejected_negative + s.rejected_out_of_limits + s.rejected_unknown_frame +
         s.rejected_stale + s.rejected_no_transform + s.rejected_bad_input + s.ignored_not_scanning +
         s.rejected_duplicate;
}

SensorHealth assessSensor(const locale_msgs::SensorStatus& before, const locale_msgs::SensorStatus& now,
                          double seconds, double max_rejected_share)
{
  const Deltas d = deltas(before, now);
  const std::vector<std::pair<std::string, Count>> reasons = {
    { "NaN ranges", d.nan },           { "negative ranges", d.negative },       { "ranges out of limits", d.out_of_limits },
    { "unknown frames", d.unknown_frame }, { "stale stamps", d.stale },         { "no transform", d.no_transform },
    { "unusable messages", d.bad_input },  { "duplicated stamps", d.duplicate },
  };
  Count rejected = 0;
  for (const auto& r : reasons)
    rejected += r.second;
  const Count arrived = d.used + rejected + d.ignored;
  SensorHealth h;
  const double span = seconds > 0.0 ? seconds : 1.0;
  h.arrival_rate = arrived / span;
  h.used_rate = d.used / span;
  h.rejected_share = arrived > 0 ? static_cast<double>(rejected) / arrived : 0.0;
  const auto worst = std::max_element(reasons.begin(), reasons.end(),
                                      [](const auto& a, const auto& b) { return a.second < b.second; });
  if (arrived == 0)
  {
    h.level = SensorHealth::Level::kWarn;
    h.summary = "no readings";
  }
  else if (d.used == 0 && rejected > 0)
  {
    h.level = SensorHealth::Level::kError;
    h.summary = "every reading rejected (mostly " + worst->first + ")";
  }
  else if (h.rejected_share > max_rejected_share)
  {
    h.level = SensorHealth::Level::kWarn;
    h.summary = std::to_string(static_cast<int>(100.0 * h.rejected_share + 0.5)) + " % of readings rejected (mostly " +
                worst->first + ")";
  }
  else
    h.summary = d.ignored == arrived ? "readings arriving, not scanning" : "readings arriving";
  h.values = { { "readings arriving (1/s)", rate(h.arrival_rate) },
               { "readings used (1/s)", rate(h.used_rate) },
               { "rejected share", rate(100.0 * h.rejected_share) + " %" },
               { "readings used since reset", std::to_string(now.readings_used) },
               { "rejected since reset", std::to_string(arrivals(now) - now.readings_used - now.ignored_not_scanning) },
               { "cells sensed", std::to_string(now.cells_sensed) } };
  if (now.out_of_order > 0)
    h.values.emplace_back("out of order since reset", std::to_string(now.out_of_order));
  if (now.clock_jumps > 0)
    h.values.emplace_back("ROS time went back, since reset", std::to_string(now.clock_jumps));
  for (const auto& r : reasons)
    if (r.second > 0)
      h.values.emplace_back("rejected: " + r.first, std::to_string(r.second));
  return h;
}

}  // namespace locale_mapping
