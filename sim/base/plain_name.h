#pragma once

// The names the project writes into its CSV rows and plot labels (scenario
// sets, winds, sensors, reward-shaping individuals, cross-validation's
// agents): refused at input unless plain, so that no name can break a row
// (a comma, a quote, a line break) and no reader needs quoting.

#include <string_view>

namespace hydestoc {

/// 1 to 64 of letters, digits, '_', '-', '.' and '+'.
bool is_plain_name(std::string_view name);

/// Refuses (InputError) a name that is not plain:
/// "<where>: expected a name of ... (it is written into CSV rows), got '<name>'".
void check_plain_name(std::string_view name, std::string_view where);

}  // namespace hydestoc
