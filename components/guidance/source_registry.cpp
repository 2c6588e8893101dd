#include <fmt/format.h>
#include <fmt/ranges.h>

#include "components/guidance/guidance_rule.h"
#include "components/guidance/guidance_source.h"
#include "sim/base/input_error.h"

namespace hydestoc {

std::vector<std::string> guidance_source_names() {
  std::vector<std::string> names{kPidSource};
  for (const SourceKind& kind : guidance_source_kinds())
    names.push_back(kind.name);
  return names;
}

std::set<std::string> all_source_names() {
  const std::vector<std::string> names = guidance_source_names();
  return {names.begin(), names.end()};
}

const SourceKind& guidance_source_kind(const std::string& name, const std::string& what) {
  for (const SourceKind& kind : guidance_source_kinds()) {
    if (kind.name == name)
      return kind;
  }
  throw InputError(fmt::format("{}: unknown guidance source '{}' (expected one of {})", what, name,
                               fmt::join(guidance_source_names(), ", ")));
}

}  // namespace hydestoc
