find_package(nlohmann_json 3 REQUIRED)
# Job files (schema, --set overrides, errors with file:line:column: key) and `reel info`'s
# library side (scene_info_test parses its JSON).
reel_add_test_binary(reel_job_tests
    SOURCES job_test.cpp scene_info_test.cpp
    LIBS reel_job nlohmann_json::nlohmann_json
    LABELS job)
