// Tests for estimator/src/state/filter_state.cpp: symmetrisation and the per-feature ⊞.
#include "rvio/estimator/state/filter_state.h"

#include <gtest/gtest.h>

#include "support/filter_fixtures.h"

using namespace rvio::estimator;
using rvio::test::randomState;

TEST(FilterState, SymmetrizeEqualsHalfTheSumOfPAndItsTranspose) {
  FilterState x = randomState(4, true, 5);
  x.P += 1e-3 * MatX::Random(x.P.rows(), x.P.cols());  // not symmetric
  const MatX expected = 0.5 * (x.P + x.P.transpose());
  x.symmetrize();
  EXPECT_EQ(x.P, expected);  // exactly: the same 0.5 (a + b) per entry
}

TEST(FilterState, ApplyingEveryFeatureDeltaAndTheRestEqualsBoxPlus) {
  const FilterState x = randomState(5, false, 8);
  const VecX d = 0.1 * VecX::Random(x.layout.dim());
  FilterState y = x;
  for (int i = 0; i < x.layout.num_features; ++i) y.applyFeatureDelta(i, d);
  const FilterState z = x.boxPlus(d);
  for (int i = 0; i < x.layout.num_features; ++i) {
    EXPECT_EQ(y.features[i].bearing.quaternion().coeffs(),
              z.features[i].bearing.quaternion().coeffs());
    EXPECT_EQ(y.features[i].inv_distance, z.features[i].inv_distance);
  }
  EXPECT_EQ(y.features[3].inv_distance, x.features[3].inv_distance);  // slot 3 inactive: untouched
}
