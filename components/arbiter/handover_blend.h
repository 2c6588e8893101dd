#pragma once

// A bumpless handover between guidance sources: for `steps` steps after the
// arbiter's source changes (HYDESTOC's switch at h_switch, or a live mode
// change), the command goes linearly from the source flown before to the
// new one, c_k = (1 - k/N) c_old + (k/N) c_new for k = 1..N, instead of
// jumping. It blends only while the old source still sends a usable
// command (a fallback from a lost source jumps). N = 0: no blend, the
// study's handover.

#include <string>

#include "sim/signals.h"

namespace hydestoc {

/// Copyable; reset() for every episode.
class HandoverBlend {
 public:
  explicit HandoverBlend(int steps = 0) : steps_(steps) {}
  void reset();
  /// The source this step would blend from if `source` is chosen (empty:
  /// none), whose command the caller looks up for blend().
  std::string blend_from(const std::string& source) const;
  /// The command of this step for `chosen` from `source`; `old_command` is
  /// blend_from(source)'s command, null if it has none usable.
  ActuatorCommand blend(const std::string& source, const ActuatorCommand& chosen,
                        const ActuatorCommand* old_command);

 private:
  /// Whether choosing `source` now is a handover to blend.
  bool switches_to(const std::string& source) const;

  int steps_;
  std::string flown_;  ///< the source of the last step
  std::string from_;   ///< the source of the handover in progress
  int since_ = -1;     ///< steps into it; -1: none in progress
};

}  // namespace hydestoc
