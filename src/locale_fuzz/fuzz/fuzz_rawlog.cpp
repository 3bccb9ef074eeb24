// An MRPT rawlog read and replayed into laser and sonar grids (locale_import::replayRawlog), as
// log_to_maps does.
#include "fuzz_input.h"
#include "locale_import/rawlog_replay.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  locale_fuzz::loadOrRefuse(locale_fuzz::writeInput("drive.rawlog", data, size), [](const std::string& path) {
    (void)locale_import::replayRawlog(path, locale_import::RawlogReplayOptions());
  });
  return 0;
}
