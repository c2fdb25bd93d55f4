#include "renderer/plot/csv_table.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "kernels/host/error.h"

namespace reel {

CsvTable::CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {}

void CsvTable::add_row(std::vector<std::string> cells) {
    if (cells.size() != columns_.size())
        throw InternalError("csv row of " + std::to_string(cells.size()) + " cells for " +
                            std::to_string(columns_.size()) + " columns");
    rows_.push_back(std::move(cells));
}

bool CsvTable::has_column(const std::string& name) const {
    for (const std::string& c : columns_)
        if (c == name) return true;
    return false;
}

std::size_t CsvTable::column(const std::string& name) const {
    for (std::size_t i = 0; i < columns_.size(); ++i)
        if (columns_[i] == name) return i;
    throw Error(source_ + ": no column '" + name + "'");
}

const std::string& CsvTable::cell(std::size_t row, const std::string& name) const {
    return rows_.at(row).at(column(name));
}

double CsvTable::number(std::size_t row, const std::string& name) const {
    const std::string& text = cell(row, name);
    double value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size())
        throw Error(source_ + ": row " + std::to_string(row + 1) + ", column '" + name +
                    "' is not a number: '" + text + "'");
    return value;
}

void CsvTable::write(const std::string& path) const {
    const std::filesystem::path p(path);
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
    std::ofstream out(path);
    if (!out) throw Error(path + ": cannot write");
    auto line = [&](const std::vector<std::string>& cells) {
        for (std::size_t i = 0; i < cells.size(); ++i) out << (i ? "," : "") << csv_cell(cells[i]);
        out << '\n';
    };
    line(columns_);
    for (const auto& row : rows_) line(row);
    if (!out) throw Error(path + ": write failed");
}

CsvTable CsvTable::read(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw Error(path + ": cannot read");
    std::string line;
    if (!std::getline(in, line)) throw Error(path + ": empty file, no header");
    CsvTable table(split_csv_line(line));
    table.source_ = path;
    int line_no = 1;
    while (std::getline(in, line)) {
        ++line_no;
        if (line.empty()) continue;
        std::vector<std::string> cells = split_csv_line(line);
        if (cells.size() != table.columns_.size())
            throw Error(path + ":" + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
                        " cells, the header has " + std::to_string(table.columns_.size()));
        table.rows_.push_back(std::move(cells));
    }
    return table;
}

std::string path_in(const std::string& dir, const char* name) {
    return (std::filesystem::path(dir) / name).string();
}

std::string csv_number(double value) {
    if (!std::isfinite(value)) return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", value);
    return buf;
}

std::string csv_number(long long value) { return std::to_string(value); }

}  // namespace reel
