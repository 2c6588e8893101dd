#pragma once

// A duration as people write it on a command line: a number and its unit,
// "4ms", "500us", "0.004s".

#include <chrono>
#include <string>

namespace hydestoc {

/// `text` in microseconds; refuses (InputError naming `what`) a missing or
/// unknown unit, a number that is not one or not positive.
std::chrono::microseconds parse_duration_us(const std::string& text, const std::string& what);

}  // namespace hydestoc
