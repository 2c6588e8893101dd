#include "tuning/study/statistics.h"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/fisher_f.hpp>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "components/campaign/results.h"

namespace hydestoc {

TestResult one_way_anova(const std::vector<std::vector<double>>& groups) {
  std::size_t n = 0;
  double total = 0.0;
  for (const auto& g : groups) {
    if (g.empty())
      throw std::invalid_argument("ANOVA: an empty group");
    n += g.size();
    total += std::accumulate(g.begin(), g.end(), 0.0);
  }
  const std::size_t k = groups.size();
  if (k < 2 || n <= k)
    throw std::invalid_argument("ANOVA: needs two groups and more values than groups");
  const double grand = total / static_cast<double>(n);
  double between = 0.0, within = 0.0;
  for (const auto& g : groups) {
    const double m = stat_of(g).mean;
    between += static_cast<double>(g.size()) * (m - grand) * (m - grand);
    for (double x : g)
      within += (x - m) * (x - m);
  }
  TestResult r;
  r.df1 = static_cast<double>(k - 1);
  r.df2 = static_cast<double>(n - k);
  if (within == 0.0) {  // every group constant: F is infinite unless the means agree
    r.statistic = between == 0.0 ? 0.0 : INFINITY;
    r.p_value = between == 0.0 ? 1.0 : 0.0;
    return r;
  }
  r.statistic = (between / r.df1) / (within / r.df2);
  r.p_value = boost::math::cdf(boost::math::complement(
      boost::math::fisher_f_distribution<double>(r.df1, r.df2), r.statistic));
  return r;
}

TestResult brown_forsythe(const std::vector<std::vector<double>>& groups) {
  std::vector<std::vector<double>> deviations;
  for (const auto& g : groups) {
    if (g.empty())
      throw std::invalid_argument("Brown-Forsythe: an empty group");
    const double m = stat_of(g).median;
    std::vector<double> d;
    for (double x : g)
      d.push_back(std::abs(x - m));
    deviations.push_back(std::move(d));
  }
  return one_way_anova(deviations);
}

TestResult dagostino_pearson(const std::vector<double>& x) {
  const double n = static_cast<double>(x.size());
  if (x.size() < 20)
    throw std::invalid_argument("D'Agostino-Pearson: needs at least 20 values");
  const double m = stat_of(x).mean;
  double m2 = 0.0, m3 = 0.0, m4 = 0.0;
  for (double v : x) {
    const double d = v - m;
    m2 += d * d;
    m3 += d * d * d;
    m4 += d * d * d * d;
  }
  m2 /= n;
  m3 /= n;
  m4 /= n;
  TestResult r;
  r.df1 = 2.0;
  if (m2 == 0.0) {  // a constant sample is as far from normal as can be
    r.statistic = INFINITY;
    r.p_value = 0.0;
    return r;
  }
  // Skewness (D'Agostino 1970).
  const double b1 = m3 / std::pow(m2, 1.5);
  const double y = b1 * std::sqrt((n + 1.0) * (n + 3.0) / (6.0 * (n - 2.0)));
  const double beta2 = 3.0 * (n * n + 27.0 * n - 70.0) * (n + 1.0) * (n + 3.0) /
                       ((n - 2.0) * (n + 5.0) * (n + 7.0) * (n + 9.0));
  const double w2 = -1.0 + std::sqrt(2.0 * (beta2 - 1.0));
  const double delta = 1.0 / std::sqrt(0.5 * std::log(w2));
  const double alpha = std::sqrt(2.0 / (w2 - 1.0));
  const double ys = y == 0.0 ? 1.0 : y;
  const double z_skew = delta * std::log(ys / alpha + std::sqrt((ys / alpha) * (ys / alpha) + 1.0));
  // Kurtosis (Anscombe & Glynn 1983).
  const double b2 = m4 / (m2 * m2);
  const double e = 3.0 * (n - 1.0) / (n + 1.0);
  const double var_b2 =
      24.0 * n * (n - 2.0) * (n - 3.0) / ((n + 1.0) * (n + 1.0) * (n + 3.0) * (n + 5.0));
  const double xk = (b2 - e) / std::sqrt(var_b2);
  const double sqrt_beta1 = 6.0 * (n * n - 5.0 * n + 2.0) / ((n + 7.0) * (n + 9.0)) *
                            std::sqrt(6.0 * (n + 3.0) * (n + 5.0) / (n * (n - 2.0) * (n - 3.0)));
  const double a = 6.0 + 8.0 / sqrt_beta1 *
                             (2.0 / sqrt_beta1 + std::sqrt(1.0 + 4.0 / (sqrt_beta1 * sqrt_beta1)));
  const double term1 = 1.0 - 2.0 / (9.0 * a);
  const double denom = 1.0 + xk * std::sqrt(2.0 / (a - 4.0));
  const double term2 = std::copysign(std::cbrt((1.0 - 2.0 / a) / std::abs(denom)), denom);
  const double z_kurt = (term1 - term2) / std::sqrt(2.0 / (9.0 * a));
  r.statistic = z_skew * z_skew + z_kurt * z_kurt;
  r.p_value = boost::math::cdf(
      boost::math::complement(boost::math::chi_squared_distribution<double>(2.0), r.statistic));
  return r;
}

}  // namespace hydestoc
