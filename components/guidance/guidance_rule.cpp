#include "components/guidance/guidance_rule.h"

#include <fmt/format.h>

#include <algorithm>

#include "sim/base/input_error.h"

namespace hydestoc {
namespace {

constexpr const char* kHydestoc = "hydestoc";
// The wire's bounds (idl/lander.idl: a source is a string<24>, a rule a
// string<32>): a longer name would arrive cut short.
constexpr std::size_t kMaxSourceName = 24;
constexpr std::size_t kMaxRuleName = 32;

bool source_name(const std::string& name) {
  return !name.empty() && name.size() <= kMaxSourceName && name != kHydestoc &&
         std::all_of(name.begin(), name.end(), [](char c) {
           return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
         });
}

}  // namespace

std::string rule_name(const GuidanceRule& rule) {
  if (rule.lower.empty())
    return rule.upper;
  if (rule == GuidanceRule{kDdpgSource, kPidSource})
    return kHydestoc;
  return rule.upper + "/" + rule.lower;
}

GuidanceRule parse_rule(const std::string& name, const std::string& what) {
  if (name == kHydestoc)
    return GuidanceRule{kDdpgSource, kPidSource};
  const auto slash = name.find('/');
  GuidanceRule rule{name.substr(0, slash),
                    slash == std::string::npos ? "" : name.substr(slash + 1)};
  const bool ok = name.size() <= kMaxRuleName && source_name(rule.upper) &&
                  (slash == std::string::npos || source_name(rule.lower)) &&
                  rule.upper != rule.lower;
  if (!ok) {
    throw InputError(
        fmt::format("{}: expected a source (e.g. pid), hydestoc (ddpg/pid) or UPPER/LOWER of two "
                    "sources (e.g. ddpg/mpc; a source name is at most {} of a-z, 0-9, - and _, "
                    "a rule at most {} characters), got '{}'",
                    what, kMaxSourceName, kMaxRuleName, name));
  }
  return rule;
}

std::vector<std::string> rule_sources(const GuidanceRule& rule) {
  std::vector<std::string> out{rule.upper};
  if (!rule.lower.empty())
    out.push_back(rule.lower);
  return out;
}

}  // namespace hydestoc
