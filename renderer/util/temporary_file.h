#pragma once
// A file written under a temporary name in the folder of its destination and renamed into place
// once complete (POSIX rename within one folder is atomic), so that nobody ever sees a
// half-written file under the real name: the frames (exr_writer.h), and the movies and contact
// sheets made from them (renderer/preview). A temporary file that is not committed is removed.

#include <string>

namespace reel {

// The temporary name a file is written under before the rename: "<path>.tmp-<host>-<pid>", in
// the same folder so that the rename never crosses file systems, and naming its writer so that
// `--resume` can tell a killed render's leftovers from a live one's (stale_temporaries.h).
std::string temporary_path(const std::string& path);

// This machine's host name as it appears in temporary names ('-' and '/' kept out of it, so
// that the name parses back): gethostname(), "localhost" when that fails.
std::string temporary_host_name();

class TemporaryFile {
  public:
    // The temporary name for `destination`; nothing is created yet.
    explicit TemporaryFile(const std::string& destination);
    // Removes the temporary file unless commit() renamed it into place.
    ~TemporaryFile();
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;

    // Where to write.
    const std::string& path() const { return path_; }

    // Atomically replaces the destination with the temporary file; throws Error naming the
    // destination when the rename fails.
    void commit();

  private:
    std::string destination_;
    std::string path_;
    bool committed_ = false;
};

// A new folder from a mkdtemp() template ("<prefix>XXXXXX"), never one that existed before,
// removed with everything in it when destroyed unless keep() was called: a staging or scratch
// folder whose removal cannot take anybody else's files. Throws Error naming the parent folder
// when it cannot be made.
class TemporaryFolder {
  public:
    explicit TemporaryFolder(const std::string& path_template);
    ~TemporaryFolder();
    TemporaryFolder(const TemporaryFolder&) = delete;
    TemporaryFolder& operator=(const TemporaryFolder&) = delete;

    const std::string& path() const { return path_; }
    void keep() { kept_ = true; }

  private:
    std::string path_;
    bool kept_ = false;
};

}  // namespace reel
