#include "components/ddpg/ddpg_source.h"

#include <memory>

#include "components/ddpg/held_policy.h"
#include "components/guidance/guidance_rule.h"

namespace hydestoc {

SourceMaker policy_source_maker(const Policy& policy, const VehicleConfig& vehicle) {
  return [policy, vehicle] {
    auto p = std::make_shared<HeldPolicy>(policy, vehicle);
    return GuidanceSource{
        [p] { p->reset(); },
        [p](const Measurement& m) -> std::optional<ActuatorCommand> { return p->command(m); }};
  };
}

SourceKind ddpg_source_kind() {
  return {kDdpgSource,
          "--policy",
          "DDPG policy file",
          "",
          "the DDPG policy",
          "DDPG guidance from a trained policy, each lockstep step.",
          [](const std::filesystem::path& file, const VehicleConfig& vehicle) {
            return policy_source_maker(load_policy(file), vehicle);
          }};
}

}  // namespace hydestoc
