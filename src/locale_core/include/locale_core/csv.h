#pragma once
/**
 * @file csv.h
 * @brief The CSV files the stack writes and reads (dataset index.csv, feature tables), per RFC 4180: a
 * field holding a comma, a double quote or a line break is double-quoted, its quotes doubled.
 */
#include <istream>
#include <string>
#include <vector>

namespace locale_core
{
/// One field as RFC 4180 writes it.
std::string csvField(const std::string& text);

/// A record: its fields written and joined by commas, without the line break.
std::string csvRecord(const std::vector<std::string>& fields);

/**
 * @brief Reads one record (a quoted field may hold line breaks, so a record can span lines); a trailing
 * `\r` of a CRLF line is dropped. False at the end of the input.
 */
bool readCsvRecord(std::istream& in, std::vector<std::string>* fields);

}  // namespace locale_core
