/**
 * @file bench_report.h
 * @brief The one output format of every benchmark: a JSON object per line,
 * {"bench", "ours", "peer", "unit", "ratio", "peer_name"}, ratio > 1 meaning ours is better.
 */
#pragma once

#include <cmath>
#include <cstdio>

namespace locale_core
{
/// Prints one benchmark result line to stdout and flushes it. For a cost (time, a share of a core)
/// pass higher_is_better = false: the ratio is then peer / ours, still > 1 when ours is better.
inline void printBenchLine(const char* name, double ours, double peer, const char* unit, const char* peer_name,
                           bool higher_is_better = true)
{
  const double ratio = higher_is_better ? ours / peer : peer / ours;
  char ratio_text[32] = "null";  // JSON has no Inf or NaN: a peer (or ours) of 0 has no ratio
  if (std::isfinite(ratio))
    std::snprintf(ratio_text, sizeof ratio_text, "%.2f", ratio);
  std::printf("{\"bench\": \"%s\", \"ours\": %.4g, \"peer\": %.4g, \"unit\": \"%s\", \"ratio\": %s, "
              "\"peer_name\": \"%s\"}\n",
              name, ours, peer, unit, ratio_text, peer_name);
  std::fflush(stdout);
}
}  // namespace locale_core
