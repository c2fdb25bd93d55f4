# The same kernels on three OpenCL implementations (label opencl-impls, and e2e so that the
# sanitizer pass skips them): PoCL, Mesa's rusticl on its llvmpipe CPU device, and Oclgrind,
# which simulates every work-item and reports data races and API misuse that PoCL, running a
# group's work-items one after another, hides. compare_implementations.cmake does each check.
add_executable(reel_race_probe race_probe.cpp)
reel_target_defaults(reel_race_probe)
target_link_libraries(reel_race_probe PRIVATE reel_cl)

set(compare ${CMAKE_CURRENT_SOURCE_DIR}/compare_implementations.cmake)
set(obj ${REEL_SHARED_DATA_DIR}/obj)

# reel_add_impl_test(name MODE mode [OCLGRIND] [PIXELS tiles|spans] [LABEL label] ARGS a;b;...):
# one check (label opencl-impls unless given), its files in <build>/tests/opencl_impls/<name>/.
function(reel_add_impl_test name)
    cmake_parse_arguments(ARG "OCLGRIND" "MODE;PIXELS;LABEL" "ARGS" ${ARGN})
    if(NOT ARG_LABEL)
        set(ARG_LABEL opencl-impls)
    endif()
    set(oclgrind 0)
    if(ARG_OCLGRIND)
        set(oclgrind 1)
    endif()
    add_test(NAME opencl_impls.${name}
        COMMAND ${CMAKE_COMMAND} -DMODE=${ARG_MODE} -DREEL=$<TARGET_FILE:reel>
            -DPROBE=$<TARGET_FILE:reel_race_probe> -DOCLGRIND=${oclgrind} -DPIXELS=${ARG_PIXELS}
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${name} "-DARGS=${ARG_ARGS}" -P ${compare})
    set_tests_properties(opencl_impls.${name} PROPERTIES
        LABELS "${ARG_LABEL};e2e" SKIP_REGULAR_EXPRESSION "SKIPPED:")
endfunction()

# Trees: thresholds forced low so that a few thousand triangles go through the large, medium
# and small stages; PoCL builds in its CPU launch shape, rusticl in its own, Oclgrind in a
# GPU's (strided loops, shared bin atomics, 32-wide small groups).
set(stages --large-threshold 1024 --small-threshold 64)
reel_add_impl_test(trees_bunny MODE trees OCLGRIND ARGS ${obj}/bunny.obj ${stages})
reel_add_impl_test(trees_teapot MODE trees ARGS ${obj}/teapot.obj ${stages})
reel_add_impl_test(trees_sphere_field MODE trees
    ARGS builtin:sphere-field:n=6000 ${stages} --bins 8 --leaf 2)
reel_add_impl_test(oclgrind_reports_a_race MODE race)
# The Morton-order builder: every level of its hierarchy in one shape on every implementation.
reel_add_impl_test(trees_bunny_lbvh MODE trees OCLGRIND ARGS ${obj}/bunny.obj --builder lbvh)
reel_add_impl_test(trees_sphere_field_lbvh MODE trees
    ARGS builtin:sphere-field:n=6000 --builder lbvh --leaf 2)

# dragon_res3 (48K triangles, 52 launches in a GPU's shape) under Oclgrind takes minutes, so it
# has a label of its own that `make unit` leaves out: `make oclgrind-dragon` runs it.
reel_add_impl_test(trees_dragon_res3 MODE trees OCLGRIND LABEL oclgrind-dragon
    ARGS ${obj}/dragon_res3.obj)

# Frames under Oclgrind: every material and light variant with both pixel mappings, a skinned
# and textured frame and a morphed one posed on the device.
set(jobs ${CMAKE_CURRENT_SOURCE_DIR})
reel_add_impl_test(oclgrind_demo_frame_tiles MODE render PIXELS tiles ARGS ${jobs}/demo_frame.yaml)
reel_add_impl_test(oclgrind_demo_frame_spans MODE render PIXELS spans ARGS ${jobs}/demo_frame.yaml)
reel_add_impl_test(oclgrind_skinned_frame MODE render PIXELS tiles ARGS ${jobs}/skinned_frame.yaml)
reel_add_impl_test(oclgrind_morph_frame MODE render PIXELS tiles ARGS ${jobs}/morph_frame.yaml)

# The golden clips (every kernel variant: mirror, glass, textures, skin, morph, every light
# type) within their thresholds on rusticl.
reel_add_impl_test(rusticl_golden_clips MODE rusticl
    ARGS $<TARGET_FILE:reel_golden_tests> --gtest_filter=*MatchesCommittedImages*)
