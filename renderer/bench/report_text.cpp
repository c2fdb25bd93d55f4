#include "renderer/bench/report_text.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "renderer/plot/csv_table.h"

namespace reel {

std::string fixed(double v, int digits) {
    if (std::isnan(v)) return "n/a";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

bool exists_in(const std::string& dir, const char* name) {
    return std::filesystem::exists(path_in(dir, name));
}

std::string image_link(const std::string& dir, const char* png, const char* alt) {
    return exists_in(dir, png) ? std::string("![") + alt + "](" + png + ")\n\n" : "";
}

std::string floors_text() {
    return "Floors: *bytes floor* = modelled bytes moved per build (renderer/bench/bytes_model.h: "
           "116 B per triangle per level for bin + partition, 40 B per triangle and 96 B per "
           "node for the small stage's subtrees, plus per-group partial bins and per-task "
           "records, plus the bounds and leaf passes) / measured copy bandwidth; "
           "*launch floor* = launches per build x measured back-to-back launch latency; "
           "*x floor* = measured build ms / (bytes floor + launch floor).\n\n";
}

std::string MdTable::str() const {
    std::string s = "|";
    for (const auto& h : header_) s += " " + h + " |";
    s += "\n|";
    for (std::size_t i = 0; i < header_.size(); ++i) s += "---|";
    s += "\n";
    for (const auto& row : rows_) {
        s += "|";
        for (const auto& c : row) s += " " + c + " |";
        s += "\n";
    }
    return s + "\n";
}

}  // namespace reel
