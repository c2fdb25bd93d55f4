# renderer/preview: frames found by their pattern, previews made from EXRs, the contact sheet's
# grid and pixels, movies checked with ffprobe (frame count, rate, size), what a missing or
# failing ffmpeg leaves, and stats.csv plots. Tiny frames written here, no rendering, so the
# binary runs in seconds; ffmpeg and gnuplot are child processes, as in reel.
reel_add_test_binary(reel_preview_tests
    SOURCES
        contact_sheet_test.cpp
        ffmpeg_movie_test.cpp
        frame_files_test.cpp
        movie_step_test.cpp
        previews_from_exr_test.cpp
        stats_plot_test.cpp
    LIBS reel_preview OpenImageIO::OpenImageIO
    LABELS preview)
