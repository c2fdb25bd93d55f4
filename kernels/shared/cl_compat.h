#ifndef REEL_SHARED_CL_COMPAT_H
#define REEL_SHARED_CL_COMPAT_H
/* The dialect shared by host C++ and OpenCL C. Every struct that crosses the host/device
 * boundary is built only from these same-size types, so one definition serves both sides:
 * no float3 (12 bytes on the host, 16 on the device), no bool, size_t, pointers or enums. */

/* OpenCL C, as a runtime compiles it (__OPENCL_VERSION__) or as clang does offline for
 * nvptx64/amdgcn, which defines only __OPENCL_C_VERSION__ (tests/kernels/offline_compile_test). */
#if defined(__OPENCL_VERSION__) || defined(__OPENCL_C_VERSION__)
#define REEL_OPENCL_C 1
#endif

#ifdef REEL_OPENCL_C
/* OpenCL C may contract a*b+c into an fma by default; the host is built with
 * -ffp-contract=off, and both must round alike for byte-identical builds. */
#pragma OPENCL FP_CONTRACT OFF
typedef int i32;
typedef uint u32;
typedef float4 f32x4;
#define REEL_GLOBAL __global
#define REEL_STATIC_ASSERT(cond, name) typedef char name##_check[(cond) ? 1 : -1]
#define REEL_ALIGN16 __attribute__((aligned(16)))
#else
#include <cmath>
#include <cstdint>
/* Shared scalar code calls the OpenCL built-ins by their C names. */
using std::fmax;
using std::fmin;
using std::isfinite;
typedef std::int32_t i32;
typedef std::uint32_t u32;
/* Mirrors OpenCL's float4 for bulk arrays read with 16-byte loads; only .x/.y/.z/.w are used
 * by shared code, which works on both sides. */
struct alignas(16) f32x4 {
    float x, y, z, w;
};
#define REEL_GLOBAL
#define REEL_STATIC_ASSERT(cond, name) static_assert(cond, #name)
#define REEL_ALIGN16 alignas(16)
#endif

/* static rather than plain inline: OpenCL C follows C99, where a plain inline function
 * without an extern definition fails to link. On the device every function is inlined into
 * its kernel, as PoCL does anyway: Oclgrind 21.10 cannot run a kernel in which an inlined
 * function's struct result was passed on to a call left out of line (the inliner's
 * llvm.experimental.noalias.scope.decl, which it does not know). A build at -O0 defines
 * REEL_NO_FORCED_INLINE, since there the always-inliner would emit that intrinsic with no
 * pass left to remove it (tests/opencl_impls, kernels/NOTES.md). */
#if defined(REEL_OPENCL_C) && !defined(REEL_NO_FORCED_INLINE)
#define REEL_INLINE static inline __attribute__((always_inline))
#else
#define REEL_INLINE static inline
#endif

REEL_STATIC_ASSERT(sizeof(f32x4) == 16, f32x4_is_16_bytes);

#endif
