#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "locale_core/atomic_file.h"

namespace fs = std::filesystem;

namespace
{
std::string contents(const fs::path& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The disk as full as a file-size limit makes it: a write past `bytes` fails (EFBIG) for this process.
class FullDisk
{
public:
  explicit FullDisk(rlim_t bytes)
  {
    getrlimit(RLIMIT_FSIZE, &before_);
    previous_handler_ = std::signal(SIGXFSZ, SIG_IGN);  // the write fails instead of killing the process
    rlimit limit = before_;
    limit.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FullDisk()
  {
    setrlimit(RLIMIT_FSIZE, &before_);
    std::signal(SIGXFSZ, previous_handler_);
  }

private:
  rlimit before_{};
  void (*previous_handler_)(int) = SIG_DFL;
};
}  // namespace

TEST(AtomicFile, AFullDiskGivesAnErrorNamingTheFileAndKeepsTheOldOne)
{
  const fs::path dir = fs::temp_directory_path() / ("locale_atomic_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "building.locales.yaml";
  locale_core::writeTextFileAtomically(file.string(), "format_version: 1\nname: old\n");
  {
    FullDisk full(64);
    try
    {
      locale_core::writeTextFileAtomically(file.string(), std::string(4096, 'x'));
      FAIL() << "a write past the disk's end must fail";
    }
    catch (const std::runtime_error& e)
    {
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(contents(file), "format_version: 1\nname: old\n") << "the old file is kept whole";
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir))
    files += entry.is_regular_file();
  EXPECT_EQ(files, 1) << "no partial file left beside it";
  locale_core::writeTextFileAtomically(file.string(), "format_version: 1\nname: new\n");
  EXPECT_EQ(contents(file), "format_version: 1\nname: new\n") << "with room again, the save goes through";
  fs::remove_all(dir);
}
