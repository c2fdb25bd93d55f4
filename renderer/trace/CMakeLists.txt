# reel_trace: a frame's device work, the Whitted tracer on OpenCL (kernels/trace/ and
# kernels/rig/): its scene upload, the trace-time 8-wide layout, device posing of rigs, and the
# independent double-precision reference tracer used by the tests and `reel bench error`.
add_library(reel_trace STATIC
    device_rig.cpp
    frame_renderer.cpp
    reference_tracer.cpp
    scene_upload.cpp
    tracer.cpp
    wide_layout.cpp)
reel_target_defaults(reel_trace)
target_link_libraries(reel_trace PUBLIC reel_bvh reel_sequences reel_cl glm::glm)
