#include "sim/base/plain_name.h"

#include <fmt/format.h>

#include <algorithm>

#include "sim/base/input_error.h"

namespace hydestoc {

bool is_plain_name(std::string_view name) {
  const auto plain = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.' || c == '+';
  };
  return !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), plain);
}

void check_plain_name(std::string_view name, std::string_view where) {
  if (!is_plain_name(name)) {
    throw InputError(fmt::format(
        "{}: expected a name of 1 to 64 letters, digits, '_', '-', '.' or '+' (it is written "
        "into CSV rows), got '{}'",
        where, name));
  }
}

}  // namespace hydestoc
