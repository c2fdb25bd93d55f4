#include "renderer/util/temporary_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "kernels/host/error.h"

namespace reel {

std::string temporary_host_name() {
    char buffer[256] = {};
    if (::gethostname(buffer, sizeof buffer - 1) != 0 || buffer[0] == '\0') return "localhost";
    std::string host = buffer;
    for (char& c : host)
        if (c == '-' || c == '/') c = '_';
    return host;
}

std::string temporary_path(const std::string& path) {
    return path + ".tmp-" + temporary_host_name() + "-" + std::to_string(::getpid());
}

TemporaryFile::TemporaryFile(const std::string& destination)
    : destination_(destination), path_(temporary_path(destination)) {}

TemporaryFile::~TemporaryFile() {
    std::error_code ignored;
    if (!committed_) std::filesystem::remove(path_, ignored);
}

void TemporaryFile::commit() {
    std::error_code ec;
    std::filesystem::rename(path_, destination_, ec);
    if (ec)
        throw Error(FileLoc{destination_},
                    "cannot rename the finished file into place: " + ec.message());
    committed_ = true;
}

TemporaryFolder::TemporaryFolder(const std::string& path_template) : path_(path_template) {
    if (::mkdtemp(path_.data()) == nullptr)
        throw Error(std::filesystem::path(path_template).parent_path().string() +
                    ": cannot create a folder there: " + std::strerror(errno));
}

TemporaryFolder::~TemporaryFolder() {
    std::error_code ignored;
    if (!kept_) std::filesystem::remove_all(path_, ignored);
}

}  // namespace reel
