#include "components/campaign/paired_comparison.h"

#include <fmt/format.h>

#include <cmath>

#include "sim/base/csv_table.h"
#include "sim/base/input_error.h"

namespace hydestoc {
namespace {

struct Episode {
  std::string key;  ///< index and seed
  bool rest = false;
  double miss_m = 0.0, td_speed_mps = 0.0;
};

std::vector<Episode> episodes_of(const std::filesystem::path& dir) {
  const CsvTable csv = read_csv_table(dir / "episodes.csv");
  const std::size_t index = csv.at("episode"), seed = csv.at("seed"), outcome = csv.at("outcome"),
                    miss = csv.at("miss_m"), td_vy = csv.at("td_vy");
  std::vector<Episode> out;
  for (const auto& row : csv.rows) {
    Episode e;
    e.key = row[index] + "/" + row[seed];
    e.rest = row[outcome] == "landed" || row[outcome] == "landed_off_pad";
    if (e.rest) {
      e.miss_m = csv.number(row[miss]);
      e.td_speed_mps = std::abs(csv.number(row[td_vy]));
    }
    out.push_back(e);
  }
  return out;
}

}  // namespace

std::vector<PairedDifference> paired_difference(const std::filesystem::path& base,
                                                const std::filesystem::path& run) {
  const std::vector<Episode> a = episodes_of(base), b = episodes_of(run);
  bool same = a.size() == b.size();
  for (std::size_t i = 0; same && i < a.size(); ++i)
    same = a[i].key == b[i].key;
  if (!same) {
    throw InputError(
        fmt::format("{} and {}: expected the same episodes with the same seeds, to pair them",
                    base.string(), run.string()));
  }
  std::vector<PairedDifference> out;
  for (const char* metric : {"miss_m", "td_speed_mps"}) {
    const bool miss = std::string(metric) == "miss_m";
    PairedDifference d;
    d.metric = metric;
    double sum = 0.0, sum2 = 0.0, better = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!a[i].rest || !b[i].rest)
        continue;
      const double diff = miss ? b[i].miss_m - a[i].miss_m : b[i].td_speed_mps - a[i].td_speed_mps;
      sum += diff;
      sum2 += diff * diff;
      better += diff < 0.0 ? 1.0 : 0.0;
      ++d.pairs;
    }
    if (d.pairs > 0) {
      const double n = static_cast<double>(d.pairs);
      d.mean = sum / n;
      const double var = d.pairs > 1 ? std::max(0.0, (sum2 - n * d.mean * d.mean) / (n - 1)) : 0.0;
      d.half_width = 1.96 * std::sqrt(var / n);
      d.better = better / n;
    }
    out.push_back(d);
  }
  return out;
}

}  // namespace hydestoc
