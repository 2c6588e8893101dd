#include "tuning/ga/ga_checkpoint.h"

#include <fmt/format.h>

#include <cstdio>
#include <sstream>
#include <utility>

#include "sim/base/input_error.h"
#include "sim/base/staged_dir.h"

namespace hydestoc {

namespace fs = std::filesystem;

GaEvaluationLog::GaEvaluationLog(fs::path file, std::uint64_t fingerprint, bool resume)
    : file_(std::move(file)), header_(fmt::format("# hydestoc-ga 2 {:016x}\n", fingerprint)) {
  if (!resume || !fs::exists(file_))
    return;
  std::stringstream in(read_file(file_));
  std::string line;
  std::getline(in, line);
  if (line + "\n" != header_) {
    throw InputError(
        fmt::format("{}: cannot resume: written by another search configuration; resume with the "
                    "options it was started with, or remove the folder",
                    file_.string()));
  }
  for (int id; std::getline(in, line);) {
    GaEvaluation e;
    ActuatorUsage& u = e.usage;
    if (std::sscanf(line.c_str(), "%d,%lf,%lf,%lf,%lf,%lf", &id, &e.mean, &e.spread,
                    &u.main_throttle, &u.side_share, &u.nozzle_deg) != 6)
      throw InputError(fmt::format("{}: cannot resume: malformed line '{}'", file_.string(), line));
    done_[id] = e;
    text_ += line + "\n";
  }
}

std::optional<GaEvaluation> GaEvaluationLog::find(int id) const {
  const std::lock_guard lock(mutex_);
  const auto it = done_.find(id);
  if (it == done_.end())
    return std::nullopt;
  return it->second;
}

void GaEvaluationLog::add(int id, const GaEvaluation& e) {
  const std::lock_guard lock(mutex_);
  done_[id] = e;
  // %a: the exact bits, so a resumed search ranks exactly as before.
  const ActuatorUsage& u = e.usage;
  text_ += fmt::format("{},{:a},{:a},{:a},{:a},{:a}\n", id, e.mean, e.spread, u.main_throttle,
                       u.side_share, u.nozzle_deg);
  write_file_atomically(file_, header_ + text_);
}

}  // namespace hydestoc
