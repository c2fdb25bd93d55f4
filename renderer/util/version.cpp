#include "renderer/util/version.h"

namespace reel {

const char* reel_version() { return REEL_VERSION; }

}  // namespace reel
