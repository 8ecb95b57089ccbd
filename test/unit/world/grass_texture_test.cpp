// The field's procedural grass texture: deterministic from the seed, seamless across the tile,
// with contrast at the scales the tracker uses (pyramid levels 1-2 of ground 5-20 m away), and
// written into the compiled model; a texture the model lacks is a clear error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <mujoco/mujoco.h>

#include "rvio/scenes/grass_texture.h"
#include "rvio/scenes/scene.h"
#include "rvio/sim/world/mujoco_runtime.h"
#include "rvio/sim/world/world.h"

namespace rvio::scenes {
namespace {

double luminance(const TextureImage& t, int x, int y) {
  const uint8_t* p = &t.rgb[(static_cast<size_t>(y) * t.width + x) * 3];
  return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
}

/// Standard deviation of the means of b x b blocks: the contrast left at that scale.
double blockContrast(const TextureImage& t, int b) {
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int y = 0; y + b <= t.height; y += b) {
    for (int x = 0; x + b <= t.width; x += b) {
      double m = 0;
      for (int j = 0; j < b; ++j)
        for (int i = 0; i < b; ++i) m += luminance(t, x + i, y + j);
      m /= b * b;
      sum += m;
      sum2 += m * m;
      ++n;
    }
  }
  return std::sqrt(sum2 / n - (sum / n) * (sum / n));
}

TEST(GrassTexture, SameSeedSameTexelsOtherSeedOthers) {
  const TextureImage a = grassTexture(3, 256), b = grassTexture(3, 256), c = grassTexture(4, 256);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_NE(a.rgb, c.rgb);
  EXPECT_EQ(a.rgb.size(), 256u * 256u * 3u);
}

TEST(GrassTexture, TileIsSeamless) {
  // the step across the tile's edge is no larger than the steps inside it
  const TextureImage t = grassTexture(1, 256);
  double inside = 0, edge = 0;
  for (int y = 0; y < t.height; ++y) {
    inside += std::abs(luminance(t, 128, y) - luminance(t, 127, y));
    edge += std::abs(luminance(t, 0, y) - luminance(t, t.width - 1, y));
  }
  EXPECT_LT(edge, 1.5 * inside);
}

TEST(GrassTexture, HasContrastAtTheTrackingScales) {
  // 2 cm texels: blocks of 4 / 8 / 16 texels are 8 / 16 / 32 cm, 1-4 px at levels 1-2 of ground
  // 5-20 m away (f = 360 px); measured 27 / 26 / 23 DN.
  const TextureImage t = grassTexture(1, 1024);
  for (int b : {4, 8, 16}) {
    const double c = blockContrast(t, b);
    std::printf("contrast of %d-texel blocks: %.1f DN\n", b, c);
    EXPECT_GT(c, 8.0) << "blocks of " << b << " texels";
  }
}

TEST(GrassTexture, BadSizeIsAnError) {
  EXPECT_THROW(grassTexture(1, 100), std::invalid_argument);
  EXPECT_THROW(grassTexture(1, 32), std::invalid_argument);
}

TEST(SceneTextures, FieldGroundCarriesItsTexelsIntoTheModel) {
  const SceneXml field = generateScene({"field", 1, {}});
  ASSERT_EQ(field.textures.size(), 1u);
  const std::string xml = "<mujoco><size nuser_geom=\"1\"/><asset>" + field.assets +
                          "</asset><worldbody>" + field.worldbody + "</worldbody></mujoco>";
  sim::MjModelPtr model = sim::loadModelFromString(xml, "field.xml");
  sim::applySceneTextures(field, model.get());
  const int id = mj_name2id(model.get(), mjOBJ_TEXTURE, field.textures[0].name.c_str());
  ASSERT_GE(id, 0);
  const mjtByte* texels = model->tex_rgb + model->tex_adr[id];
  EXPECT_TRUE(std::equal(field.textures[0].rgb.begin(), field.textures[0].rgb.end(), texels));

  SceneXml wrong = field;
  wrong.textures[0].name = "no_such_tex";
  EXPECT_THROW(sim::applySceneTextures(wrong, model.get()), sim::MujocoError);
  wrong = field;
  wrong.textures[0].width = 512;
  try {
    sim::applySceneTextures(wrong, model.get());
    FAIL() << "a size mismatch must throw";
  } catch (const sim::MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("512x1024"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rvio::scenes
