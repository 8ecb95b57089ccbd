// Tests for eval/src/statistics.cpp: the t and χ² quantiles against closed forms and published
// tables, and summaries and paired differences of hand-computed samples.
#include "rvio/eval/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace rvio::eval;

namespace {

const double kPi = std::acos(-1.0);

struct QuantileCase {
  const char* name;
  double p, df, expected;
};

class StudentT : public ::testing::TestWithParam<QuantileCase> {};
class ChiSquare : public ::testing::TestWithParam<QuantileCase> {};

}  // namespace

// df 1 and 2 have closed forms: t = tan(π(p − ½)) and t = (2p − 1)/√(2p(1 − p)); the others are
// the tabled values (10 significant digits).
TEST_P(StudentT, QuantileMatchesTheKnownValue) {
  const QuantileCase& c = GetParam();
  EXPECT_NEAR(studentTQuantile(c.p, c.df), c.expected, 1e-9 * std::abs(c.expected));
  EXPECT_NEAR(studentTCdf(c.expected, c.df), c.p, 1e-9);  // the tabled values have 10 digits
  EXPECT_NEAR(studentTQuantile(1.0 - c.p, c.df), -c.expected, 1e-9 * std::abs(c.expected));
}

INSTANTIATE_TEST_SUITE_P(
    Known, StudentT,
    ::testing::Values(
        QuantileCase{"Df1", 0.975, 1, std::tan(kPi * 0.475)},
        QuantileCase{"Df2", 0.975, 2, 0.95 / std::sqrt(2 * 0.975 * 0.025)},
        QuantileCase{"Df4", 0.975, 4, 2.776445105},
        QuantileCase{"Df30", 0.975, 30, 2.042272456},
        QuantileCase{"Df10p95", 0.95, 10, 1.812461123},
        QuantileCase{"Df1p9999", 0.9999, 1, std::tan(kPi * 0.4999)}),
    [](const auto& info) { return std::string(info.param.name); });

// df 2 is the exponential law: x = −2 ln(1 − p); the others are the tabled values.
TEST_P(ChiSquare, QuantileMatchesTheKnownValue) {
  const QuantileCase& c = GetParam();
  EXPECT_NEAR(chiSquareQuantile(c.p, c.df), c.expected, 1e-9 * c.expected);
  EXPECT_NEAR(chiSquareCdf(c.expected, c.df), c.p, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(
    Known, ChiSquare,
    ::testing::Values(QuantileCase{"Df2Upper", 0.975, 2, -2 * std::log(0.025)},
                      QuantileCase{"Df2Lower", 0.025, 2, -2 * std::log(0.975)},
                      QuantileCase{"Df1Upper", 0.975, 1, 5.023886187},
                      QuantileCase{"Df1Lower", 0.025, 1, 0.0009820691172},
                      QuantileCase{"Df3Upper", 0.975, 3, 9.348403604},
                      QuantileCase{"Df3Lower", 0.025, 3, 0.2157952826},
                      QuantileCase{"Df30Upper", 0.975, 30, 46.97924224},
                      QuantileCase{"Df30Lower", 0.025, 30, 16.79077227},
                      QuantileCase{"Df300Upper", 0.975, 300, 349.8744688},
                      QuantileCase{"Df300Lower", 0.025, 300, 253.9123226}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(StudentT, IsSymmetricAboutZero) {
  EXPECT_EQ(studentTQuantile(0.5, 3), 0.0);
  EXPECT_DOUBLE_EQ(studentTCdf(0.0, 7), 0.5);
  EXPECT_NEAR(studentTCdf(-1.5, 5) + studentTCdf(1.5, 5), 1.0, 1e-14);
}

TEST(Quantiles, RefuseOutsideTheirDomain) {
  for (const double p : {0.0, 1.0, -0.1, 1.5, std::nan("")}) {
    EXPECT_THROW(studentTQuantile(p, 3), std::invalid_argument) << p;
    EXPECT_THROW(chiSquareQuantile(p, 3), std::invalid_argument) << p;
  }
  EXPECT_THROW(studentTQuantile(0.9, 0), std::invalid_argument);
  EXPECT_THROW(chiSquareQuantile(0.9, -1), std::invalid_argument);
}

TEST(SampleQuantile, InterpolatesLinearlyBetweenOrderStatistics) {
  // sorted 1 2 3 10: q 0.9 at position 2.7: 3 + 0.7·7 = 7.9; q 0.25 at 0.75: 1.75
  EXPECT_NEAR(quantile({3, 1, 2, 10}, 0.9), 7.9, 1e-12);
  EXPECT_NEAR(quantile({3, 1, 2, 10}, 0.25), 1.75, 1e-12);
  EXPECT_EQ(quantile({3, 1, 2, 10}, 0.0), 1.0);
  EXPECT_EQ(quantile({3, 1, 2, 10}, 1.0), 10.0);
  EXPECT_EQ(quantile({4}, 0.3), 4.0);
  EXPECT_THROW(quantile({}, 0.5), std::invalid_argument);
  EXPECT_THROW(quantile({1, 2}, 1.1), std::invalid_argument);
}

TEST(Summarize, GivesMeanSampleStdMedianAndTheStudentTInterval) {
  // 0.1 0.2 0.3: mean 0.2, s = 0.1, CI 0.2 ± t(0.975; 2)·0.1/√3 = 0.2 ± 0.2484137712
  const auto s = summarize({0.3, 0.1, 0.2});
  ASSERT_TRUE(s);
  EXPECT_EQ(s->n, 3u);
  EXPECT_NEAR(s->mean, 0.2, 1e-15);
  EXPECT_NEAR(*s->std, 0.1, 1e-15);
  EXPECT_NEAR(s->median, 0.2, 1e-15);
  EXPECT_EQ(s->min, 0.1);
  EXPECT_EQ(s->max, 0.3);
  EXPECT_NEAR(*s->ci_low, 0.2 - 0.2484137712, 1e-9);
  EXPECT_NEAR(*s->ci_high, 0.2 + 0.2484137712, 1e-9);
}

TEST(Summarize, OfOneValueHasNoSpreadAndOfNoneIsEmpty) {
  const auto s = summarize({1.5});
  ASSERT_TRUE(s);
  EXPECT_EQ(s->mean, 1.5);
  EXPECT_EQ(s->median, 1.5);
  EXPECT_FALSE(s->std);
  EXPECT_FALSE(s->ci_low);
  EXPECT_FALSE(s->ci_high);
  EXPECT_FALSE(summarize({}));
  EXPECT_THROW(summarize({1.0, std::nan("")}), std::invalid_argument);
}

TEST(PairedDifference, OfTwoKnownSeries) {
  // reference 0.1 0.2 0.3 vs other 0.2 0.4 0.3: d = −0.1 −0.2 0, mean −0.1, s = 0.1,
  // CI −0.1 ± 0.2484137712; two wins, one tie: win rate 2.5/3
  const auto d = pairedDifference({0.1, 0.2, 0.3}, {0.2, 0.4, 0.3});
  ASSERT_TRUE(d);
  EXPECT_EQ(d->n, 3u);
  EXPECT_NEAR(d->mean, -0.1, 1e-15);
  EXPECT_NEAR(*d->std, 0.1, 1e-15);
  EXPECT_NEAR(*d->ci_low, -0.1 - 0.2484137712, 1e-9);
  EXPECT_NEAR(*d->ci_high, -0.1 + 0.2484137712, 1e-9);
  EXPECT_EQ(d->wins, 2u);
  EXPECT_EQ(d->ties, 1u);
  EXPECT_EQ(d->losses, 0u);
  EXPECT_NEAR(d->win_rate, 2.5 / 3.0, 1e-15);
}

TEST(PairedDifference, NeedsSeriesOfOneLength) {
  EXPECT_THROW(pairedDifference({1, 2}, {1}), std::invalid_argument);
  EXPECT_FALSE(pairedDifference({}, {}));
  const auto d = pairedDifference({2}, {1});
  ASSERT_TRUE(d);
  EXPECT_EQ(d->losses, 1u);
  EXPECT_EQ(d->win_rate, 0.0);
  EXPECT_FALSE(d->ci_low);
}
