// Scene generators: deterministic from the seed, radar reflectivity on every geom, static geoms
// directly in the worldbody, switchable lights, parameter errors; and a daylight forest frame
// with enough FAST corners spread over the image for the tracker.
#include <gtest/gtest.h>

#include <opencv2/features2d.hpp>
#include <regex>

#include "rvio/scenes/scene.h"
#include "rvio/sim/render/camera_imager.h"
#include "support/camera_rig.h"

namespace rvio::scenes {
namespace {

const std::vector<std::string> kTypes = {"flat", "forest", "indoor", "fog_rooms", "field"};

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(SceneGenerators, AllRegisteredAndDeterministic) {
  const std::vector<std::string> types = sceneTypes();
  for (const auto& t : kTypes) {
    EXPECT_NE(std::find(types.begin(), types.end(), t), types.end()) << t;
    const SceneXml a = generateScene({t, 7, {}}), b = generateScene({t, 7, {}});
    EXPECT_EQ(a.worldbody, b.worldbody) << t;
    EXPECT_EQ(a.assets, b.assets) << t;
    if (t != "flat") {
      EXPECT_NE(a.worldbody, generateScene({t, 8, {}}).worldbody) << t << ": seed ignored";
    }
  }
}

TEST(SceneGenerators, EveryGeomHasReflectivityAndLivesInTheWorldbody) {
  for (const auto& t : kTypes) {
    const SceneXml s = generateScene({t, 1, {}});
    const int geoms = count(s.worldbody, "<geom ");
    EXPECT_GT(geoms, 0) << t;
    EXPECT_EQ(count(s.worldbody, " user=\""), geoms) << t;
    EXPECT_EQ(count(s.worldbody, "<body"), 0) << t;
    const int lights = count(s.worldbody, "<light ");
    EXPECT_GE(lights, 1) << t;
    EXPECT_LE(lights, 6) << t << ": GL renders 8 lights; headlight and onboard need two";
    EXPECT_EQ(count(s.worldbody, "name=\"scene_light_"), lights) << t;
    // and MuJoCo compiles it
    EXPECT_NO_THROW(test::CameraRig rig(s)) << t;
  }
}

TEST(SceneGenerators, FieldGroundIsALowReflector) {
  const SceneXml s = generateScene({"field", 1, {}});
  const std::regex ground("name=\"ground\"[^>]*user=\"([0-9.e-]+)\"");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(s.worldbody, m, ground));
  EXPECT_LE(std::stod(m[1]), 0.05);
  EXPECT_LT(count(s.worldbody, "<geom "), 25) << "an open field has very few objects";
}

TEST(SceneGenerators, ForestLaneIsFreeOfObstacles) {
  const SceneXml s = generateScene({"forest", 2, {{"lane_a_m", 30}, {"lane_b_m", 20},
                                                  {"lane_width_m", 4}}});
  const std::regex pos("name=\"(tree|clutter)[0-9]+\"[^>]*size=\"([0-9.]+)[^\"]*\" pos=\"([-0-9.]+) ([-0-9.]+)");
  int checked = 0;
  for (std::sregex_iterator it(s.worldbody.begin(), s.worldbody.end(), pos), end; it != end; ++it) {
    const double x = std::stod((*it)[3]), y = std::stod((*it)[4]);
    // on the lane's axes the lane centre is at |x| = 30 (y = 0) and |y| = 20 (x = 0)
    if (std::abs(y) < 0.5) {
      EXPECT_GT(std::abs(std::abs(x) - 30), 2.0) << x << " " << y;
    }
    if (std::abs(x) < 0.5) {
      EXPECT_GT(std::abs(std::abs(y) - 20), 2.0) << x << " " << y;
    }
    ++checked;
  }
  EXPECT_GT(checked, 300);
}

TEST(SceneGenerators, BadParametersAreNamed) {
  try {
    generateScene({"forest", 1, {{"tress", 3}}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tress"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("trees"), std::string::npos);
  }
  EXPECT_THROW(generateScene({"indoor", 1, {{"door_m", 9}}}), std::invalid_argument);
  EXPECT_THROW(generateScene({"field", 1, {{"size_m", -1}}}), std::invalid_argument);
  EXPECT_THROW(generateScene({"forest", 1, {{"lane_a_m", 5}}}), std::invalid_argument);
}

TEST(SceneGenerators, DaylightForestFrameHasCornersSpreadOverTheImage) {
  test::CameraRig rig(generateScene({"forest", 1, {}}));
  rig.lookAlongX({0, 0.3, 1.5});
  sensors::CameraSettings cs;  // 720x540, 90 degrees, daylight, noise on
  sim::CameraImager cam(rig.model(), "cam0", cs, 1);
  const cv::Mat img = cam.renderImage(rig.data(), 0);
  std::vector<cv::KeyPoint> kps;
  cv::FAST(img, kps, 20, true);
  EXPECT_GE(kps.size(), 100u);
  // spread: corners in at least 10 of the 16 cells of a 4x4 grid (the sky has none)
  std::set<int> cells;
  for (const auto& kp : kps) {
    cells.insert(static_cast<int>(4 * kp.pt.y / img.rows) * 4 + static_cast<int>(4 * kp.pt.x / img.cols));
  }
  EXPECT_GE(cells.size(), 10u);
}

}  // namespace
}  // namespace rvio::scenes
