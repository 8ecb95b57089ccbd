// A bounded single-producer queue that every consumer reads in full (private to
// message_stream.cpp): the stream's messages are written once and read by each worker thread of a
// MessageFanOut at its own pace. The producer blocks while the slowest consumer is `capacity`
// messages behind, which bounds the decoded images in flight.
#pragma once

#include <algorithm>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <variant>
#include <vector>

#include "rvio/messages.h"

namespace rvio::sim {

using Message = std::variant<ImuSample, Image, RadarScan>;

class BroadcastQueue {
 public:
  BroadcastQueue(size_t capacity, size_t consumers)
      : slots_(capacity), read_(consumers, 0) {}

  void push(Message m) {
    std::unique_lock lock(mutex_);
    while (write_ - slowest() >= slots_.size()) {
      producer_waiting_ = true;
      not_full_.wait(lock);
      producer_waiting_ = false;
    }
    slots_[write_ % slots_.size()] = std::move(m);
    ++write_;
    if (consumers_waiting_ > 0) not_empty_.notify_all();
  }

  /// No more messages: consumers drain what is queued, then next() returns null.
  void close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
    not_empty_.notify_all();
  }

  /// Consumer `c`'s next message (waits for one), null once the queue is closed and drained. The
  /// message stays valid until release(c).
  const Message* next(size_t c) {
    std::unique_lock lock(mutex_);
    while (read_[c] == write_ && !closed_) {
      ++consumers_waiting_;
      not_empty_.wait(lock);
      --consumers_waiting_;
    }
    if (read_[c] == write_) return nullptr;
    // slots in [slowest, write_) are not written by push(), so reading outside the lock is safe
    return &slots_[read_[c] % slots_.size()];
  }

  void release(size_t c) {
    std::lock_guard lock(mutex_);
    ++read_[c];
    if (producer_waiting_) not_full_.notify_one();
  }

 private:
  uint64_t slowest() const { return *std::min_element(read_.begin(), read_.end()); }

  std::vector<Message> slots_;
  std::vector<uint64_t> read_;  // per consumer: messages consumed
  uint64_t write_ = 0;          // messages pushed
  bool closed_ = false, producer_waiting_ = false;
  int consumers_waiting_ = 0;
  std::mutex mutex_;
  std::condition_variable not_full_, not_empty_;
};

}  // namespace rvio::sim
