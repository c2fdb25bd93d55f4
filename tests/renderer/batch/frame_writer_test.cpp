// The writer thread: order, the bound on queued frames, error propagation, draining.

#include "renderer/batch/frame_writer.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <vector>

#include "kernels/host/error.h"
#include "tests/support/error_text.h"

namespace reel {
namespace {

TEST(FrameWriter, RunsTasksInOrderAndNeverQueuesMoreThanItsCapacity) {
    std::vector<int> done;  // written by the writer thread only, read after finish()
    FrameWriter writer(2);
    for (int i = 0; i < 8; ++i) {
        writer.push([&done, i] {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));  // a slow disk
            done.push_back(i);
        });
    }
    writer.finish();
    EXPECT_EQ(done, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
    EXPECT_LE(writer.max_queued(), 2u);
    EXPECT_GE(writer.max_queued(), 1u);
}

TEST(FrameWriter, AnErrorReachesTheProducer) {
    std::atomic<int> ran{0};
    FrameWriter writer(1);
    writer.push([] { throw Error("disk full"); });
    // The error surfaces on one of the next pushes at the latest on finish().
    EXPECT_EQ(test::error_text([&] {
                  for (int i = 0; i < 100; ++i) {
                      writer.push([&] { ++ran; });
                      std::this_thread::sleep_for(std::chrono::milliseconds(1));
                  }
                  writer.finish();
              }),
              "disk full");
    EXPECT_EQ(ran.load(), 0);              // nothing runs after a failure
    EXPECT_THROW(writer.finish(), Error);  // and it stays reported
}

TEST(FrameWriter, DestructorWritesWhatIsQueued) {
    std::atomic<int> ran{0};
    {
        FrameWriter writer(3);
        for (int i = 0; i < 3; ++i)
            writer.push([&] {
                std::this_thread::sleep_for(std::chrono::milliseconds(2));
                ++ran;
            });
    }
    EXPECT_EQ(ran.load(), 3);
}

}  // namespace
}  // namespace reel
