#pragma once
// A small queue between one producer thread and its consumers that never blocks the producer:
// when it is full the oldest item goes (and is counted), because a live view wants the newest
// state, not a backlog. Consumers may wait for an item with a timeout, so they stop on time.
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <stdexcept>

namespace flexnav {

template <typename T>
class BoundedQueue {
 public:
  explicit BoundedQueue(std::size_t capacity) : capacity_(capacity) {
    if (capacity == 0) throw std::invalid_argument("a bounded queue needs a capacity of at least 1");
  }

  /// Appends `item`; when full, the oldest item is dropped first.
  void push(T item) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (items_.size() == capacity_) {
        items_.pop_front();
        ++dropped_;
      }
      items_.push_back(std::move(item));
    }
    ready_.notify_all();
  }

  /// The newest item, waiting at most `timeout_s` for one; the older items are dropped (counted).
  std::optional<T> takeNewest(double timeout_s) {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait_for(lock, std::chrono::duration<double>(timeout_s), [this] { return !items_.empty(); });
    if (items_.empty()) return std::nullopt;
    dropped_ += items_.size() - 1;
    T newest = std::move(items_.back());
    items_.clear();
    return newest;
  }

  bool empty() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return items_.empty();
  }
  /// Items that no consumer took: pushed out by newer ones, or passed over by takeNewest.
  std::uint64_t dropped() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return dropped_;
  }
  std::size_t capacity() const { return capacity_; }

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<T> items_;
  std::uint64_t dropped_ = 0;
};

}  // namespace flexnav
