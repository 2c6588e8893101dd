#pragma once

#include <stdexcept>
#include <string>

namespace hydestoc {

/// A refusal of something the user gave us: a file, a field, an argument.
/// The message names the offending input and what was expected; callers turn
/// it into a clear message and a non-zero exit, never a crash.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hydestoc
