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
#include <utility>
#include <vector>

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

/// A command line of the form `... [NAME] --option value ...` from argv[first] on: NAME when the first
/// argument is not an option ("" else), then the options and their values in order.
struct NameAndOptions
{
  std::string name;
  std::vector<std::pair<std::string, std::string>> options;
};
/// @throws std::invalid_argument "OPTION needs a value" for an option that ends the line.
inline NameAndOptions nameAndOptions(int argc, char** argv, int first)
{
  NameAndOptions out;
  int i = first;
  if (i < argc && std::string(argv[i]).rfind("--", 0) != 0)
    out.name = argv[i++];
  for (; i < argc; i += 2)
  {
    if (i + 1 >= argc)
      throw std::invalid_argument(std::string(argv[i]) + " needs a value");
    out.options.emplace_back(argv[i], argv[i + 1]);
  }
  return out;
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
