#include "renderer/util/format.h"

#include <cstdio>

namespace reel {

std::string format(const char* fmt, double value) {
    char text[64];
    std::snprintf(text, sizeof text, fmt, value);
    return text;
}

std::string count_text(long long n) {
    if (n >= 1000000 && n % 100000 == 0)
        return format(n % 1000000 ? "%.1f" : "%.0f", static_cast<double>(n) / 1e6) + "M";
    if (n >= 1000 && n % 1000 == 0) return std::to_string(n / 1000) + "K";
    return std::to_string(n);
}

}  // namespace reel
