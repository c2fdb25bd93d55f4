#include "kernels/host/kernel_source.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "kernels/host/embedded_kernels.h"
#include "kernels/host/error.h"

namespace reel {
namespace {

namespace fs = std::filesystem;

const char* kernel_dir_override() {
    const char* dir = std::getenv("REEL_KERNEL_DIR");
    return (dir && *dir) ? dir : nullptr;
}

bool kernel_file_exists(const std::string& path) {
    if (const char* dir = kernel_dir_override()) return fs::is_regular_file(fs::path(dir) / path);
    for (const auto& f : embedded_kernel_files())
        if (f.path == path) return true;
    return false;
}

// "build/gpu_builder.cl" includes "../shared/x.h" -> "shared/x.h"; falls back to the kernels/ root.
std::string resolve_include(const std::string& includer, const std::string& target) {
    const std::string sibling =
        (fs::path(includer).parent_path() / target).lexically_normal().generic_string();
    if (kernel_file_exists(sibling)) return sibling;
    const std::string rooted = fs::path(target).lexically_normal().generic_string();
    if (kernel_file_exists(rooted)) return rooted;
    throw Error("kernel " + includer + ": #include \"" + target + "\" not found");
}

void expand_into(const std::string& path, std::ostringstream& out, int depth) {
    if (depth > 16) throw Error("kernel " + path + ": #include nested more than 16 deep");
    std::istringstream in(read_kernel_file(path));
    std::string line;
    int line_no = 0;
    out << "#line 1 \"" << path << "\"\n";
    while (std::getline(in, line)) {
        ++line_no;
        const auto first = line.find_first_not_of(" \t");
        // #include <...> only appears in host-only branches of shared headers; leave it.
        if (first != std::string::npos && line.compare(first, 8, "#include") == 0 &&
            line.find('<', first) == std::string::npos) {
            const auto open = line.find('"', first);
            const auto close = open == std::string::npos ? open : line.find('"', open + 1);
            if (close == std::string::npos)
                throw Error("kernel " + path + ":" + std::to_string(line_no) +
                            ": only #include \"file\" is supported");
            expand_into(resolve_include(path, line.substr(open + 1, close - open - 1)), out,
                        depth + 1);
            out << "#line " << line_no + 1 << " \"" << path << "\"\n";
            continue;
        }
        out << line << '\n';
    }
}

}  // namespace

std::string read_kernel_file(const std::string& path) {
    if (const char* dir = kernel_dir_override()) {
        const fs::path file = fs::path(dir) / path;
        std::ifstream in(file, std::ios::binary);
        if (!in)
            throw Error(file.string() + ": kernel file not found (REEL_KERNEL_DIR=" + dir + ")");
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }
    for (const auto& f : embedded_kernel_files())
        if (f.path == path) return std::string(f.text);
    throw Error("kernel file " + path + " is not embedded in this binary");
}

std::string expand_kernel_source(const std::string& path) {
    std::ostringstream out;
    expand_into(path, out, 0);
    return out.str();
}

}  // namespace reel
