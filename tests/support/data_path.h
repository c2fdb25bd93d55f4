#pragma once
// The test assets beside the repository (../shared/data; tests/CMakeLists.txt checks at
// configure time that the folder exists). They are read in place, never copied into reel.

#include <string>

namespace reel::test {

inline std::string data_path(const std::string& relative) {
    return std::string(REEL_SHARED_DATA_DIR) + "/" + relative;
}

}  // namespace reel::test
