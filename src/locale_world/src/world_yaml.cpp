#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "locale_core/atomic_file.h"
#include "locale_world/world_io.h"

namespace locale_world
{
namespace
{
constexpr double kDeg = M_PI / 180.0;

struct Context
{
  std::string source;
  [[noreturn]] void fail(const std::string& where, const std::string& what) const
  {
    throw std::runtime_error(source + ": " + where + ": " + what);
  }
};

template <class T>
T get(const YAML::Node& node, const char* key, const T& fallback, const Context& ctx, const std::string& where)
{
  if (!node[key])
    return fallback;
  try
  {
    return node[key].as<T>();
  }
  catch (const YAML::Exception&)
  {
    ctx.fail(where, std::string("key '") + key + "' has the wrong type");
  }
}

template <class T>
T need(const YAML::Node& node, const char* key, const Context& ctx, const std::string& where)
{
  if (!node[key])
    ctx.fail(where, std::string("missing key '") + key + "'");
  return get<T>(node, key, T(), ctx, where);
}

constexpr double kMaxCoordinate = 1e6;  // m

/// A sequence of `count` numbers; refused with `shape` if it is not one of that length, with `not_numbers`
/// if an element is not a number.
std::vector<double> numbers(const YAML::Node& node, size_t count, const Context& ctx, const std::string& where,
                            const char* shape, const char* not_numbers)
{
  if (!node.IsSequence() || node.size() != count)
    ctx.fail(where, shape);
  std::vector<double> values;
  try
  {
    for (size_t k = 0; k < count; ++k)
      values.push_back(node[k].as<double>());
  }
  catch (const YAML::Exception&)
  {
    ctx.fail(where, not_numbers);
  }
  // A building lies within a few kilometres of its origin: .inf, .nan or 1e308 is a broken file.
  for (double v : values)
    if (!(std::abs(v) <= kMaxCoordinate))
      ctx.fail(where, std::string(not_numbers) + " within +-1e6 m (got " + std::to_string(v) + ")");
  return values;
}

Vec2 point(const YAML::Node& node, const Context& ctx, const std::string& where)
{
  const std::vector<double> v = numbers(node, 2, ctx, where, "a point must be [x, y]", "a point must hold two numbers");
  return { v[0], v[1] };
}

std::vector<Vec2> points(const YAML::Node& node, const char* key, const Context& ctx, const std::string& where)
{
  if (!node[key] || !node[key].IsSequence())
    ctx.fail(where, std::string("missing list '") + key + "'");
  std::vector<Vec2> out;
  for (const auto& p : node[key])
    out.push_back(point(p, ctx, where));
  return out;
}

const YAML::Node list(const YAML::Node& root, const char* key, const Context& ctx)
{
  const YAML::Node node = root[key];
  if (node && !node.IsSequence())
    ctx.fail(key, "must be a list");
  return node;
}
}  // namespace

World parseWorld(const std::string& text, const std::string& source)
{
  const Context ctx{ source };
  YAML::Node root;
  try
  {
    root = YAML::Load(text);
  }
  catch (const YAML::Exception& e)
  {
    throw std::runtime_error(source + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap())
    ctx.fail("top level", "must be a map");
  const int version = need<int>(root, "format_version", ctx, "top level");
  if (version != kWorldFormatVersion)
    ctx.fail("format_version", std::to_string(version) + " is not supported (" + std::to_string(kWorldFormatVersion) +
                                   " is)");
  WorldDefaults defaults;
  double door_radius = 3.0;
  if (const YAML::Node d = root["defaults"])
  {
    defaults.rough_specular_threshold =
        get<double>(d, "rough_specular_threshold_deg", defaults.rough_specular_threshold / kDeg, ctx, "defaults") * kDeg;
    defaults.smooth_specular_threshold =
        get<double>(d, "smooth_specular_threshold_deg", defaults.smooth_specular_threshold / kDeg, ctx, "defaults") *
        kDeg;
    defaults.door_height = get<double>(d, "door_height", defaults.door_height, ctx, "defaults");
    door_radius = get<double>(d, "door_locale_radius", door_radius, ctx, "defaults");
  }

  std::vector<Surface> surfaces;
  size_t index = 0;
  for (const auto& n : list(root, "surfaces", ctx))
  {
    Surface s;
    s.id = get<std::string>(n, "id", "surface_" + std::to_string(index), ctx, "surfaces[" + std::to_string(index) + "]");
    const std::string where = "surface '" + s.id + "'";
    s.kind = get<std::string>(n, "kind", s.kind, ctx, where);
    s.points = points(n, "points", ctx, where);
    s.closed = get<bool>(n, "closed", s.closed, ctx, where);
    s.height = get<double>(n, "height", s.height, ctx, where);
    s.smooth = get<bool>(n, "smooth", s.smooth, ctx, where);
    s.specular_threshold = get<double>(n, "specular_threshold_deg", 0.0, ctx, where) * kDeg;
    s.intensity = get<double>(n, "intensity", s.intensity, ctx, where);
    if (const YAML::Node bands = n["bands"])
      for (const auto& b : bands)
      {
        const std::vector<double> v = numbers(b, 3, ctx, where, "a band must be [from, to, intensity]",
                                              "a band must hold three numbers");
        s.bands.push_back(IntensityBand{ v[0], v[1], v[2] });
      }
    if (const YAML::Node windows = n["windows"])
      for (const auto& w : windows)
      {
        const std::vector<double> v = numbers(w, 2, ctx, where, "a window must be [from, to], metres along the surface",
                                              "a window must hold two numbers");
        const double from = v[0], to = v[1];
        if (!(std::isfinite(from) && std::isfinite(to) && from >= 0.0 && to > from))
          ctx.fail(where, "a window must have 0 <= from < to");
        s.windows.emplace_back(from, to);
      }
    surfaces.push_back(s);
    ++index;
  }
  std::vector<Room> rooms;
  for (const auto& n : list(root, "rooms", ctx))
  {
    Room r;
    r.id = need<std::string>(n, "id", ctx, "rooms");
    const std::string where = "room '" + r.id + "'";
    r.name = get<std::string>(n, "name", r.id, ctx, where);
    r.polygon = points(n, "polygon", ctx, where);
    r.doors = get<std::vector<std::string>>(n, "doors", {}, ctx, where);
    rooms.push_back(r);
  }
  std::vector<Doorway> doorways;
  for (const auto& n : list(root, "doorways", ctx))
  {
    Doorway d;
    d.id = need<std::string>(n, "id", ctx, "doorways");
    const std::string where = "doorway '" + d.id + "'";
    if (!n["a"] || !n["b"])
      ctx.fail(where, "needs jambs a and b");
    d.a = point(n["a"], ctx, where);
    d.b = point(n["b"], ctx, where);
    d.room = need<std::string>(n, "room", ctx, where);
    d.open = get<bool>(n, "open", true, ctx, where);
    doorways.push_back(d);
  }
  try
  {
    return World(get<std::string>(root, "name", "world", ctx, "top level"), surfaces, rooms, doorways, defaults,
                 door_radius);
  }
  catch (const std::invalid_argument& e)
  {
    throw std::runtime_error(source + ": " + e.what());
  }
}

World loadWorld(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(path + ": cannot open the world file");
  std::stringstream text;
  text << in.rdbuf();
  return parseWorld(text.str(), path);
}

void saveWorld(const World& world, const std::string& path)
{
  YAML::Emitter out;
  auto pt = [&](const Vec2& p) { out << YAML::Flow << YAML::BeginSeq << p.x << p.y << YAML::EndSeq; };
  out << YAML::BeginMap << YAML::Key << "format_version" << YAML::Value << kWorldFormatVersion;
  out << YAML::Key << "name" << YAML::Value << world.name;
  out << YAML::Key << "defaults" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "rough_specular_threshold_deg" << YAML::Value << world.defaults.rough_specular_threshold / kDeg;
  out << YAML::Key << "smooth_specular_threshold_deg" << YAML::Value << world.defaults.smooth_specular_threshold / kDeg;
  out << YAML::Key << "door_height" << YAML::Value << world.defaults.door_height << YAML::EndMap;
  out << YAML::Key << "surfaces" << YAML::Value << YAML::BeginSeq;
  for (const Surface& s : world.surfaces())
  {
    if (s.id.rfind("door_leaf_", 0) == 0)
      continue;  // closed doors are written as doorways
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "id" << YAML::Value << s.id << YAML::Key << "kind"
        << YAML::Value << s.kind << YAML::Key << "points" << YAML::Value << YAML::BeginSeq;
    for (const Vec2& p : s.points)
      pt(p);
    out << YAML::EndSeq << YAML::Key << "closed" << YAML::Value << s.closed << YAML::Key << "height" << YAML::Value
        << s.height << YAML::Key << "smooth" << YAML::Value << s.smooth << YAML::Key << "intensity" << YAML::Value
        << s.intensity;
    if (s.specular_threshold > 0)
      out << YAML::Key << "specular_threshold_deg" << YAML::Value << s.specular_threshold / kDeg;
    if (!s.bands.empty())
    {
      out << YAML::Key << "bands" << YAML::Value << YAML::BeginSeq;
      for (const auto& b : s.bands)
        out << YAML::Flow << YAML::BeginSeq << b.from << b.to << b.intensity << YAML::EndSeq;
      out << YAML::EndSeq;
    }
    if (!s.windows.empty())
    {
      out << YAML::Key << "windows" << YAML::Value << YAML::BeginSeq;
      for (const auto& w : s.windows)
        out << YAML::Flow << YAML::BeginSeq << w.first << w.second << YAML::EndSeq;
      out << YAML::EndSeq;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::Key << "rooms" << YAML::Value << YAML::BeginSeq;
  for (const Room& r : world.rooms())
  {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "id" << YAML::Value << r.id << YAML::Key << "name"
        << YAML::Value << r.name << YAML::Key << "polygon" << YAML::Value << YAML::BeginSeq;
    for (const Vec2& p : r.polygon)
      pt(p);
    out << YAML::EndSeq << YAML::Key << "doors" << YAML::Value << YAML::Flow << r.doors << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::Key << "doorways" << YAML::Value << YAML::BeginSeq;
  for (const Doorway& d : world.doorways())
  {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "id" << YAML::Value << d.id << YAML::Key << "a" << YAML::Value;
    pt(d.a);
    out << YAML::Key << "b" << YAML::Value;
    pt(d.b);
    out << YAML::Key << "room" << YAML::Value << d.room << YAML::Key << "open" << YAML::Value << d.open << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;

  locale_core::writeTextFileAtomically(path, std::string(out.c_str()) + "\n");
}

}  // namespace locale_world
