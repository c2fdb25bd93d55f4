# renderer/ is the layer above bvh/ and sequences/. Its folders group it by concern, from the
# bottom: util/ (small shared helpers), trace/ (the tracer's host side), then plot/, job/,
# batch/, compare/, golden/ and preview/; cli/ and bench/ are the layer on top.
find_package(glm CONFIG REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
# GLOBAL so the tests can read frames back with the same target.
find_package(OpenImageIO REQUIRED GLOBAL)
# Debian's OpenImageIO 2.4 config lists /usr/include/opencv4 (present where the package was
# built) among the target's include directories, and CMake rejects a target with a missing
# include path; keep only the folders that exist.
foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
    get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
    if(dirs)
        set(kept "")
        foreach(dir IN LISTS dirs)
            if(EXISTS "${dir}")
                list(APPEND kept "${dir}")
            endif()
        endforeach()
        set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${kept}")
    endif()
endforeach()

add_subdirectory(util)
add_subdirectory(trace)
add_subdirectory(plot)
add_subdirectory(job)
add_subdirectory(batch)
add_subdirectory(compare)
add_subdirectory(golden)
add_subdirectory(preview)
add_subdirectory(bench)
add_subdirectory(cli)
