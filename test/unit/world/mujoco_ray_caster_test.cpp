// The MuJoCo ray caster: same hits as mj_ray, normals, reflectivity, moving-target velocity.
#include "rvio/sim/world/mujoco_ray_caster.h"

#include <gtest/gtest.h>

#include <sstream>

#include "rvio/sensors/radar/radar_model.h"
#include "rvio/core/random.h"
#include "rvio/sim/world/mujoco_runtime.h"
#include "rvio/sim/world/world.h"

namespace rvio::sim {
namespace {

// A small world with every primitive type, a moving body, a quadrotor-like body in group 3 and an
// invisible geom. `visual` is inserted as is (fog, lights), so variants differ only in rendering.
std::string testWorldXml(const std::string& visual = "", const std::string& light = "") {
  std::ostringstream x;
  x << "<mujoco><size nuser_geom=\"1\"/>" << visual << "<worldbody>" << light
    << "<geom name=\"ground\" type=\"plane\" size=\"50 50 0.1\" user=\"0.1\"/>\n";
  for (int k = 0; k < 40; ++k) {
    const double px = -15 + (k % 8) * 4.1, py = -12 + (k / 8) * 5.3;
    const char* types[] = {"cylinder", "capsule", "box", "sphere", "ellipsoid"};
    const char* sizes[] = {"0.3 2", "0.25 1.5", "0.4 0.6 1.2", "0.7", "0.5 0.8 1.1"};
    x << "<geom type=\"" << types[k % 5] << "\" size=\"" << sizes[k % 5] << "\" pos=\"" << px
      << " " << py << " " << 1.0 + 0.1 * (k % 3) << "\" euler=\"" << 7 * k << " " << 3 * k
      << " " << 11 * k << "\" user=\"" << 0.2 + 0.01 * k << "\"/>\n";
  }
  x << "<geom name=\"ghost\" type=\"box\" size=\"1 1 1\" pos=\"0 3 1\" rgba=\"1 0 0 0\"/>\n"
    << "<body name=\"mover\" pos=\"6 0 1.5\"><freejoint/>"
    << "<geom name=\"mover_box\" type=\"box\" size=\"0.5 0.5 0.5\" user=\"0.9\"/></body>\n"
    << "<body name=\"quad\" pos=\"0 0 1.5\"><freejoint/>"
    << "<geom type=\"box\" size=\"0.2 0.2 0.05\" group=\"3\"/></body>\n"
    << "</worldbody></mujoco>";
  return x.str();
}

struct World {
  MjModelPtr model;
  MjDataPtr data;
  explicit World(const std::string& xml) : model(loadModelFromString(xml)), data(makeData(model.get())) {
    mj_forward(model.get(), data.get());
  }
};

TEST(MujocoRayCaster, SameHitsAsMjRay) {
  installMujocoHandlers();
  World w(testWorldXml());
  const mjModel* m = w.model.get();
  const MujocoRayCaster caster(m, w.data.get());
  EXPECT_GT(caster.staticGridGeoms(), 30);
  const rvio::RandomStream rng(5, "rays");
  const mjtByte groups[6] = {1, 1, 1, 0, 0, 0};
  int hits = 0;
  for (uint64_t k = 0; k < 4000; ++k) {
    const Eigen::Vector3d o(-18 + 36 * rng.uniform(k, 0), -15 + 30 * rng.uniform(k, 1),
                            0.2 + 3 * rng.uniform(k, 2));
    const Eigen::Vector3d d =
        Eigen::Vector3d(rng.normal(k, 3), rng.normal(k, 4), 0.3 * rng.normal(k, 5)).normalized();
    int gid = -1;
    const double ref = mj_ray(m, w.data.get(), o.data(), d.data(), groups, 1, -1, &gid);
    const sensors::RayHit h = caster.cast(o, d, 1e3);
    ASSERT_EQ(h.target_id, gid) << "ray " << k;
    if (gid >= 0) {
      ++hits;
      EXPECT_NEAR(h.distance, ref, 1e-9);
    }
  }
  EXPECT_GT(hits, 2000);
}

TEST(MujocoRayCaster, ExcludesGroup3AndInvisibleGeoms) {
  installMujocoHandlers();
  World w(testWorldXml());
  const MujocoRayCaster caster(w.model.get(), w.data.get());
  // from inside the quad's box, straight down: the ground, not the quad
  sensors::RayHit h = caster.cast({0, 0, 1.5}, -Eigen::Vector3d::UnitZ(), 100);
  EXPECT_EQ(h.target_id, mj_name2id(w.model.get(), mjOBJ_GEOM, "ground"));
  EXPECT_NEAR(h.distance, 1.5, 1e-12);
  EXPECT_NEAR(h.reflectivity, 0.1, 1e-12);
  EXPECT_LT((h.normal_I - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  // through the invisible box at y = 3
  h = caster.cast({0, 0, 1}, Eigen::Vector3d::UnitY(), 4.5);
  EXPECT_NE(h.target_id, mj_name2id(w.model.get(), mjOBJ_GEOM, "ghost"));
  // beyond max distance: a miss
  EXPECT_FALSE(caster.cast({0, 0, 1.5}, -Eigen::Vector3d::UnitZ(), 1.4).hit());
}

TEST(MujocoRayCaster, NormalsOfPrimitives) {
  installMujocoHandlers();
  const std::string xml =
      "<mujoco><worldbody>"
      "<geom name=\"b\" type=\"box\" size=\"1 1 1\" pos=\"5 0 0\" euler=\"0 0 30\"/>"
      "<geom name=\"c\" type=\"cylinder\" size=\"0.5 2\" pos=\"0 5 0\"/>"
      "<geom name=\"s\" type=\"sphere\" size=\"1\" pos=\"0 -5 0\"/>"
      "<geom name=\"k\" type=\"capsule\" size=\"0.5 1\" pos=\"0 0 -5\" euler=\"90 0 0\"/>"
      "</worldbody></mujoco>";
  World w(xml);
  const MujocoRayCaster caster(w.model.get(), w.data.get());
  const double c30 = std::cos(M_PI / 6), s30 = std::sin(M_PI / 6);
  sensors::RayHit h = caster.cast({0, 0, 0}, Eigen::Vector3d::UnitX(), 100);  // box face, 30° yaw
  EXPECT_LT((h.normal_I - Eigen::Vector3d(-c30, -s30, 0)).norm(), 1e-9);
  h = caster.cast({0, 0, 0.3}, Eigen::Vector3d::UnitY(), 100);  // cylinder side
  EXPECT_LT((h.normal_I - Eigen::Vector3d(0, -1, 0)).norm(), 1e-9);
  EXPECT_NEAR(h.distance, 4.5, 1e-9);
  h = caster.cast({0.1, 5, 4}, -Eigen::Vector3d::UnitZ(), 100);  // cylinder top cap
  EXPECT_LT((h.normal_I - Eigen::Vector3d(0, 0, 1)).norm(), 1e-9);
  EXPECT_NEAR(h.distance, 2.0, 1e-9);
  const Eigen::Vector3d d = Eigen::Vector3d(0.1, -1, 0.05).normalized();
  h = caster.cast({0, 0, 0}, d, 100);  // sphere: normal = (p − c)/r
  EXPECT_LT((h.normal_I - (h.point_I - Eigen::Vector3d(0, -5, 0)).normalized()).norm(), 1e-9);
  h = caster.cast({0.2, 0.7, 0}, -Eigen::Vector3d::UnitZ(), 100);  // capsule along y: side
  ASSERT_TRUE(h.hit());
  EXPECT_NEAR(h.distance, 5.0 - std::sqrt(0.25 - 0.04), 1e-9);
  EXPECT_LT((h.normal_I - (h.point_I - Eigen::Vector3d(0, h.point_I.y(), -5)) / 0.5).norm(), 1e-9);
}

TEST(MujocoRayCaster, VelocityOfAMovingTargetAtTheHitPoint) {
  installMujocoHandlers();
  World w(testWorldXml());
  const mjModel* m = w.model.get();
  mjData* d = w.data.get();
  const int body = mj_name2id(m, mjOBJ_BODY, "mover");
  const int dof = m->jnt_dofadr[m->body_jntadr[body]];
  // free joint: linear velocity in the world, angular in the body frame (identity here)
  const Eigen::Vector3d v(-2.0, 0.3, 0.1), omega(0.2, -0.4, 1.0);
  for (int i = 0; i < 3; ++i) {
    d->qvel[dof + i] = v[i];
    d->qvel[dof + 3 + i] = omega[i];
  }
  mj_forward(m, d);
  const MujocoRayCaster caster(m, d);
  const Eigen::Vector3d origin(3.0, 0.2, 1.6);
  const sensors::RayHit h = caster.cast(origin, Eigen::Vector3d::UnitX(), 100);
  ASSERT_EQ(h.target_id, mj_name2id(m, mjOBJ_GEOM, "mover_box"));
  EXPECT_NEAR(h.reflectivity, 0.9, 1e-12);
  const Eigen::Vector3d centre(6, 0, 1.5);
  const Eigen::Vector3d expected = v + omega.cross(h.point_I - centre);
  EXPECT_LT((h.velocity_I - expected).norm(), 1e-9) << h.velocity_I.transpose();
  // static geometry does not move
  EXPECT_EQ(caster.cast(origin, -Eigen::Vector3d::UnitZ(), 100).velocity_I, Eigen::Vector3d::Zero());
}

TEST(MujocoRayCaster, GridAndBruteForceAgree) {
  installMujocoHandlers();
  World w(testWorldXml());
  MujocoRayCasterOptions brute;
  brute.use_grid = false;
  const MujocoRayCaster fast(w.model.get(), w.data.get()), slow(w.model.get(), w.data.get(), brute);
  EXPECT_EQ(slow.staticGridGeoms(), 0);
  const rvio::RandomStream rng(9, "rays");
  for (uint64_t k = 0; k < 2000; ++k) {
    const Eigen::Vector3d o(-20 + 40 * rng.uniform(k, 0), -20 + 40 * rng.uniform(k, 1), 1.0);
    const Eigen::Vector3d d =
        Eigen::Vector3d(rng.normal(k, 3), rng.normal(k, 4), rng.normal(k, 5)).normalized();
    const sensors::RayHit a = fast.cast(o, d, 25), b = slow.cast(o, d, 25);
    ASSERT_EQ(a.target_id, b.target_id);
    EXPECT_EQ(a.distance, b.distance);
    EXPECT_EQ(a.normal_I, b.normal_I);
  }
}

// Fog (MuJoCo's visual fog and haze) and lights are rendering settings: the radar ignores them.
TEST(MujocoRayCaster, FogAndDarknessLeaveRadarScansByteIdentical) {
  installMujocoHandlers();
  const std::string fog =
      "<visual><map fogstart=\"0.1\" fogend=\"2\" haze=\"1\"/><rgba fog=\"0.8 0.8 0.8 1\"/>"
      "<headlight active=\"0\"/></visual>";
  const std::string lamp = "<light name=\"scene_light_0\" directional=\"true\" dir=\"0 0 -1\"/>";
  World clear(testWorldXml("", lamp)), foggy(testWorldXml(fog, lamp)), dark(testWorldXml(fog));
  sensors::BodyMotion motion;
  motion.p_IB_I = {-16, -13, 1.2};
  motion.q_IB = Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ());
  motion.v_IB_I = {3, 2, 0.1};
  motion.w_IB_B = {0.1, -0.2, 0.8};
  const sensors::RadarModel radar(sensors::RadarParams(), {}, 21);
  const RadarScan a = radar.scan(0, 0, motion, MujocoRayCaster(clear.model.get(), clear.data.get()));
  const RadarScan b = radar.scan(0, 0, motion, MujocoRayCaster(foggy.model.get(), foggy.data.get()));
  const RadarScan c = radar.scan(0, 0, motion, MujocoRayCaster(dark.model.get(), dark.data.get()));
  ASSERT_GT(a.points.size(), 3u);
  ASSERT_EQ(a.points.size(), b.points.size());
  ASSERT_EQ(a.points.size(), c.points.size());
  for (size_t k = 0; k < a.points.size(); ++k) {
    for (const RadarScan* other : {&b, &c}) {
      EXPECT_EQ(a.points[k].p_R, other->points[k].p_R);
      EXPECT_EQ(a.points[k].v_r, other->points[k].v_r);
      EXPECT_EQ(a.points[k].snr_db, other->points[k].snr_db);
    }
  }
}

}  // namespace
}  // namespace rvio::sim
