#include "locale_core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace locale_core
{
namespace
{
/// Flushes a written file to disk, so the rename that follows publishes complete data.
void syncFile(const std::string& path)
{
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0)
    throw std::runtime_error("cannot reopen " + path + " to flush it");
  // A full disk may only show here, when the file system allocates what was written.
  const int synced = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (synced != 0)
    throw std::runtime_error("cannot flush " + path + " to disk: " + std::strerror(error));
}
}  // namespace

void writeFileAtomically(const std::string& final_path, const std::function<bool(const std::string&)>& write)
{
  static std::atomic<unsigned> counter{ 0 };
  const fs::path target(final_path);
  const fs::path tmp = target.parent_path() / ("." + target.stem().string() + ".partial-" +
                                               std::to_string(::getpid()) + "-" + std::to_string(counter++) +
                                               target.extension().string());
  try
  {
    if (!write(tmp.string()))
      throw std::runtime_error("cannot write " + final_path);
    syncFile(tmp.string());
    fs::rename(tmp, target);
  }
  catch (const std::exception& e)
  {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw std::runtime_error("saving " + final_path + " failed: " + e.what());
  }
}

void writeTextFileAtomically(const std::string& final_path, const std::string& text)
{
  writeFileAtomically(final_path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    return static_cast<bool>(out);
  });
}

}  // namespace locale_core
