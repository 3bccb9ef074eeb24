// image_to_world: a map_server-style occupancy image (and an optional room label image) to a world file.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "locale_core/command_line.h"
#include "locale_world/world_io.h"

namespace
{
const char* kUsage = "usage: image_to_world --occupancy PLAN.png [--labels ROOMS.png] [--resolution 0.05] "
                     "[--wall-height 2.5] [--texture-seed 1] --out WORLD.yaml\n"
                     "  --texture-seed  the walls' paint, posters and door frames for the cameras, drawn per room\n"
                     "                  from this seed (0: plain walls of one shade)\n";
}  // namespace

int main(int argc, char** argv)
{
  if (locale_core::answeredHelp(argc, argv, kUsage))
    return 0;
  std::string occupancy, labels, out;
  locale_world::ImageWorldOptions options;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--occupancy")
      occupancy = value;
    else if (key == "--labels")
      labels = value;
    else if (key == "--out")
      out = value;
    else if (key == "--resolution")
      options.resolution = std::atof(value.c_str());
    else if (key == "--wall-height")
      options.wall_height = std::atof(value.c_str());
    else if (key == "--texture-seed")
    {
      char* end = nullptr;
      const unsigned long seed = std::strtoul(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || value[0] == '-' || seed > 0xffffffffUL)
      {
        std::fprintf(stderr, "image_to_world: --texture-seed wants a whole number 0..4294967295, got '%s'\n",
                     value.c_str());
        return 2;
      }
      options.texture_seed = static_cast<unsigned>(seed);
    }
    else
    {
      std::fprintf(stderr, "image_to_world: unknown option %s\n", key.c_str());
      return 2;
    }
  }
  if (occupancy.empty() || out.empty())
  {
    std::fputs(kUsage, stderr);
    return 2;
  }
  try
  {
    const locale_world::World world = locale_world::loadWorldFromImages(occupancy, labels, options);
    locale_world::saveWorld(world, out);
    std::printf("image_to_world: %s: %zu surfaces, %zu rooms, %zu doorways, %zu locales\n", out.c_str(),
                world.surfaces().size(), world.rooms().size(), world.doorways().size(), world.locales().size());
    for (const std::string& note : world.warnings())
      std::printf("  note: %s\n", note.c_str());
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "image_to_world: %s\n", e.what());
    return 1;
  }
  return 0;
}
