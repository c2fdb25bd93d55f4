# The Whitted tracer on PoCL against the double-precision reference tracer, robustness
# (watertightness, acne, degenerate input), the per-frame feature switches, the trace-time
# 8-wide layout and device posing of rigs.
reel_add_test_binary(reel_renderer_tests
    SOURCES scene_upload_test.cpp tracer_test.cpp tracer_robustness_test.cpp
            demo_clip_test.cpp device_rig_test.cpp wide_layout_test.cpp camera_ray_test.cpp
            pixel_mapping_test.cpp
    LIBS reel_renderer_fixtures reel_trace
    LABELS renderer)
