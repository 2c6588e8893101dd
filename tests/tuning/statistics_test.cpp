// The study's statistics: ANOVA and Brown-Forsythe against hand
// computations, D'Agostino-Pearson on samples that are and are not normal.

#include "tuning/study/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "sim/base/rng.h"

namespace hydestoc {
namespace {

TEST(Statistics, AnovaMatchesAHandComputation) {
  // Means 2 and 5, grand mean 3.5: SSB = 3 (1.5^2) 2 = 13.5, SSW = 2 + 2,
  // F(1, 4) = 13.5 / (4 / 4) = 13.5; with one numerator degree of freedom
  // F = t^2, and Student's t with 4 degrees of freedom gives
  // p = 2 (1 - [1/2 + 3u/4 - u^3/4]) with u = t / sqrt(t^2 + 4).
  const TestResult r = one_way_anova({{1, 2, 3}, {4, 5, 6}});
  EXPECT_DOUBLE_EQ(r.statistic, 13.5);
  EXPECT_EQ(r.df1, 1.0);
  EXPECT_EQ(r.df2, 4.0);
  const double u = std::sqrt(13.5) / std::sqrt(17.5);
  EXPECT_NEAR(r.p_value, 2.0 * (0.5 - 0.75 * u + 0.25 * u * u * u), 1e-12);
  // Equal means: F = 0, p = 1.
  EXPECT_NEAR(one_way_anova({{1, 2, 3}, {3, 2, 1}}).p_value, 1.0, 1e-12);
}

TEST(Statistics, BrownForsytheIsTheAnovaOfDeviationsFromTheMedians) {
  // Same spread, other centres: deviations {1, 0, 1} in both groups.
  EXPECT_NEAR(brown_forsythe({{1, 2, 3}, {14, 15, 16}}).statistic, 0.0, 1e-12);
  // Spreads 1 and 10: deviations {1, 0, 1} and {10, 0, 10}.
  const TestResult r = brown_forsythe({{1, 2, 3}, {0, 10, 20}});
  EXPECT_DOUBLE_EQ(r.statistic, one_way_anova({{1, 0, 1}, {10, 0, 10}}).statistic);
  EXPECT_GT(r.statistic, 1.0);
}

TEST(Statistics, DagostinoPearsonTellsNormalFromSkewed) {
  Rng rng(12);
  std::vector<double> normal, exponential;
  for (int i = 0; i < 400; ++i) {
    normal.push_back(3.0 + 0.5 * rng.normal());
    exponential.push_back(-std::log(1.0 - rng.uniform()));
  }
  EXPECT_GT(dagostino_pearson(normal).p_value, 0.05);
  EXPECT_LT(dagostino_pearson(exponential).p_value, 1e-6);
  EXPECT_EQ(dagostino_pearson(normal).df1, 2.0);
}

TEST(Statistics, RefusesTooLittleData) {
  EXPECT_THROW(one_way_anova({{1, 2, 3}}), std::invalid_argument);
  EXPECT_THROW(one_way_anova({{1}, {2}}), std::invalid_argument);
  EXPECT_THROW(one_way_anova({{1, 2}, {}}), std::invalid_argument);
  EXPECT_THROW(dagostino_pearson(std::vector<double>(19, 1.0)), std::invalid_argument);
}

}  // namespace
}  // namespace hydestoc
