// A CARMEN log read (locale_import::readCarmenLog) and replayed into a laser grid (replayScans), as
// log_to_maps does: a bad line must be skipped and counted, a bad pose or range refused beam by beam.
#include <sstream>

#include "fuzz_input.h"
#include "locale_import/carmen_log.h"
#include "locale_import/scan_replay.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  const locale_import::CarmenLog log = locale_import::readCarmenLog(in);
  locale_core::HimmGrid grid;
  try
  {
    (void)locale_import::replayScans(log, locale_import::ReplayOptions(), &grid);
  }
  catch (const std::invalid_argument&)
  {
  }
  return 0;
}
