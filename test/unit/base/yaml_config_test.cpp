#include "rvio/config/yaml_config.h"

#include <gtest/gtest.h>

using namespace rvio::config;

namespace {

struct Settings {
  std::string name;
  double rate_hz = 200.0;
  int count = 3;
  bool enabled = false;
  double fov_deg = 90.0;
  std::string mode = "a";
};

void read(const std::string& text, Settings& s, Diagnostics& diag) {
  YAML::Node root = parseYamlString(text, diag);
  if (!diag.ok()) return;
  MapReader r(root, "", diag);
  r.required("name", s.name);
  r.optional("rate_hz", s.rate_hz, positive());
  r.optional("count", s.count, positiveInt());
  r.optional("enabled", s.enabled);
  r.optional("mode", s.mode, oneOf({"a", "b"}));
  MapReader cam = r.map("camera");
  cam.optional("fov_deg", s.fov_deg, openRange(0.0, 180.0));
  cam.finish();
  r.finish();
}

}  // namespace

TEST(YamlConfig, ReadsValidFileAndKeepsDefaults) {
  Diagnostics diag("t.yaml");
  Settings s;
  read("name: x\nrate_hz: 100\ncamera: {fov_deg: 60}\n", s, diag);
  ASSERT_TRUE(diag.ok()) << ConfigError(diag.issues()).what();
  EXPECT_EQ(s.name, "x");
  EXPECT_DOUBLE_EQ(s.rate_hz, 100.0);
  EXPECT_DOUBLE_EQ(s.fov_deg, 60.0);
  EXPECT_EQ(s.count, 3);
}

TEST(YamlConfig, ReportsEveryProblemWithPosition) {
  Diagnostics diag("bad.yaml");
  Settings s;
  read("rate_hz: -1\ncount: two\nmode: c\ncamera:\n  fov_deg: 200\n  fovv: 1\ntypo: 3\n", s, diag);
  const auto& issues = diag.issues();
  ASSERT_EQ(issues.size(), 7u) << ConfigError(issues).what();
  const std::string all = ConfigError(issues).what();
  EXPECT_NE(all.find("bad.yaml:1:"), std::string::npos) << all;
  EXPECT_NE(all.find("'rate_hz' must be a number > 0, got -1"), std::string::npos) << all;
  EXPECT_NE(all.find("'count' expected an integer, got 'two'"), std::string::npos) << all;
  EXPECT_NE(all.find("'mode' must be one of {a, b}"), std::string::npos) << all;
  EXPECT_NE(all.find("'camera.fov_deg' must be a number in (0, 180)"), std::string::npos) << all;
  EXPECT_NE(all.find("'camera.fovv' is not a known key"), std::string::npos) << all;
  EXPECT_NE(all.find("'typo' is not a known key"), std::string::npos) << all;
  EXPECT_NE(all.find("'name' is required"), std::string::npos) << all;
  EXPECT_THROW(diag.throwIfAny(), ConfigError);
}

TEST(YamlConfig, RejectsEmptyNonMapAndInvalidYaml) {
  for (const char* text : {"", "- 1\n- 2\n", "a: [1, 2\n", "just a string"}) {
    Diagnostics diag("f.yaml");
    Settings s;
    read(text, s, diag);
    EXPECT_FALSE(diag.ok()) << "accepted: " << text;
  }
}

TEST(YamlConfig, MissingFileIsAnIssue) {
  Diagnostics diag("/nonexistent/x.yaml");
  const YAML::Node root = loadYamlFile("/nonexistent/x.yaml", diag);
  EXPECT_FALSE(root.IsDefined() && root.IsMap());
  ASSERT_EQ(diag.issues().size(), 1u);
  EXPECT_NE(diag.issues()[0].str().find("/nonexistent/x.yaml: does not exist"), std::string::npos)
      << diag.issues()[0].str();
}
