#pragma once
// The frame loop's writer thread: tasks (encode and write one frame) run in order on one
// thread, fed through a bounded queue so that rendering frame i+1 overlaps writing frame i while
// memory stays bounded (a producer that gets `capacity` frames ahead blocks). The first error a
// task throws is rethrown to the producer by the next push() or by finish(); tasks queued after
// a failure are dropped.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace reel {

class FrameWriter {
  public:
    using Task = std::function<void()>;

    explicit FrameWriter(std::size_t capacity = 2);
    // Runs the tasks still queued (frames already rendered are worth keeping) unless one failed,
    // then joins. Errors are swallowed here; call finish() to see them.
    ~FrameWriter();
    FrameWriter(const FrameWriter&) = delete;
    FrameWriter& operator=(const FrameWriter&) = delete;

    // Queues `task`, blocking while `capacity` tasks wait. Rethrows an earlier task's error.
    void push(Task task);

    // Waits until every queued task has run, stops the thread and rethrows the first error.
    void finish();

    // The largest number of tasks that were waiting at once (for tests).
    std::size_t max_queued() const;

  private:
    void run();
    void stop_and_join();

    const std::size_t capacity_;
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<Task> queue_;
    std::exception_ptr error_;
    std::size_t max_queued_ = 0;
    bool stopping_ = false;
    std::thread thread_;
};

}  // namespace reel
