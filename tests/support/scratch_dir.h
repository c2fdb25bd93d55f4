#pragma once
// A fresh folder per test under the system temp folder, removed when the test ends, and the
// small file helpers every test folder uses around it.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <string>
#include <vector>

namespace reel::test {

inline void write_text(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

inline std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Every file in `folder` (folders left out) with a hash of its bytes, to show that a step left
// files as they were; a hash, so that a failure prints names and numbers, not whole images.
inline std::map<std::string, std::size_t> file_hashes(const std::filesystem::path& folder) {
    std::map<std::string, std::size_t> files;
    for (const auto& e : std::filesystem::directory_iterator(folder))
        if (e.is_regular_file())
            files[e.path().filename().string()] =
                std::hash<std::string>{}(read_text(e.path().string()));
    return files;
}

// Named after the running test and the process, so test binaries may run in parallel; a test
// that needs more than one gives each other one a `tag` of its own.
class ScratchDir {
  public:
    explicit ScratchDir(const std::string& tag = "") {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        std::string name = std::string("reel_") + info->test_suite_name() + "_" + info->name() +
                           (tag.empty() ? "" : "_" + tag) + "_" + std::to_string(::getpid());
        std::replace(name.begin(), name.end(), '/', '_');  // parameterised tests' names
        path_ = std::filesystem::temp_directory_path() / name;
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;

    const std::filesystem::path& path() const { return path_; }
    std::string operator/(const std::string& name) const { return (path_ / name).string(); }

    // Writes `bytes` to `name` inside the folder and returns its full path.
    std::string write(const std::string& name, const std::string& bytes) const {
        const std::string p = *this / name;
        write_text(p, bytes);
        return p;
    }

    // Names of the entries in `folder` (default: the scratch folder itself), sorted.
    std::vector<std::string> list(const std::filesystem::path& folder = {}) const {
        std::vector<std::string> names;
        for (const auto& e : std::filesystem::directory_iterator(folder.empty() ? path_ : folder))
            names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }

  private:
    std::filesystem::path path_;
};

}  // namespace reel::test
