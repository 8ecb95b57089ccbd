// Tests for the rules rvio::config adds to YAML (base/src/config/yaml_config.cpp): one document,
// each key once, no anchors or aliases, bounded nesting, bounded reads, at most 20 problems shown.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "rvio/config/yaml_config.h"

using namespace rvio::config;

namespace {

constexpr size_t kMaxYamlDepth = 64;  // the most a settings file may nest (yaml_config.cpp)

/// Every issue of parsing `text` as one message ("" when it parses).
std::string problems(const std::string& text) {
  Diagnostics diag("s.yaml");
  parseYamlString(text, diag);
  return diag.ok() ? "" : ConfigError(diag.issues()).what();
}

}  // namespace

TEST(YamlStrictness, AcceptsOneDocumentWithMarkers) {
  EXPECT_EQ(problems("---\na: 1\nb: [1, 2]\nc: {d: 1}\n...\n"), "");
}

TEST(YamlStrictness, DuplicateKeyNamesLineAndKey) {
  EXPECT_EQ(problems("a: 1\nb: 2\na: 3\n"),
            "s.yaml:3:1: 'a' appears twice in the same map (first on line 1): give each key once");
}

TEST(YamlStrictness, DuplicateKeyInANestedMapNamesItsPath) {
  EXPECT_EQ(problems("cam:\n  list:\n    - x: 1\n      x: 2\n"),
            "s.yaml:4:7: 'cam.list[0].x' appears twice in the same map (first on line 3): give "
            "each key once");
  EXPECT_EQ(problems("a: {x: 1, y: 2}\nb: {x: 1, y: 2}\n"), "");  // same keys in other maps
}

TEST(YamlStrictness, SecondDocumentIsAnError) {
  EXPECT_EQ(problems("a: 1\n---\nb: 2\n"),
            "s.yaml:2:1: a second YAML document starts here: a settings file holds one document "
            "(remove the '---' line and what follows, or merge the two)");
  EXPECT_NE(problems("a: 1\n---\n"), "");
}

TEST(YamlStrictness, AnchorsAndAliasesAreRefused) {
  const std::string all = problems("a: &x [1, 2]\nb: *x\n");
  EXPECT_NE(all.find("s.yaml:1:4: 'a' uses an anchor (&name): anchors (&name) and aliases "
                     "(*name) are not allowed"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("s.yaml:2:4: 'b' uses an alias (*name)"), std::string::npos) << all;
}

TEST(YamlStrictness, BillionLaughsIsRefusedAtOnce) {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 10; ++i) {
    const std::string p = "*a" + std::to_string(i - 1);
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [" + p + ", " + p + ", " + p +
            ", " + p + ", " + p + ", " + p + ", " + p + ", " + p + ", " + p + ", " + p + "]\n";
  }
  EXPECT_NE(problems(text).find("anchors (&name) and aliases (*name) are not allowed"),
            std::string::npos);
}

TEST(YamlStrictness, NestingDepthIsBoundedWithAMessageSayingSo) {
  std::string ok = "a: ", deep = "a: ";
  for (size_t i = 1; i < kMaxYamlDepth; ++i) ok += "[";
  for (size_t i = 1; i < kMaxYamlDepth; ++i) ok += "]";
  EXPECT_EQ(problems(ok), "");
  deep += std::string(10000, '[') + std::string(10000, ']');
  EXPECT_EQ(problems(deep),
            "s.yaml:1:67: nests maps and lists deeper than 64 levels, the most a settings file "
            "may have");
}

TEST(YamlStrictness, KeysMustBeScalars) {
  EXPECT_NE(problems("? [1, 2]\n: 3\n").find("a key must be a plain name, not a list or a map"),
            std::string::npos);
}

TEST(YamlStrictness, ParseErrorNamesFileLineAndColumn) {
  EXPECT_EQ(problems("a: 1\nb: [1, 2\n"),
            "s.yaml:3:1: is not valid YAML: end of sequence flow not found");
}

TEST(YamlStrictness, AtMostTwentyProblemsAreShown) {
  std::string text;
  for (int i = 0; i < 10000; ++i) text += "k" + std::to_string(i) + ": 1\n";
  Diagnostics diag("many.yaml");
  MapReader r(parseYamlString(text, diag), "", diag);
  int known = 0;
  r.optional("known", known);
  r.finish();
  ASSERT_EQ(diag.issues().size(), 10000u);
  const std::string all = ConfigError(diag.issues()).what();
  EXPECT_EQ(std::count(all.begin(), all.end(), '\n'), 20) << all;
  EXPECT_NE(all.find("many.yaml:20:1: 'k19' is not a known key"), std::string::npos) << all;
  EXPECT_EQ(all.find("'k20'"), std::string::npos) << all;
  EXPECT_NE(all.find("\n... and 9980 more problems in many.yaml"), std::string::npos) << all;
}

TEST(YamlStrictness, FilesThatAreNotFilesAreNamed) {
  const std::string dir = std::string(RVIO_TEST_TMP_DIR) + "/yaml_strictness_dir.yaml";
  std::filesystem::create_directories(dir);
  for (const auto& [path, expected] :
       {std::pair<std::string, std::string>{dir, dir + ": is a directory, not a file"},
        {"/dev/zero", "/dev/zero: is not a regular file (a device, FIFO or socket)"}}) {
    Diagnostics diag(path);
    loadYamlFile(path, diag);
    ASSERT_EQ(diag.issues().size(), 1u);
    EXPECT_EQ(diag.issues()[0].str(), expected);
  }
}
