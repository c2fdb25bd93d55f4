#pragma once
// `reel bench report OUTDIR`: report.md from the CSVs that the other `reel bench` commands
// wrote into OUTDIR (each section appears when its CSV is there; machine.csv is required),
// with the PNG plots redrawn from the same CSVs and linked. Beside each build figure stands
// the floor it chases: bytes moved over the measured copy bandwidth, and launches times the
// measured launch latency, with the measured/floor ratio.

#include <string>

namespace reel {

// The markdown text; throws Error when DIR/machine.csv is missing or a CSV is malformed.
// Does not draw plots; links the PNGs that exist in `dir`.
std::string report_markdown(const std::string& dir);

// Draws every plot whose CSV is present (when gnuplot is installed), then writes
// DIR/report.md. Returns its path.
std::string write_report(const std::string& dir);

}  // namespace reel
