#include "components/arbiter/handover_blend.h"

namespace hydestoc {

void HandoverBlend::reset() {
  flown_.clear();
  from_.clear();
  since_ = -1;
}

bool HandoverBlend::switches_to(const std::string& source) const {
  return steps_ > 0 && !flown_.empty() && source != flown_;
}

std::string HandoverBlend::blend_from(const std::string& source) const {
  if (switches_to(source))
    return flown_;
  return since_ >= 0 ? from_ : std::string();
}

ActuatorCommand HandoverBlend::blend(const std::string& source, const ActuatorCommand& chosen,
                                     const ActuatorCommand* old_command) {
  if (switches_to(source)) {
    from_ = flown_;
    since_ = 0;
  }
  flown_ = source;
  if (since_ < 0)
    return chosen;
  if (old_command == nullptr) {  // the old source is gone: no blend
    since_ = -1;
    return chosen;
  }
  ++since_;
  const double w = static_cast<double>(since_) / steps_;
  if (since_ >= steps_)
    since_ = -1;
  return ActuatorCommand{(1.0 - w) * old_command->fe + w * chosen.fe,
                         (1.0 - w) * old_command->fs + w * chosen.fs,
                         (1.0 - w) * old_command->psi_rad + w * chosen.psi_rad};
}

}  // namespace hydestoc
