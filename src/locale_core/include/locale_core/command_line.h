/**
 * @file command_line.h
 * @brief What the project's command-line tools share in reading their options.
 */
#pragma once

#include <cstdlib>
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
}  // namespace locale_core
