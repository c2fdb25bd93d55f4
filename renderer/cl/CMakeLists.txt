# reel_cl: the OpenCL runtime layer (device choice, context and queue, program cache,
# error names). Depends only on libOpenCL and the embedded kernels, so bvh/ can use it
# without pulling in any image or file-format library.
add_library(reel_cl STATIC
    check.cpp
    context.cpp
    device_choice.cpp
    kernel_source.cpp)
reel_target_defaults(reel_cl)
target_link_libraries(reel_cl PUBLIC OpenCL::OpenCL reel_kernels)
target_compile_definitions(reel_cl PUBLIC CL_TARGET_OPENCL_VERSION=300)
