// The fuzzer's bytes as the file a loader reads. The loaders take paths (as the tools give them), so each
// input is written to a file of this process's own, under TMPDIR, and read back through the loader.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

namespace locale_fuzz
{
/// A directory of this process's own (made once, under TMPDIR or /tmp).
inline const std::string& scratchDirectory()
{
  static const std::string dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/locale_fuzz.XXXXXX";
    if (!mkdtemp(&pattern[0]))
      std::abort();
    return pattern;
  }();
  return dir;
}

/// Writes `size` bytes to `scratchDirectory()/name` and returns its path.
inline std::string writeInput(const std::string& name, const uint8_t* data, size_t size)
{
  const std::string path = scratchDirectory() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out)
    std::abort();
  return path;
}

/// Copies a file the target needs beside its input (a map set's frames) into the scratch directory.
inline void copyBeside(const std::string& from, const std::string& name)
{
  std::ifstream in(from, std::ios::binary);
  std::ofstream out(scratchDirectory() + "/" + name, std::ios::binary | std::ios::trunc);
  out << in.rdbuf();
  if (!in || !out)
    std::abort();
}
}  // namespace locale_fuzz

namespace locale_fuzz
{
/// Refusals are what a loader should do with a bad file; each must name the file. Those that do not
/// are counted and the first is printed when the fuzzer exits (not a crash: the run goes on).
inline void noteRefusal(const std::string& path, const char* what)
{
  static long unnamed = 0;
  static std::string first;
  const std::string name = path.substr(path.find_last_of('/') + 1);
  if (std::string(what).find(name) != std::string::npos)
    return;
  if (unnamed++ == 0)
  {
    first = what;
    std::atexit([] {
      std::fprintf(stderr, "locale_fuzz: %ld refusals did not name the file; the first: %s\n", unnamed,
                   first.c_str());
      // The fuzzer's fork mode drops its workers' output: the count also goes to a file the run names.
      if (const char* report = std::getenv("LOCALE_FUZZ_REFUSALS"))
        if (FILE* f = std::fopen(report, "a"))
        {
          std::fprintf(f, "%ld %s\n", unnamed, first.c_str());
          std::fclose(f);
        }
    });
  }
}

/// Runs `load` on `path`: a std::exception is a refusal (checked to name the file), anything worse is
/// the sanitizers' and the fuzzer's to report.
template <typename Load>
void loadOrRefuse(const std::string& path, Load&& load)
{
  try
  {
    load(path);
  }
  catch (const std::exception& e)
  {
    noteRefusal(path, e.what());
  }
}
}  // namespace locale_fuzz
