# reel_preview: watching a render. The movie step after the frames (output.movie and
# `reel preview`): PNG previews made from EXRs, a contact sheet (OpenImageIO), movie.mp4 and
# movie.gif (ffmpeg as a child process); and `reel stats plot` (gnuplot through reel_plot).
add_library(reel_preview STATIC
    contact_sheet.cpp
    ffmpeg_movie.cpp
    frame_files.cpp
    label_font.cpp
    movie_step.cpp
    previews_from_exr.cpp
    stats_plot.cpp)
reel_target_defaults(reel_preview)
target_link_libraries(reel_preview PUBLIC reel_batch reel_job reel_plot reel_sequences
    PRIVATE OpenImageIO::OpenImageIO)
