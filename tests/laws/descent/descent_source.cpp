#include "tests/laws/descent/descent_source.h"

#include "tests/laws/descent/descent.h"

namespace hydestoc {

SourceKind descent_source_kind() {
  return {"descent",
          "--descent",
          "descent law settings file",
          "",
          "the descent settings",
          "The descent test law, each lockstep step.",
          [](const std::filesystem::path& file, const VehicleConfig&) -> SourceMaker {
            return [settings = load_descent_settings(file)] {
              return GuidanceSource{
                  [] {},
                  [settings](const Measurement& m) -> std::optional<ActuatorCommand> {
                    return descent_command(settings, m);
                  }};
            };
          }};
}

}  // namespace hydestoc
