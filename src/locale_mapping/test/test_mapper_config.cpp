#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "locale_mapping/mapper_config.h"

using namespace locale_mapping;

namespace
{
std::string refusal(const std::string& yaml)
{
  try
  {
    readMapperConfig(YAML::Load(yaml), "parameter /m/");
  }
  catch (const std::invalid_argument& e)
  {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(MapperConfig, TheRobotsConfigurationGivesEachPluginItsGrid)
{
  const MapperConfig c = loadMapperConfig(std::string(LOCALE_MAPPING_CONFIG) + "/rome_sensors.yaml");
  ASSERT_EQ(c.plugins.size(), 4u);
  EXPECT_EQ(c.locale_frame, "odom");
  EXPECT_EQ(c.geometry, locale_core::GridGeometry());
  const PluginConfig& sonar = c.plugins[0];
  EXPECT_EQ(sonar.type, kSonarPlugin);
  EXPECT_EQ(sonar.topics.size(), 24u);
  EXPECT_EQ(sonar.grid.model, locale_core::SensorModelKind::kRange);
  EXPECT_EQ(c.plugins[1].grid.model, locale_core::SensorModelKind::kProximity);
  EXPECT_EQ(c.plugins[1].grid.line_length, 0.0);
  EXPECT_EQ(c.plugins[2].grid.model, locale_core::SensorModelKind::kContact);
  const PluginConfig& vision = c.plugins[3];
  EXPECT_EQ(vision.grid.model, locale_core::SensorModelKind::kRange);
  EXPECT_DOUBLE_EQ(vision.lmv.max_depth, 6.0);
  EXPECT_EQ(vision.image_transport, "raw");
  EXPECT_EQ(c.pluginOf("camera/left/image_raw"), &vision);
  EXPECT_EQ(c.pluginOf("ir/3"), &c.plugins[1]);
  EXPECT_EQ(c.pluginOf("scan"), nullptr);
}

TEST(MapperConfig, RulesAndPluginOptionsReachTheSpecs)
{
  const MapperConfig c = readMapperConfig(YAML::Load("hit_increment: 4\nplugins: [{name: laser, type: "
                                                     "locale_mapping::LaserPlugin}, {name: ir, type: "
                                                     "locale_mapping::InfraredPlugin}]\n"
                                                     "laser: {topics: [scan], beam_step: 3, range_limit: 8,"
                                                     " no_return_clear: 0}\n"
                                                     "ir: {topics: [ir/0], line_length: 0.4, detection_increment: 2}\n"),
                                          "");
  EXPECT_EQ(c.plugins[0].beam_step, 3);
  EXPECT_EQ(c.plugins[0].grid.rules.hit_increment, 4);
  EXPECT_DOUBLE_EQ(c.plugins[0].grid.limits.range_limit, 8.0);
  EXPECT_DOUBLE_EQ(c.plugins[0].grid.limits.no_return_clear, 0.0);
  EXPECT_TRUE(std::isinf(c.plugins[1].grid.limits.no_return_clear));  // not a range sensor's option
  EXPECT_DOUBLE_EQ(c.plugins[1].grid.line_length, 0.4);
  EXPECT_EQ(c.plugins[1].grid.infrared.detection_increment, 2);
}

TEST(MapperConfig, ProblemsNameTheKey)
{
  const std::string ok = "plugins: [{name: sonar, type: locale_mapping::SonarPlugin}]\nsonar: {topics: [sonar/0]}\n";
  EXPECT_EQ(refusal(ok), "");
  EXPECT_NE(refusal("sonar: {topics: [a]}").find("parameter /m/plugins is missing"), std::string::npos);
  EXPECT_NE(refusal("plugins: [{name: sonar, type: locale_mapping::SonarPlugin}]").find("/m/sonar/topics"),
            std::string::npos);
  EXPECT_NE(refusal(ok + "resolution: -0.2\n").find("resolution"), std::string::npos);
  EXPECT_NE(refusal(ok + "tf_wait: 0\n").find("/m/tf_wait"), std::string::npos);
  EXPECT_NE(refusal(ok + "miss_decrement: 20\n").find("/m/miss_decrement must be within 1..15"), std::string::npos);
  EXPECT_NE(refusal("plugins: [{name: l, type: locale_mapping::LaserPlugin}]\nl: {topics: [s], beam_step: 0}")
                .find("/m/l/beam_step"),
            std::string::npos);
  EXPECT_NE(refusal("plugins: [{name: l, type: locale_mapping::LaserPlugin}]\nl: {topics: [s], range_limit: -2}")
                .find("/m/l/range_limit must be within"),
            std::string::npos);
  EXPECT_NE(refusal("plugins: [{name: sonar, type: locale_mapping::SonarPlugin}]\n"
                    "sonar: {topics: [sonar/0], no_return_clear: -1}").find("/m/sonar/no_return_clear"),
            std::string::npos);
  EXPECT_NE(refusal("plugins: [{name: v, type: locale_mapping::VisionPlugin}]\nv: {topics: [c], max_depth: x}")
                .find("/m/v/max_depth must be a number"),
            std::string::npos);
  EXPECT_NE(refusal("plugins: [{name: v, type: locale_mapping::VisionPlugin}]\nv: {topics: [c], image_transport: theora}")
                .find("/m/v/image_transport must be raw or compressed, got 'theora'"),
            std::string::npos);
  EXPECT_NE(refusal("plugins: [{name: a b, type: locale_mapping::SonarPlugin}]").find("plugins[0]"),
            std::string::npos);
  EXPECT_NE(refusal("plugins: [{name: s, type: T}, {name: s, type: T}]\ns: {topics: [x]}").find("twice"),
            std::string::npos);
  EXPECT_THROW(loadMapperConfig("/nonexistent/mapper.yaml"), std::invalid_argument);
}

TEST(MapperConfig, ATopicPatternRenamesTheListedTopics)
{
  const MapperConfig c = readMapperConfig(YAML::Load(R"(
plugins:
  - {name: sonar, type: locale_mapping::SonarPlugin}
  - {name: bumper, type: locale_mapping::BumperPlugin}
  - {name: laser, type: locale_mapping::LaserPlugin}
sonar: {topics: [sonar/0, sonar/1, sonar/2], topic_pattern: "/robot/range_{k}"}
bumper: {topics: [bumper/front, bumper/back], topic_pattern: "base/{name}_bumper"}
laser: {topics: [scan], topic_pattern: front_laser/scan}
)"), "parameter /m/");
  EXPECT_EQ(c.plugins[0].topics, (std::vector<std::string>{ "/robot/range_0", "/robot/range_1", "/robot/range_2" }));
  EXPECT_EQ(c.plugins[1].topics, (std::vector<std::string>{ "base/front_bumper", "base/back_bumper" }));
  EXPECT_EQ(c.plugins[2].topics, (std::vector<std::string>{ "front_laser/scan" }));
  const std::string two = R"(
plugins: [{name: sonar, type: locale_mapping::SonarPlugin}]
sonar: {topics: [sonar/0, sonar/1], topic_pattern: )";
  EXPECT_NE(refusal(two + "sonar}").find("parameter /m/sonar/topic_pattern must name a topic, with {k}"), std::string::npos)
      << "two topics, one name";
  EXPECT_NE(refusal(two + "\"sonar/\"}").find("sonar/topic_pattern"), std::string::npos);
  EXPECT_NE(refusal(two + "[a, b]}").find("sonar/topic_pattern must be a string"), std::string::npos);
}
