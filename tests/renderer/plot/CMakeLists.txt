# CSV tables (read back, quoting, errors naming the file and line) and the gnuplot scripts
# that plots are drawn with.
reel_add_test_binary(reel_plot_tests
    SOURCES csv_table_test.cpp
    LIBS reel_plot
    LABELS plot)
