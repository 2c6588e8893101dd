#include "sim/base/duration_text.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <utility>

#include "sim/base/input_error.h"

namespace hydestoc {

std::chrono::microseconds parse_duration_us(const std::string& text, const std::string& what) {
  constexpr std::array<std::pair<const char*, double>, 3> kUnits{
      {{"us", 1.0}, {"ms", 1e3}, {"s", 1e6}}};
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  const std::string unit(end);
  for (const auto& [name, us] : kUnits) {
    if (unit != name || end == text.c_str())
      continue;
    if (!std::isfinite(value) || value <= 0.0 || value * us < 1.0) {
      throw InputError(
          fmt::format("{}: expected a positive duration of 1 us or more, got '{}'", what, text));
    }
    return std::chrono::microseconds(std::llround(value * us));
  }
  throw InputError(fmt::format(
      "{}: expected a number and its unit (us, ms or s), e.g. 4ms, got '{}'", what, text));
}

}  // namespace hydestoc
