# reel_batch: rendering a job's frames unattended: the frame loop and its writer thread, EXR
# and PNG frames (OpenImageIO) written through a temporary name, stats.csv, shards and their
# merge, the progress line and the signal handling that makes Ctrl-C resumable.
add_library(reel_batch STATIC
    builder_choice.cpp
    exr_reader.cpp
    exr_writer.cpp
    fault_point.cpp
    finished_frames.cpp
    file_lock.cpp
    frame_claim.cpp
    frame_loop.cpp
    frame_writer.cpp
    interrupt.cpp
    progress.cpp
    ray_estimate.cpp
    shard.cpp
    stale_temporaries.cpp
    stats_csv.cpp
    stats_merge.cpp)
reel_target_defaults(reel_batch)
target_link_libraries(reel_batch PUBLIC reel_job reel_trace reel_util
    PRIVATE OpenImageIO::OpenImageIO Threads::Threads)
