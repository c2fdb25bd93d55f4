#pragma once
// The one place that configures the Khronos C++ bindings, so every file sees the same API.
// MINIMUM 110: Debian's opencl.hpp 2023.02 does not compile with 120 (POCL_NOTES.md).
// Exceptions stay off: every call's status goes through check_cl(), which names the call.

#define CL_HPP_TARGET_OPENCL_VERSION 300
#define CL_HPP_MINIMUM_OPENCL_VERSION 110
#include <CL/opencl.hpp>
