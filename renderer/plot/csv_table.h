#pragma once
// CSV files as tables: a header row and string cells. Every `reel bench` command writes one or
// more of these and `reel bench report` reads them back, so both sides agree on one reader and
// one writer. Cells holding a comma or a quote are quoted (RFC 4180).

#include <string>
#include <vector>

#include "renderer/util/csv_cells.h"

namespace reel {

class CsvTable {
  public:
    CsvTable() = default;
    explicit CsvTable(std::vector<std::string> columns);

    const std::vector<std::string>& columns() const { return columns_; }
    const std::vector<std::vector<std::string>>& rows() const { return rows_; }
    std::size_t row_count() const { return rows_.size(); }

    // Appends a row; throws InternalError unless it has one cell per column.
    void add_row(std::vector<std::string> cells);

    // Column index by name; throws Error naming the column (and the table's source) if absent.
    std::size_t column(const std::string& name) const;
    bool has_column(const std::string& name) const;
    const std::string& cell(std::size_t row, const std::string& name) const;
    // The cell as a number; throws Error when it does not parse.
    double number(std::size_t row, const std::string& name) const;

    // Writes header and rows to `path` (folders created); throws Error on failure.
    void write(const std::string& path) const;
    // Reads a file written by write(); throws Error for a missing file or a ragged row.
    static CsvTable read(const std::string& path);

  private:
    std::vector<std::string> columns_;
    std::vector<std::vector<std::string>> rows_;
    std::string source_ = "csv";
};

// DIR/NAME as a path string: the files a bench writes into its --out folder and the report
// reads back.
std::string path_in(const std::string& dir, const char* name);

// Numbers as the CSVs store them: up to 6 significant digits, no locale.
std::string csv_number(double value);
std::string csv_number(long long value);
inline std::string csv_number(int value) { return csv_number(static_cast<long long>(value)); }

}  // namespace reel
