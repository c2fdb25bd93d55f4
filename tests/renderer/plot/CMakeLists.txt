# CSV tables (read back, quoting, errors naming the file and line), gnuplot scripts and plots
# (the second y axis), and the child processes that gnuplot and ffmpeg run as (PATH lookup, the
# missing-program error, captured output).
reel_add_test_binary(reel_plot_tests
    SOURCES csv_table_test.cpp plot_test.cpp run_program_test.cpp
    LIBS reel_plot
    LABELS plot)
