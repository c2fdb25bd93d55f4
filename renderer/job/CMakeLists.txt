# reel_job: a job file (yaml-cpp) read into a Job with --set overrides and errors that name
# file, line, column and key; and what a job's or a scene's frames will need (`reel info`).
add_library(reel_job STATIC
    frame_files.cpp
    job.cpp
    job_overrides.cpp
    job_yaml.cpp
    scene_info.cpp
    yaml_reader.cpp)
reel_target_defaults(reel_job)
target_link_libraries(reel_job PUBLIC reel_trace reel_util PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
