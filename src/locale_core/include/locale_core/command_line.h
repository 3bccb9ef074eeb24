/**
 * @file command_line.h
 * @brief What the project's command-line tools share in reading their options.
 */
#pragma once

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

namespace locale_core
{
/// An option's value as a number: all of `text` must be one.
/// @throws std::invalid_argument "OPTION: 'TEXT' is not a number".
inline double optionNumber(const std::string& option, const std::string& text)
{
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0')
    throw std::invalid_argument(option + ": '" + text + "' is not a number");
  return value;
}

/// Whether an argument asks for help (`--help` or `-h`); if so `usage` is printed on stdout, and the tool
/// exits 0 without doing its job.
inline bool answeredHelp(int argc, char** argv, const char* usage)
{
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0)
    {
      std::fputs(usage, stdout);
      return true;
    }
  return false;
}
}  // namespace locale_core
