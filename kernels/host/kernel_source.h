#pragma once
// Kernel sources by path relative to kernels/: from the table embedded at build time, or
// from REEL_KERNEL_DIR on disk when that is set (for editing kernels without rebuilding).
// #include "..." lines are expanded here, with #line markers, so the OpenCL compiler needs
// no include path and its build log points at the real file and line.

#include <string>

namespace reel {

// Reads one file verbatim; throws Error naming the path when it does not exist.
std::string read_kernel_file(const std::string& path);

// The file with every #include "x" expanded (x relative to the including file's folder,
// then to kernels/), each expansion framed by #line markers.
std::string expand_kernel_source(const std::string& path);

}  // namespace reel
