// A trajectory file (locale_import::readTrajectoryFile): a bad line skipped and counted.
#include <sstream>

#include "fuzz_input.h"
#include "locale_import/trajectory_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  (void)locale_import::readTrajectoryFile(in);
  return 0;
}
