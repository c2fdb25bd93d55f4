# kernels/ is the lowest layer: the device sources, the structs host and device share
# (shared/), and the host-side OpenCL runtime that compiles and launches them (host/).
#
# Every device file (.cl sources and the headers they include, kernels/shared/ among them) is
# embedded into the binary as a string literal, keyed by its path relative to this folder.
# The program loader expands #include from that table (or from REEL_KERNEL_DIR on disk), so a
# build never depends on the working directory. host/ is C++ and is not embedded.
file(GLOB_RECURSE reel_kernel_files CONFIGURE_DEPENDS
     RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cl ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(FILTER reel_kernel_files EXCLUDE REGEX "^host/")
list(SORT reel_kernel_files)

set(reel_kernel_abs "")
foreach(f IN LISTS reel_kernel_files)
    list(APPEND reel_kernel_abs ${CMAKE_CURRENT_SOURCE_DIR}/${f})
endforeach()

set(embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_kernels.cpp)
add_custom_command(
    OUTPUT ${embedded_cpp}
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
            "-DFILES=${reel_kernel_files}" -DOUTPUT=${embedded_cpp}
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_kernels.cmake
    DEPENDS ${reel_kernel_abs} ${PROJECT_SOURCE_DIR}/cmake/embed_kernels.cmake
    COMMENT "Embedding OpenCL kernels"
    VERBATIM)

add_library(reel_kernels STATIC ${embedded_cpp} host/embedded_kernels.h)
reel_target_defaults(reel_kernels)

add_subdirectory(host)
