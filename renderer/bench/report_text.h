#pragma once
// The pieces of report.md that its sections share (renderer/bench/report.cpp,
// scale_report.cpp): number formatting, markdown tables, plot links and the floors' wording.

#include <string>
#include <vector>

namespace reel {

// `v` with `digits` decimals; "n/a" for NaN, "inf"/"-inf" for infinities.
std::string fixed(double v, int digits = 2);

// Whether DIR/NAME exists.
bool exists_in(const std::string& dir, const char* name);

// A markdown image line for DIR/PNG when the file exists, else "".
std::string image_link(const std::string& dir, const char* png, const char* alt);

// What the *bytes floor*, *launch floor* and *x floor* columns mean.
std::string floors_text();

class MdTable {
  public:
    explicit MdTable(std::vector<std::string> header) : header_(std::move(header)) {}
    void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
    std::size_t row_count() const { return rows_.size(); }
    // The table followed by a blank line.
    std::string str() const;

  private:
    std::vector<std::string> header_;
    std::vector<std::vector<std::string>> rows_;
};

}  // namespace reel
