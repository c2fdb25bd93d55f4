# CSV tables (read back, quoting, errors naming the file and line) and gnuplot scripts and plots
# (the second y axis).
reel_add_test_binary(reel_plot_tests
    SOURCES csv_table_test.cpp plot_test.cpp
    LIBS reel_plot
    LABELS plot)
