# reel_plot: CSV tables and the PNG plots gnuplot draws from them. Below renderer/bench, so that
# `reel bench report` and `reel stats plot` (renderer/preview) draw the same way; it needs only
# the C++ library, so the minimal reel-bench-gpu still links it.
add_library(reel_plot STATIC
    csv_table.cpp
    plot.cpp)
reel_target_defaults(reel_plot)
target_link_libraries(reel_plot PUBLIC reel_util)
