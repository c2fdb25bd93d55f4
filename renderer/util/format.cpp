#include "renderer/util/format.h"

#include <cstdio>

namespace reel {

std::string format(const char* fmt, double value) {
    char text[64];
    std::snprintf(text, sizeof text, fmt, value);
    return text;
}

}  // namespace reel
