#pragma once
// CapturedFile: a temporary FILE* for code that writes to one (the progress line, the movie
// step's lines), read back as text; closed however the test ends, also when the code throws.

#include <cstdio>
#include <string>

namespace reel::test {

class CapturedFile {
  public:
    CapturedFile() : file_(std::tmpfile()) {}
    ~CapturedFile() {
        if (file_) std::fclose(file_);
    }
    CapturedFile(const CapturedFile&) = delete;
    CapturedFile& operator=(const CapturedFile&) = delete;

    std::FILE* get() const { return file_; }

    // Everything written so far.
    std::string text() const {
        std::string text;
        if (!file_) return text;
        std::fflush(file_);
        std::rewind(file_);
        for (int c; (c = std::fgetc(file_)) != EOF;) text += static_cast<char>(c);
        return text;
    }

  private:
    std::FILE* file_;
};

}  // namespace reel::test
