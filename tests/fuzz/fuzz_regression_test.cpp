// Every input a fuzzer crashed on, replayed through the fuzzer's own entry point
// (fuzz_entries.h): tests/fuzz/regressions/<target>/<name>. A regression crashes or aborts
// this test; broken input must end in a reel::Error, which the entry points accept.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "tests/fuzz/fuzz_entries.h"

namespace reel::fuzz {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> inputs(const std::string& target) {
    std::vector<fs::path> files;
    const fs::path dir = fs::path(REEL_SOURCE_DIR) / "tests/fuzz/regressions" / target;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.is_regular_file() && e.path().filename() != "README.md") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

void replay(const std::string& target, void (*entry)(const std::uint8_t*, std::size_t)) {
    for (const fs::path& file : inputs(target)) {
        SCOPED_TRACE(file.string());
        std::ifstream in(file, std::ios::binary);
        const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                      std::istreambuf_iterator<char>());
        EXPECT_NO_THROW(entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
    }
}

TEST(FuzzRegressions, ObjInputs) { replay("obj", obj_input); }
TEST(FuzzRegressions, GltfInputs) { replay("gltf", gltf_input); }
TEST(FuzzRegressions, JobInputs) { replay("job", job_input); }

}  // namespace
}  // namespace reel::fuzz
