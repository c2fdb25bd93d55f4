#pragma once
// reel's version string (the CMake project version), for file headers and --version.

namespace reel {

const char* reel_version();

}  // namespace reel
