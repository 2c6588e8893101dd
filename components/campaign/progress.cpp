#include "components/campaign/progress.h"

#include <spdlog/spdlog.h>

namespace hydestoc {

Progress::Progress(std::string label, std::uint64_t total, std::uint64_t already)
    : label_(std::move(label)),
      total_(total),
      already_(already),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::update(std::uint64_t done, const std::string& detail) {
  const auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_ < std::chrono::seconds(1))
    return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(done - already_) / elapsed : 0.0;
  const double left = rate > 0.0 ? static_cast<double>(total_ - done) / rate : 0.0;
  spdlog::info("{}: {}/{} ({:.0f}%), {:.1f}/s, about {:.0f} s left, {}", label_, done, total_,
               total_ > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total_) : 100.0,
               rate, left, detail);
}

}  // namespace hydestoc
