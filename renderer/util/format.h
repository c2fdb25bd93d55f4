#pragma once
// One number as printf formats it ("%.1f", "%.3g"): the text of summaries, reports and
// `reel info`, where std::to_string's six fixed decimals would not do.

#include <string>

namespace reel {

// snprintf(fmt, value) into a std::string; `fmt` takes exactly one double and its text fits
// 63 characters.
std::string format(const char* fmt, double value);

}  // namespace reel
