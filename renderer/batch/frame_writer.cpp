#include "renderer/batch/frame_writer.h"

#include <algorithm>

#include "kernels/host/error.h"

namespace reel {

FrameWriter::FrameWriter(std::size_t capacity) : capacity_(capacity) {
    REEL_CHECK(capacity >= 1);
    thread_ = std::thread([this] { run(); });
}

FrameWriter::~FrameWriter() { stop_and_join(); }

void FrameWriter::push(Task task) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return error_ || queue_.size() < capacity_; });
    if (error_) std::rethrow_exception(error_);
    REEL_CHECK(!stopping_);
    queue_.push_back(std::move(task));
    max_queued_ = std::max(max_queued_, queue_.size());
    changed_.notify_all();
}

void FrameWriter::finish() {
    stop_and_join();
    std::lock_guard lock(mutex_);
    if (error_) std::rethrow_exception(error_);
}

std::size_t FrameWriter::max_queued() const {
    std::lock_guard lock(mutex_);
    return max_queued_;
}

void FrameWriter::stop_and_join() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    changed_.notify_all();
    if (thread_.joinable()) thread_.join();
}

void FrameWriter::run() {
    while (true) {
        Task task;
        {
            std::unique_lock lock(mutex_);
            changed_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
            if (queue_.empty()) return;  // stopping and drained
            task = std::move(queue_.front());
            queue_.pop_front();
        }
        // The slot is free as soon as the task leaves the queue: the producer may render the
        // next frame while this one is written.
        changed_.notify_all();
        try {
            task();
        } catch (...) {
            std::lock_guard lock(mutex_);
            error_ = std::current_exception();
            queue_.clear();
            changed_.notify_all();
            return;
        }
    }
}

}  // namespace reel
