#include "components/guidance/arbiter_change.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "sim/base/input_error.h"

namespace hydestoc {

ArbiterChange parse_change(const std::string& text, const std::string& what) {
  ArbiterChange change;
  std::stringstream parts(text);
  std::string part;
  bool any = false;
  while (std::getline(parts, part, '+')) {
    const auto eq = part.find('=');
    const std::string key = part.substr(0, eq);
    const std::string value = eq == std::string::npos ? "" : part.substr(eq + 1);
    // mode= and h_switch= are the keys' old spellings, still read.
    if (key == "rule" || key == "mode") {
      change.rule = parse_rule(value, what + " rule");
    } else if (key == "h_switch_m" || key == "h_switch") {
      char* end = nullptr;
      const double h = std::strtod(value.c_str(), &end);
      if (value.empty() || *end != '\0' || !std::isfinite(h) || h < 0.0) {
        throw InputError(
            fmt::format("{}: h_switch_m: expected a height >= 0 in metres, got '{}'", what, value));
      }
      change.h_switch_m = h;
    } else if (key == "tvc") {
      if (value != "on" && value != "off") {
        throw InputError(fmt::format("{}: tvc: expected on or off, got '{}'", what, value));
      }
      change.tvc = value == "on";
    } else {
      throw InputError(fmt::format(
          "{}: expected rule=..., h_switch_m=... or tvc=... joined by '+', got '{}'", what, part));
    }
    any = true;
  }
  if (!any)
    throw InputError(fmt::format("{}: expected a change, got '{}'", what, text));
  return change;
}

std::string change_text(const ArbiterChange& c) {
  std::string text;
  const auto part = [&](const std::string& p) { text += (text.empty() ? "" : "+") + p; };
  if (c.rule)
    part(fmt::format("rule={}", rule_name(*c.rule)));
  if (c.h_switch_m)
    part(fmt::format("h_switch_m={}", *c.h_switch_m));
  if (c.tvc)
    part(fmt::format("tvc={}", *c.tvc ? "on" : "off"));
  return text;
}

ArbiterChange merged(ArbiterChange earlier, const ArbiterChange& later) {
  if (later.rule)
    earlier.rule = later.rule;
  if (later.h_switch_m)
    earlier.h_switch_m = later.h_switch_m;
  if (later.tvc)
    earlier.tvc = later.tvc;
  return earlier;
}

}  // namespace hydestoc
