#pragma once
/**
 * @file csv_line.h
 * @brief One line of the CSV files the stack writes (dataset index.csv, feature tables): fields with
 * commas come double-quoted, without embedded quotes.
 */
#include <string>
#include <vector>

namespace locale_core
{
std::vector<std::string> splitCsvLine(const std::string& line);
}  // namespace locale_core
