// figure41: the six panels of the thesis's Figure 4.1 for one sensor map of a saved locale map set.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "locale_core/command_line.h"
#include "locale_core/locale_map_io.h"
#include "locale_features/shape.h"

namespace
{
const char* kUsage = "usage: figure41 --dir DIR --name MAP_NAME [--sensor sonar] [--threshold 8] --out FIGURE.png\n";
}  // namespace

int main(int argc, char** argv)
{
  if (locale_core::answeredHelp(argc, argv, kUsage))
    return 0;
  std::string dir, name, sensor = "sonar", out;
  locale_features::PreprocessOptions options;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--dir")
      dir = value;
    else if (key == "--name")
      name = value;
    else if (key == "--sensor")
      sensor = value;
    else if (key == "--out")
      out = value;
    else if (key == "--threshold")
      options.occupied_threshold = std::atoi(value.c_str());
    else
    {
      std::fprintf(stderr, "figure41: unknown option %s\n", key.c_str());
      return 2;
    }
  }
  if (dir.empty() || name.empty() || out.empty())
  {
    std::fputs(kUsage, stderr);
    return 2;
  }
  try
  {
    for (const auto& g : locale_core::loadLocaleMaps(dir, name))
      if (g.sensor == sensor)
      {
        const auto panels = locale_features::preprocess(g.grid, options);
        locale_features::writeFigure41(panels, out);
        const auto fd = locale_features::fourierDescriptors(panels);
        std::printf("figure41: %s (%s): (a) original, (b) occupied, (c) free space and anomalies, (d) free space, "
                    "(e) dilated, (f) eroded; |X(1..4)| = %.3f %.3f %.3f %.3f\n",
                    out.c_str(), sensor.c_str(), fd[0], fd[1], fd[2], fd[3]);
        return 0;
      }
    std::fprintf(stderr, "figure41: %s/%s has no '%s' map\n", dir.c_str(), name.c_str(), sensor.c_str());
    return 1;
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "figure41: %s\n", e.what());
    return 1;
  }
}
