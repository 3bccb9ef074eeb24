// A dataset's index.csv (locale_core::readDatasetIndex).
#include "fuzz_input.h"
#include "locale_core/dataset_index.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  locale_fuzz::loadOrRefuse(locale_fuzz::writeInput("index.csv", data, size),
                            [](const std::string& path) { (void)locale_core::readDatasetIndex(path); });
  return 0;
}
