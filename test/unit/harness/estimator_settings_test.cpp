// The scenario's `estimator:` section: the perturbed radar rotation prior (the paper's 80° about
// the radar y axis), how it is read, written back and validated, and that every radar
// configuration starts from it while the truth stays unperturbed.
#include "rvio/sim/stream/estimator_settings.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "rvio/sim/harness/scenario.h"
#include "support/files.h"
#include "support/radvio_process.h"

namespace rvio::sim {
namespace {

const char* kScenario = R"(name: prior
scene: {type: flat}
trajectory: {waypoints: [[0, 0, 1], [1, 0, 1]]}
estimator: {radar_rotation_prior_error_deg: [0, 80, 0]}
)";

TEST(EstimatorSettings, ReadFromTheScenarioAndWrittenBack) {
  const Scenario s = parseScenario(kScenario, "prior.yaml");
  EXPECT_EQ(s.estimator.radar_rotation_prior_error_deg, Eigen::Vector3d(0, 80, 0));
  const Scenario back = parseScenario(scenarioToYaml(s), "effective.yaml");
  EXPECT_EQ(back.estimator, s.estimator);
  EXPECT_EQ(parseScenario("name: n\nscene: {type: flat}\ntrajectory: {waypoints: [[0, 0, 1]]}\n",
                          "none.yaml")
                .estimator.radar_rotation_prior_error_deg,
            Eigen::Vector3d::Zero());
}

TEST(EstimatorSettings, RejectsRotationsOf180DegreesOrMore) {
  EXPECT_EQ(checkRotationPriorError(Eigen::Vector3d(0, 80, 0)), "");
  EXPECT_EQ(checkRotationPriorError(Eigen::Vector3d(-100, 100, 0)), "");
  EXPECT_NE(checkRotationPriorError(Eigen::Vector3d(0, 180, 0)), "");
  EXPECT_NE(checkRotationPriorError(Eigen::Vector3d(0, NAN, 0)), "");
}

// Exp([0, 80°, 0]) on the right: a rotation of 80° about the radar's own y axis, so the prior's
// radar y axis (in B) is the true one and its x and z axes are turned by 80° about it.
TEST(EstimatorSettings, PerturbsTheRotationAboutTheRadarYAxis) {
  SensorExtrinsics truth;
  truth.q_BS = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  truth.p_BS_B = Eigen::Vector3d(0.1, -0.05, 0.02);
  EstimatorSettings settings;
  settings.radar_rotation_prior_error_deg = Eigen::Vector3d(0, 80, 0);
  const SensorExtrinsics prior = radarPrior(truth, settings);
  EXPECT_EQ(prior.p_BS_B, truth.p_BS_B);
  EXPECT_NEAR(prior.q_BS.angularDistance(truth.q_BS) * 180 / M_PI, 80.0, 1e-9);
  const Eigen::Matrix3d R_true = truth.q_BS.toRotationMatrix();
  const Eigen::Matrix3d R_prior = prior.q_BS.toRotationMatrix();
  EXPECT_NEAR((R_prior.col(1) - R_true.col(1)).norm(), 0.0, 1e-12);  // the y axis stays
  EXPECT_NEAR(R_prior.col(0).dot(R_true.col(0)), std::cos(80 * M_PI / 180), 1e-12);
  // R_trueᵀ R_prior is the rotation about +y by +80°: it takes x to (cos, 0, −sin)
  const Eigen::Vector3d x_turned = R_true.transpose() * R_prior.col(0);
  EXPECT_NEAR(x_turned.z(), -std::sin(80 * M_PI / 180), 1e-12);
  EXPECT_TRUE(radarPrior(truth, EstimatorSettings{}).q_BS.isApprox(truth.q_BS));
}

TEST(EstimatorSettings, BadCommandLineValuesExitWith2) {
  for (const std::string value : {"0,80", "0,80,0,1", "a,b,c", "0,200,0"}) {
    EXPECT_EQ(test_support::radvio({"replay", "no/such/dataset", "--radar-prior-error-deg", value})
                  .exit_code,
              2)
        << value;
    EXPECT_EQ(test_support::radvio({"run", RVIO_SOURCE_DIR "/scenarios/default.yaml",
                                    "--radar-prior-error-deg", value})
                  .exit_code,
              2)
        << value;
  }
}

}  // namespace
}  // namespace rvio::sim
