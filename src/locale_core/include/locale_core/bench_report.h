/**
 * @file bench_report.h
 * @brief The one output format of every benchmark: a JSON object per line,
 * {"bench", "ours", "peer", "unit", "ratio", "peer_name"}, ratio > 1 meaning ours is better.
 */
#pragma once

#include <cstdio>

namespace locale_core
{
/// Prints one benchmark result line to stdout and flushes it. For a cost (time, a share of a core)
/// pass higher_is_better = false: the ratio is then peer / ours, still > 1 when ours is better.
inline void printBenchLine(const char* name, double ours, double peer, const char* unit, const char* peer_name,
                           bool higher_is_better = true)
{
  std::printf("{\"bench\": \"%s\", \"ours\": %.4g, \"peer\": %.4g, \"unit\": \"%s\", \"ratio\": %.2f, "
              "\"peer_name\": \"%s\"}\n",
              name, ours, peer, unit, higher_is_better ? ours / peer : peer / ours, peer_name);
  std::fflush(stdout);
}
}  // namespace locale_core
