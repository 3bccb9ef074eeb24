// The simulated robot's description (locale_sim::loadRobotDescription).
#include "fuzz_input.h"
#include "locale_sim/robot_description.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  locale_fuzz::loadOrRefuse(locale_fuzz::writeInput("robot.yaml", data, size),
                            [](const std::string& path) { (void)locale_sim::loadRobotDescription(path); });
  return 0;
}
