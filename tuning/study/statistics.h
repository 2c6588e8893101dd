#pragma once

// The tests of the switching-altitude study, with their distributions from
// Boost.Math:
//   one-way ANOVA: F = [SSB / (k - 1)] / [SSW / (N - k)], p from F(k-1, N-k);
//   Brown-Forsythe (Levene on medians): the ANOVA of |x - median of its group|;
//   D'Agostino-Pearson K^2 = Z(skewness)^2 + Z(kurtosis)^2, p from chi^2(2),
//   with D'Agostino's (1970) skewness and Anscombe & Glynn's (1983) kurtosis
//   transforms (as in D'Agostino, Belanger & D'Agostino 1990).

#include <vector>

namespace hydestoc {

struct TestResult {
  double statistic = 0.0;
  double p_value = 1.0;
  double df1 = 0.0, df2 = 0.0;  ///< degrees of freedom (df2 unused for chi^2)
};

/// Needs at least two groups and more values than groups; throws
/// std::invalid_argument otherwise.
TestResult one_way_anova(const std::vector<std::vector<double>>& groups);
TestResult brown_forsythe(const std::vector<std::vector<double>>& groups);
/// Needs at least 20 values (the kurtosis transform's range); throws
/// std::invalid_argument otherwise.
TestResult dagostino_pearson(const std::vector<double>& sample);

}  // namespace hydestoc
