#pragma once

#include <string>

#include "components/rig/local_rig.h"

namespace hydestoc {

/// Per-step trajectory rows (config/FORMATS.md): the true state, the
/// measurement, the wind and the command applied, and its source.
class TrajectoryCsv {
 public:
  TrajectoryCsv();
  void add(const StepRecord& step);
  /// The final state, after the last step (no command applies to it).
  void add_final(const VehicleState& state);
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

}  // namespace hydestoc
