#pragma once
// CSV cells (RFC 4180) one line at a time: what the bench tables (renderer/plot/csv_table.h)
// and stats.csv (renderer/batch/stats_csv.h) both write and read back.

#include <string>
#include <vector>

namespace reel {

// One cell as written: quoted (RFC 4180) when it holds a comma, a quote or a line break.
std::string csv_cell(const std::string& cell);
// The cells of one line: quoted cells unquoted, a trailing '\r' dropped. Cells cannot span
// lines here; none of reel's do.
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace reel
