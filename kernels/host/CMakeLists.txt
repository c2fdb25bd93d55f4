# reel_cl: the host-side OpenCL runtime (device choice, context and queue, program cache,
# error names, PoCL's worker pinning) and reel's error types (error.h, header-only), which every layer above uses.
# Depends only on libOpenCL and the embedded kernels, so bvh/ and sequences/ can use it
# without pulling in any image or file-format library.
add_library(reel_cl STATIC
    check.cpp
    context.cpp
    device_choice.cpp
    growing_buffer.cpp
    kernel_args.cpp
    kernel_source.cpp
    pocl_affinity.cpp)
reel_target_defaults(reel_cl)
target_link_libraries(reel_cl PUBLIC OpenCL::OpenCL reel_kernels)
target_compile_definitions(reel_cl PUBLIC CL_TARGET_OPENCL_VERSION=300)
