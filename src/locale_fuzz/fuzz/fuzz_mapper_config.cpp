// The HIMM mapper's sensor configuration (locale_mapping::loadMapperConfig).
#include "fuzz_input.h"
#include "locale_mapping/mapper_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  locale_fuzz::loadOrRefuse(locale_fuzz::writeInput("mapper.yaml", data, size),
                            [](const std::string& path) { (void)locale_mapping::loadMapperConfig(path); });
  return 0;
}
