# The `reel` executable from the outside: exit codes and one-line errors (through
# support/expect_failure.cmake), dry runs, every example job, the Slurm script under a fake
# Slurm environment. processes/ runs it as child processes the way a farm does.

add_test(NAME cli.help COMMAND reel --help)
set_tests_properties(cli.help PROPERTIES PASS_REGULAR_EXPRESSION "devices" LABELS cli)

add_test(NAME cli.devices_lists_a_device COMMAND reel devices)
set_tests_properties(cli.devices_lists_a_device PROPERTIES
    PASS_REGULAR_EXPRESSION "reel would use \\[[0-9]+\\]" LABELS cli)

# REEL_DEVICE naming nothing must fail with one line that names the request.
reel_add_failure_test(cli.unknown_device_fails
    ARGS devices
    ENV REEL_DEVICE=nonexistent
    EXIT 1 STDERR "^error: REEL_DEVICE='nonexistent' matches no OpenCL" ONE_LINE)
set_tests_properties(cli.unknown_device_fails PROPERTIES LABELS cli)

reel_add_failure_test(cli.unknown_command_is_usage_error
    ARGS no-such-command
    EXIT 2 STDERR "subcommand|no-such-command")
set_tests_properties(cli.unknown_command_is_usage_error PROPERTIES LABELS cli)

# A kernel that does not compile (REEL_KERNEL_DIR pointing at a broken source) must end in a
# clean error that shows the compiler's log, not a crash. (PoCL's compiler also prints
# "1 error generated." on stderr by itself, so the line is not anchored.)
set(broken_kernels ${CMAKE_CURRENT_BINARY_DIR}/broken_kernels)
file(MAKE_DIRECTORY ${broken_kernels}/build)
file(WRITE ${broken_kernels}/build/gpu_builder.cl
    "__kernel void prim_bounds(__global int* x) { x[0] = this_is_not_declared; }\n")
reel_add_failure_test(cli.broken_kernel_shows_build_log
    ARGS "bvh,builtin:sphere-field:n=100"
    ENV REEL_KERNEL_DIR=${broken_kernels}
    EXIT 1 STDERR "error: kernel build/gpu_builder.cl failed to compile.*this_is_not_declared")
set_tests_properties(cli.broken_kernel_shows_build_log PROPERTIES LABELS cli)

reel_add_failure_test(cli.bvh_unknown_builtin_is_one_line_error
    ARGS "bvh,builtin:no-such-mesh"
    EXIT 1 STDERR "^error: .*no-such-mesh" ONE_LINE)
set_tests_properties(cli.bvh_unknown_builtin_is_one_line_error PROPERTIES LABELS cli)

reel_add_failure_test(cli.bvh_missing_file_is_one_line_error
    ARGS "bvh,/nonexistent/mesh.obj"
    EXIT 1 STDERR "^error: .*/nonexistent/mesh.obj" ONE_LINE)
set_tests_properties(cli.bvh_missing_file_is_one_line_error PROPERTIES LABELS cli)

reel_add_failure_test(cli.bvh_bad_bins_is_one_line_error
    ARGS "bvh,builtin:sphere-field:n=100,--bins,2"
    EXIT 1 STDERR "^error: bvh.bins must be 4..64" ONE_LINE)
set_tests_properties(cli.bvh_bad_bins_is_one_line_error PROPERTIES LABELS cli)

# reel bvh on a real asset: valid, and JSON that names the stages.
add_test(NAME cli.bvh_json_on_an_asset COMMAND reel bvh
    ${PROJECT_SOURCE_DIR}/../shared/data/obj/bunny.obj --json --repeat 1)
set_tests_properties(cli.bvh_json_on_an_asset PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "\"small_ms\".*\"valid\": true")

# reel info: glTF animations, a builtin clip's features, an OBJ sequence job, JSON, errors.
add_test(NAME cli.info_box_animated COMMAND reel info
    ${PROJECT_SOURCE_DIR}/../shared/data/gltf/BoxAnimated/BoxAnimated.glb)
set_tests_properties(cli.info_box_animated PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
    "frames +89 at 24 fps.*triangles +254 per frame, sampled at 50 of 89 frames.*rotation LINEAR")
add_test(NAME cli.info_interpolation_test_json COMMAND reel info --json --fps 30
    ${PROJECT_SOURCE_DIR}/../shared/data/gltf/InterpolationTest/InterpolationTest.glb)
set_tests_properties(cli.info_interpolation_test_json PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
    "\"fps\": 30.0.*\"name\": \"CubicSpline Scale\".*\"interpolation\": \"CUBICSPLINE\"")
add_test(NAME cli.info_builtin_clip_defines COMMAND reel info builtin:demo:detail=0.1)
set_tests_properties(cli.info_builtin_clip_defines PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
    "defines +-D REEL_HAS_NORMALS -D REEL_HAS_MIRROR -D REEL_HAS_REFRACTION")
add_test(NAME cli.info_obj_sequence_job COMMAND reel info
    ${PROJECT_SOURCE_DIR}/configs/obj-sequence/job.yaml)
set_tests_properties(cli.info_obj_sequence_job PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
    "OBJ sequence, files 1..12.*frames +12 at 12 fps.*\\(frames 1..12\\).*mirror")
reel_add_failure_test(cli.info_missing_pattern_is_one_line_error
    ARGS "info,${CMAKE_CURRENT_BINARY_DIR}/f_%04d.obj"
    EXIT 1 STDERR "^error: .*f_%04d.obj: no file matches the frame pattern" ONE_LINE)
set_tests_properties(cli.info_missing_pattern_is_one_line_error PROPERTIES LABELS cli)

# `reel render` from the outside: exit codes and one-line errors, dry runs.
reel_add_failure_test(cli.render_schema_error_is_one_line
    ARGS "render,${PROJECT_SOURCE_DIR}/configs/demo.yaml,--set,image.width=0"
    EXIT 1 STDERR "^error: --set image.width=0: image.width: must be 1..16384" ONE_LINE)
reel_add_failure_test(cli.render_resume_excludes_overwrite
    ARGS "render,${PROJECT_SOURCE_DIR}/configs/demo.yaml,--resume,--overwrite"
    EXIT 2 STDERR "excludes")
add_test(NAME cli.render_dry_run_lists_frames
    COMMAND reel render ${PROJECT_SOURCE_DIR}/configs/demo.yaml --dry-run --frames 3-9:3)
set_tests_properties(cli.render_dry_run_lists_frames PROPERTIES
    PASS_REGULAR_EXPRESSION "frames: {start: 3, end: 9, step: 3, missing: error}.*# 3 frames: 3, 6, 9")
# gltf_scene from --set: the dry run writes it back and opens that scene; a scene the file does
# not have, or a chosen scene for an input that is not glTF, is one line naming the job's scene.
add_test(NAME cli.render_dry_run_shows_gltf_scene
    COMMAND reel render ${PROJECT_SOURCE_DIR}/configs/box-animated.yaml --dry-run
        --set gltf_scene=0)
set_tests_properties(cli.render_dry_run_shows_gltf_scene PROPERTIES
    PASS_REGULAR_EXPRESSION "\nanimation: 0\ngltf_scene: 0\n.*# scene: BoxAnimated.glb .glTF,")
reel_add_failure_test(cli.render_unknown_gltf_scene_is_one_line
    ARGS "render,${PROJECT_SOURCE_DIR}/configs/box-animated.yaml,--dry-run,--set,gltf_scene=Night"
    EXIT 1 STDERR "^error: .*box-animated.yaml:[0-9]+:[0-9]+: scene: .*BoxAnimated.glb: no scene 'Night' .scenes: 0 .unnamed.." ONE_LINE)
reel_add_failure_test(cli.render_gltf_scene_of_a_builtin_is_one_line
    ARGS "render,${PROJECT_SOURCE_DIR}/configs/demo.yaml,--dry-run,--set,gltf_scene=1"
    EXIT 1 STDERR "^error: .*demo.yaml:[0-9]+:[0-9]+: scene: builtin:demo: has no glTF scene '1'" ONE_LINE)
set_tests_properties(cli.render_schema_error_is_one_line cli.render_resume_excludes_overwrite
    cli.render_dry_run_lists_frames cli.render_dry_run_shows_gltf_scene
    cli.render_unknown_gltf_scene_is_one_line cli.render_gltf_scene_of_a_builtin_is_one_line
    PROPERTIES LABELS cli)

# configs/farm/slurm-array.sh under a fake Slurm environment, with `echo` as reel: task 2 of a
# 0-3 array renders shard 2/4 with --resume and passes extra arguments on; a non-0-based array
# is refused.
set(slurm_script ${PROJECT_SOURCE_DIR}/configs/farm/slurm-array.sh)
add_test(NAME cli.slurm_array_task_is_its_shard COMMAND ${CMAKE_COMMAND} -E env
    REEL=echo SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_MAX=3
    SLURM_ARRAY_TASK_COUNT=4 bash ${slurm_script} shot.yaml --set image.spp=16)
set_tests_properties(cli.slurm_array_task_is_its_shard PROPERTIES
    PASS_REGULAR_EXPRESSION "^render shot.yaml --shard 2/4 --resume --set image.spp=16\n$")
add_test(NAME cli.slurm_array_must_start_at_0 COMMAND ${CMAKE_COMMAND} -E env
    REEL=echo SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_MAX=4
    bash ${slurm_script} shot.yaml)
set_tests_properties(cli.slurm_array_must_start_at_0 PROPERTIES WILL_FAIL TRUE)

# Every example job in configs/ is valid and its scene opens (a dry run renders nothing).
file(GLOB example_jobs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/configs/*.yaml)
foreach(job IN LISTS example_jobs)
    get_filename_component(name ${job} NAME_WE)
    add_test(NAME cli.example_job_${name} COMMAND reel render ${job} --dry-run)
    set_tests_properties(cli.example_job_${name} PROPERTIES
        PASS_REGULAR_EXPRESSION "# [0-9]+ frames: ")
    list(APPEND example_job_tests cli.example_job_${name})
endforeach()

# reel stats merge from the outside: a one-line error and exit code 1.
reel_add_failure_test(cli.merge_without_shards_is_one_line
    ARGS "stats,merge,${CMAKE_CURRENT_BINARY_DIR}"
    EXIT 1 STDERR "^error: .*no shard statistics files" ONE_LINE)
reel_add_failure_test(cli.bad_shard_is_one_line
    ARGS "render,${PROJECT_SOURCE_DIR}/configs/demo.yaml,--shard,4/4,--dry-run"
    EXIT 1 STDERR "^error: --shard: the shard index is 0-based" ONE_LINE)
add_test(NAME cli.dry_run_lists_the_shard COMMAND reel render
    ${PROJECT_SOURCE_DIR}/configs/demo.yaml --dry-run --shard 1/4 --shard-mode blocks)
set_tests_properties(cli.dry_run_lists_the_shard PROPERTIES PASS_REGULAR_EXPRESSION
    "# shard 1 of 4 \\(blocks\\) of 48 frames; statistics in stats.shard-1-of-4.csv\n# 12 frames: 12, 13, ")
set_tests_properties(cli.slurm_array_task_is_its_shard cli.slurm_array_must_start_at_0
    cli.merge_without_shards_is_one_line cli.bad_shard_is_one_line
    cli.dry_run_lists_the_shard ${example_job_tests} PROPERTIES LABELS cli)

# reel compare and reel golden from the outside: the exit code scripts and CI read (0 same,
# 1 different) and one-line errors for bad paths and missing goldens.
set(wave_goldens ${PROJECT_SOURCE_DIR}/tests/golden/images/wave)
add_test(NAME cli.compare_same_folders_exit_0 COMMAND reel compare ${wave_goldens} ${wave_goldens})
set_tests_properties(cli.compare_same_folders_exit_0 PROPERTIES
    PASS_REGULAR_EXPRESSION "same: 4 frames within the thresholds")
reel_add_failure_test(cli.compare_same_folders_exit_code_0
    ARGS compare,${wave_goldens},${wave_goldens} EXIT 0 STDERR "^$")
# A limit flag alone replaces the exact-equality default.
reel_add_failure_test(cli.compare_a_loose_limit_alone_passes
    ARGS compare,${wave_goldens}/frame_0000.exr,${wave_goldens}/frame_0012.exr,--max-rmse,10
    EXIT 0 STDERR "^$")
reel_add_failure_test(cli.compare_different_frames_exit_1
    ARGS compare,${wave_goldens}/frame_0000.exr,${wave_goldens}/frame_0012.exr EXIT 1 STDERR "^$")
reel_add_failure_test(cli.compare_missing_side_is_one_line
    ARGS compare,${wave_goldens},${wave_goldens}/none EXIT 1 STDERR "^error: .*/none: no such file or folder\n$"
    ONE_LINE)
reel_add_failure_test(cli.compare_file_against_folder_is_one_line
    ARGS compare,${wave_goldens},${wave_goldens}/frame_0000.exr EXIT 1
    STDERR "^error: .*frame_0000.exr: is a file but .* is a folder" ONE_LINE)
reel_add_failure_test(cli.golden_check_without_record_is_one_line
    ARGS golden,check,${PROJECT_SOURCE_DIR}/configs/demo.yaml,${wave_goldens} EXIT 1
    STDERR "^error: .*/wave/golden.yaml: no golden manifest; record the goldens first" ONE_LINE)
reel_add_failure_test(cli.compare_bad_threshold_is_usage_error
    ARGS compare,a,b,--max-pixel-fraction,2 EXIT 2 STDERR "max-pixel-fraction")
set_tests_properties(cli.compare_same_folders_exit_0 cli.compare_same_folders_exit_code_0
    cli.compare_a_loose_limit_alone_passes cli.compare_different_frames_exit_1
    cli.compare_missing_side_is_one_line cli.compare_file_against_folder_is_one_line
    cli.golden_check_without_record_is_one_line cli.compare_bad_threshold_is_usage_error
    PROPERTIES LABELS cli)

# reel preview from the outside: one-line errors naming the folder or the missing package, and a
# usage error for a contact sheet of every 0th frame. (tests/renderer/cli/processes makes movies.)
set(preview_empty ${CMAKE_CURRENT_BINARY_DIR}/preview_empty)
set(empty_path ${CMAKE_CURRENT_BINARY_DIR}/empty_path)
file(MAKE_DIRECTORY ${preview_empty} ${empty_path})
reel_add_failure_test(cli.preview_empty_folder_is_one_line
    ARGS "preview,${preview_empty}"
    EXIT 1 STDERR "^error: .*/preview_empty: no frames named frame_%04d.exr" ONE_LINE)
reel_add_failure_test(cli.preview_missing_folder_is_one_line
    ARGS "preview,${CMAKE_CURRENT_BINARY_DIR}/no_such_render"
    EXIT 1 STDERR "^error: .*/no_such_render: no such folder" ONE_LINE)
reel_add_failure_test(cli.preview_without_ffmpeg_is_one_line
    ARGS "preview,${preview_empty}"
    ENV PATH=${empty_path}
    EXIT 1 STDERR "^error: ffmpeg not found on PATH: install the Debian package ffmpeg" ONE_LINE)
reel_add_failure_test(cli.preview_every_0_is_usage_error
    ARGS "preview,${preview_empty},--every,0"
    EXIT 2 STDERR "--every")
# output.movie with no ffmpeg fails before the scene is rendered; the dry run shows the key.
reel_add_failure_test(cli.render_movie_without_ffmpeg_is_one_line
    ARGS "render,${PROJECT_SOURCE_DIR}/configs/demo.yaml,--set,output.dir=${CMAKE_CURRENT_BINARY_DIR}/movie_without_ffmpeg"
    ENV PATH=${empty_path}
    EXIT 1 STDERR "^error: ffmpeg not found on PATH: install the Debian package ffmpeg" ONE_LINE)
add_test(NAME cli.render_dry_run_shows_the_movie COMMAND reel render
    ${PROJECT_SOURCE_DIR}/configs/demo.yaml --dry-run --set output.movie.gif=true)
set_tests_properties(cli.render_dry_run_shows_the_movie PROPERTIES PASS_REGULAR_EXPRESSION
    "\n  movie: {mp4: true, gif: true, contact_sheet: true, every: 0}\n")
set_tests_properties(cli.preview_empty_folder_is_one_line cli.preview_missing_folder_is_one_line
    cli.preview_without_ffmpeg_is_one_line cli.preview_every_0_is_usage_error
    cli.render_movie_without_ffmpeg_is_one_line cli.render_dry_run_shows_the_movie
    PROPERTIES LABELS cli)

# reel stats plot from the outside: no stats.csv, a malformed one, no gnuplot; one line each.
set(plot_bad ${CMAKE_CURRENT_BINARY_DIR}/stats_plot_bad)
file(WRITE ${plot_bad}/stats.csv "frame,triangles,build_ms,trace_ms\n0,12,1.5,20\n1,12\n")
reel_add_failure_test(cli.stats_plot_without_stats_csv_is_one_line
    ARGS "stats,plot,${preview_empty}"
    EXIT 1 STDERR "^error: .*/preview_empty/stats.csv: no such file" ONE_LINE)
reel_add_failure_test(cli.stats_plot_malformed_csv_is_one_line
    ARGS "stats,plot,${plot_bad}"
    EXIT 1 STDERR "^error: .*/stats_plot_bad/stats.csv:3: 2 cells, the header has 4" ONE_LINE)
reel_add_failure_test(cli.stats_plot_without_gnuplot_is_one_line
    ARGS "stats,plot,${plot_bad}"
    ENV PATH=${empty_path}
    EXIT 1 STDERR "^error: gnuplot not found on PATH: install the Debian package gnuplot-nox"
    ONE_LINE)
set_tests_properties(cli.stats_plot_without_stats_csv_is_one_line
    cli.stats_plot_malformed_csv_is_one_line cli.stats_plot_without_gnuplot_is_one_line
    PROPERTIES LABELS cli)

# README.md's "Using reel" block, every command in order, read from README.md itself, in a
# scratch clone with a smaller demo job (readme_commands.sh says how); also that README.md's
# test command is the one .ci/run runs. Renders, movies and a bench run: e2e.
add_test(NAME cli.readme_using_reel_commands COMMAND bash
    ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:reel>
    ${REEL_SHARED_DATA_DIR}/.. ${CMAKE_CURRENT_BINARY_DIR}/readme_commands)
set_tests_properties(cli.readme_using_reel_commands PROPERTIES LABELS "cli;e2e" TIMEOUT 300)
