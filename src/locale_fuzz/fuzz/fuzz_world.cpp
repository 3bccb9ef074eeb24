// World YAML (locale_world::loadWorld), then what the simulator and the planners ask of a world.
#include "fuzz_input.h"
#include "locale_world/world_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  locale_fuzz::loadOrRefuse(locale_fuzz::writeInput("world.yaml", data, size),
                            [](const std::string& path) { (void)locale_world::loadWorld(path); });
  return 0;
}
