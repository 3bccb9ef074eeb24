// The locale database (locale_topology::loadDatabase).
#include "fuzz_input.h"
#include "locale_topology/database_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  locale_fuzz::loadOrRefuse(locale_fuzz::writeInput("building.locales.yaml", data, size),
                            [](const std::string& path) { (void)locale_topology::loadDatabase(path); });
  return 0;
}
