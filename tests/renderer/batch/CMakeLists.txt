# The frame loop in process (frames, resume, shards, a stop request, the summary; it renders
# on the OpenCL device, PoCL here), its writer thread, EXR/PNG frames (read back with
# OpenImageIO), stats.csv, shard selection and merging, the progress line, the signal handler.
reel_add_test_binary(reel_batch_tests
    SOURCES
        builder_choice_test.cpp
        exr_writer_test.cpp
        frame_claim_test.cpp
        frame_loop_batch_test.cpp
        frame_loop_test.cpp
        frame_writer_test.cpp
        interrupt_test.cpp
        progress_test.cpp
        ray_estimate_test.cpp
        shard_test.cpp
        stale_temporaries_test.cpp
        stats_csv_test.cpp
        stats_merge_test.cpp
    LIBS reel_batch OpenImageIO::OpenImageIO
    LABELS batch)
