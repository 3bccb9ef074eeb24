#include "locale_mapping/mapper_config.h"

#include <cmath>
#include <stdexcept>

#include "locale_core/locale_map_io.h"

namespace locale_mapping
{
namespace
{
/// Reads the keys of one YAML map, each error naming `where` + its key path.
class Keys
{
public:
  Keys(const YAML::Node& node, std::string where, std::string path) : node_(node), where_(std::move(where)), path_(std::move(path)) {}

  std::string name(const std::string& key) const { return where_ + path_ + key; }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const
  {
    throw std::invalid_argument(name(key) + " " + what);
  }
  bool has(const std::string& key) const { return node_.IsMap() && node_[key]; }

  template <class T>
  T get(const std::string& key, const T& fallback, const char* kind) const
  {
    if (!has(key))
      return fallback;
    try
    {
      return node_[key].as<T>();
    }
    catch (const YAML::Exception&)
    {
      fail(key, std::string("must be ") + kind);
    }
  }
  double number(const std::string& key, double fallback) const { return get<double>(key, fallback, "a number"); }
  int integer(const std::string& key, int fallback) const { return get<int>(key, fallback, "an integer"); }
  bool flag(const std::string& key, bool fallback) const { return get<bool>(key, fallback, "true or false"); }
  std::string text(const std::string& key, const std::string& fallback) const
  {
    return get<std::string>(key, fallback, "a string");
  }
  std::vector<std::string> list(const std::string& key) const
  {
    return get<std::vector<std::string>>(key, {}, "a list of topic names");
  }
  double positive(const std::string& key, double fallback) const
  {
    const double v = number(key, fallback);
    if (!(v > 0.0) || !std::isfinite(v))
      fail(key, "must be > 0, got " + std::to_string(v));
    return v;
  }
  int increment(const std::string& key, int fallback) const
  {
    const int v = integer(key, fallback);
    if (v < 1 || v > locale_core::kMaxCertainty)
      fail(key, "must be within 1..15, got " + std::to_string(v));
    return v;
  }

private:
  const YAML::Node node_;
  std::string where_, path_;
};

/// The topics renamed by `pattern`: `{k}` is a topic's index in the list, `{name}` the last part of its
/// name; a pattern with neither renames a list of one topic.
std::vector<std::string> renamed(const std::vector<std::string>& topics, const std::string& pattern, const Keys& keys)
{
  const bool by_index = pattern.find("{k}") != std::string::npos;
  const bool by_name = pattern.find("{name}") != std::string::npos;
  if (pattern.empty() || pattern.back() == '/' || (!by_index && !by_name && topics.size() != 1))
    keys.fail("topic_pattern", "must name a topic, with {k} (the index) or {name} (the last part of the listed "
                               "name) when more than one topic is listed, got '" + pattern + "'");
  std::vector<std::string> out;
  for (size_t i = 0; i < topics.size(); ++i)
  {
    const std::string& topic = topics[i];
    std::string t = pattern;
    for (const auto& [field, value] : { std::pair<std::string, std::string>{ "{k}", std::to_string(i) },
                                        { "{name}", topic.substr(topic.find_last_of('/') + 1) } })
      for (size_t at = t.find(field); at != std::string::npos; at = t.find(field, at + value.size()))
        t.replace(at, field.size(), value);
    out.push_back(t);
  }
  return out;
}

locale_core::SensorModelKind modelOf(const std::string& type)
{
  if (type == kInfraredPlugin)
    return locale_core::SensorModelKind::kProximity;
  if (type == kBumperPlugin)
    return locale_core::SensorModelKind::kContact;
  return locale_core::SensorModelKind::kRange;  // sonar, laser beams, camera lines of sight
}

PluginConfig readPlugin(const YAML::Node& root, const std::string& where, const MapperConfig& mapper,
                        const std::string& name, const std::string& type)
{
  PluginConfig p;
  p.name = name;
  p.type = type;
  const Keys keys(root[name] ? root[name] : YAML::Node(YAML::NodeType::Map), where, name + "/");
  p.topics = keys.list("topics");
  if (p.topics.empty())
    keys.fail("topics", "must be a non-empty list of topic names");
  if (keys.has("topic_pattern"))
    p.topics = renamed(p.topics, keys.text("topic_pattern", ""), keys);
  p.grid.name = name;
  p.grid.model = modelOf(type);
  p.grid.rules = mapper.rules;
  if (type == kInfraredPlugin)
  {
    p.grid.infrared.detection_increment = keys.increment("detection_increment", p.grid.infrared.detection_increment);
    p.grid.infrared.no_detection_decrement =
        keys.increment("no_detection_decrement", p.grid.infrared.no_detection_decrement);
    p.grid.line_length = keys.number("line_length", 0.0);
    if (!(p.grid.line_length >= 0.0 && p.grid.line_length <= locale_core::kMaxRayLength))
      keys.fail("line_length", "must be >= 0 m (0: each reading's max_range)");
  }
  else if (type == kBumperPlugin)
    p.grid.bumper.contact_increment = keys.increment("contact_increment", p.grid.bumper.contact_increment);
  if (type == kSonarPlugin || type == kLaserPlugin)
  {
    locale_core::RangeLimits& limits = p.grid.limits;
    limits.range_limit = keys.number("range_limit", limits.range_limit);
    limits.no_return_clear = keys.number("no_return_clear", limits.no_return_clear);
    try
    {
      limits.validate();
    }
    catch (const std::invalid_argument& e)
    {
      throw std::invalid_argument(keys.name(e.what()));  // the message starts with the field's name
    }
  }
  if (type == kLaserPlugin)
  {
    p.beam_step = keys.integer("beam_step", 1);
    if (p.beam_step < 1)
      keys.fail("beam_step", "must be >= 1 (1: every beam), got " + std::to_string(p.beam_step));
  }
  else if (type == kVisionPlugin)
  {
    locale_vision::LmvOptions& o = p.lmv;
    o.scanline_rows = keys.integer("scanline_rows", o.scanline_rows);
    o.edge_threshold = static_cast<float>(keys.number("edge_threshold", o.edge_threshold));
    o.window_rows = keys.integer("window_rows", o.window_rows);
    o.min_trace_rows = keys.integer("min_trace_rows", o.min_trace_rows);
    o.link_radius = keys.integer("link_radius", o.link_radius);
    o.max_fit_rms = keys.number("max_fit_rms", o.max_fit_rms);
    o.min_speed = keys.number("min_speed", o.min_speed);
    o.max_turn_rate = keys.number("max_turn_rate", o.max_turn_rate);
    o.max_speed_change = keys.number("max_speed_change", o.max_speed_change);
    o.min_depth = keys.number("min_depth", o.min_depth);
    o.max_depth = keys.number("max_depth", o.max_depth);
    try
    {
      o.validate();
    }
    catch (const std::invalid_argument& e)
    {
      throw std::invalid_argument("parameters under " + keys.name("") + ": " + e.what());
    }
    p.forward_topics = keys.list("forward_topics");
    p.odom_topic = keys.text("odom_topic", p.odom_topic);
    p.base_frame = keys.text("base_frame", p.base_frame);
    p.debug_images = keys.flag("debug_images", p.debug_images);
    p.image_transport = keys.text("image_transport", p.image_transport);
    if (p.image_transport != "raw" && p.image_transport != "compressed")
      keys.fail("image_transport", "must be raw or compressed, got '" + p.image_transport + "'");
  }
  p.grid.validate();
  return p;
}
}  // namespace

const PluginConfig* MapperConfig::pluginOf(const std::string& topic) const
{
  for (const PluginConfig& p : plugins)
  {
    for (const std::string& t : p.topics)
      if (t == topic)
        return &p;
    for (const std::string& t : p.forward_topics)
      if (t == topic)
        return &p;
  }
  return nullptr;
}

MapperConfig readMapperConfig(const YAML::Node& root, const std::string& where)
{
  MapperConfig c;
  const Keys keys(root, where, "");
  c.locale_frame = keys.text("locale_frame", c.locale_frame);
  if (c.locale_frame.empty())
    keys.fail("locale_frame", "must not be empty");
  c.geometry.width = keys.integer("grid_width", c.geometry.width);
  c.geometry.height = keys.integer("grid_height", c.geometry.height);
  c.geometry.resolution = keys.number("resolution", c.geometry.resolution);
  c.geometry.origin_x = keys.number("origin_x", c.geometry.origin_x);
  c.geometry.origin_y = keys.number("origin_y", c.geometry.origin_y);
  try
  {
    c.geometry.validate();
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument(where + "grid_width/grid_height/resolution/origin_*: " + e.what());
  }
  c.rules.hit_increment = keys.increment("hit_increment", c.rules.hit_increment);
  c.rules.miss_decrement = keys.increment("miss_decrement", c.rules.miss_decrement);
  c.rules.growth_rate_operator = keys.flag("growth_rate_operator", c.rules.growth_rate_operator);
  c.max_reading_age = keys.positive("max_reading_age", c.max_reading_age);
  c.tf_wait = keys.positive("tf_wait", c.tf_wait);
  c.update_rate = keys.positive("update_rate", c.update_rate);
  c.publish_rate = keys.positive("publish_rate", c.publish_rate);
  c.save_directory = keys.text("save_directory", "");
  c.start_scanning = keys.flag("start_scanning", c.start_scanning);

  if (!keys.has("plugins"))
    keys.fail("plugins", "is missing: give a list of {name, type}");
  const YAML::Node list = root["plugins"];
  if (!list.IsSequence() || list.size() == 0)
    keys.fail("plugins", "must be a non-empty list of {name, type}");
  for (std::size_t i = 0; i < list.size(); ++i)
  {
    const std::string entry = "plugins[" + std::to_string(i) + "]";
    const YAML::Node n = list[i];
    if (!n.IsMap() || !n["name"] || !n["type"] || !n["name"].IsScalar() || !n["type"].IsScalar())
      keys.fail(entry, "must be {name: <string>, type: <string>}");
    const std::string name = n["name"].as<std::string>(), type = n["type"].as<std::string>();
    try
    {
      locale_core::validateMapName(name, "plugin name");  // it names topics and saved frames
    }
    catch (const std::invalid_argument& e)
    {
      keys.fail(entry, e.what());
    }
    for (const PluginConfig& other : c.plugins)
      if (other.name == name)
        keys.fail("plugins", "names plugin '" + name + "' twice");
    c.plugins.push_back(readPlugin(root, where, c, name, type));
  }
  return c;
}

MapperConfig loadMapperConfig(const std::string& path)
{
  YAML::Node root;
  try
  {
    root = YAML::LoadFile(path);
  }
  catch (const YAML::BadFile&)
  {
    throw std::invalid_argument(path + ": cannot be read");
  }
  catch (const YAML::Exception& e)
  {
    throw std::invalid_argument(path + ": not YAML: " + e.what());
  }
  return readMapperConfig(root, path + ": ");
}

}  // namespace locale_mapping
