// A locale map set's manifest (locale_core::loadLocaleMaps), beside the fixture's own frames.
#include "fuzz_input.h"
#include "locale_core/locale_map_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const bool frames = [] {
    for (const char* f : { "fixture_room.tiff", "fixture_room_sonar.yaml", "fixture_room_sonar.pgm",
                           "fixture_room_infrared.yaml", "fixture_room_infrared.pgm", "fixture_room_bumper.yaml",
                           "fixture_room_bumper.pgm" })
      locale_fuzz::copyBeside(std::string(LOCALE_FUZZ_MAP_FIXTURES) + "/" + f, f);
    return true;
  }();
  (void)frames;
  locale_fuzz::loadOrRefuse(locale_fuzz::writeInput("fixture_room.yaml", data, size), [](const std::string&) {
    (void)locale_core::loadLocaleMaps(locale_fuzz::scratchDirectory(), "fixture_room");
  });
  return 0;
}
