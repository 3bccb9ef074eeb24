/**
 * @file bench_report.h
 * @brief The one output format of every benchmark: a JSON object per line,
 * {"bench", "ours", "peer", "unit", "ratio", "peer_name"}, ratio > 1 meaning ours is better.
 */
#pragma once

#include <cstdio>

namespace locale_core
{
/// Prints one benchmark result line to stdout and flushes it; the units are "more is better".
inline void printBenchLine(const char* name, double ours, double peer, const char* unit, const char* peer_name)
{
  std::printf("{\"bench\": \"%s\", \"ours\": %.1f, \"peer\": %.1f, \"unit\": \"%s\", \"ratio\": %.2f, "
              "\"peer_name\": \"%s\"}\n",
              name, ours, peer, unit, ours / peer, peer_name);
  std::fflush(stdout);
}
}  // namespace locale_core
