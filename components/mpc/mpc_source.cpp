#include "components/mpc/mpc_source.h"

#include <memory>

#include "components/mpc/mpc_guidance.h"

namespace hydestoc {

SourceKind mpc_source_kind() {
  return {"mpc",
          "--mpc",
          "MPC settings file (default: the shipped mpc.yaml)",
          "mpc.yaml",
          "the MPC settings",
          "MPC guidance (Ceres, receding horizon), each lockstep step.",
          [](const std::filesystem::path& file, const VehicleConfig& vehicle) -> SourceMaker {
            return [config = load_mpc_config(file), vehicle] {
              auto mpc = std::make_shared<MpcGuidance>(config, vehicle);
              return GuidanceSource{[mpc] { mpc->reset(); },
                                    [mpc](const Measurement& m) { return mpc->command(m); }};
            };
          }};
}

}  // namespace hydestoc
