// A locale map set's multi-frame image (locale_core::loadLocaleMaps), under the fixture's own manifest.
#include "fuzz_input.h"
#include "locale_core/locale_map_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const bool manifest = [] {
    locale_fuzz::copyBeside(std::string(LOCALE_FUZZ_MAP_FIXTURES) + "/fixture_room.yaml", "fixture_room.yaml");
    return true;
  }();
  (void)manifest;
  locale_fuzz::loadOrRefuse(locale_fuzz::writeInput("fixture_room.tiff", data, size), [](const std::string&) {
    (void)locale_core::loadLocaleMaps(locale_fuzz::scratchDirectory(), "fixture_room");
  });
  return 0;
}
