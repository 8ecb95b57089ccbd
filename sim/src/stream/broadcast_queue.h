// A bounded single-producer queue that every consumer reads in full (private to
// message_stream.cpp): the stream's messages are written once and read by each worker thread of a
// MessageFanOut at its own pace. The producer blocks while the slowest consumer is `capacity`
// messages behind, which bounds the decoded images in flight.
//
// Wake-ups are batched, since on two cores every one is a context switch (one per message for
// whichever consumer was caught up; docs/performance.md, "Replay"): a
// consumer that ran dry sleeps until `kWakeBatch` messages are queued for it (or the queue is
// closed), and a producer blocked on a full queue sleeps until the slowest consumer is
// only three quarters of the capacity behind. What each consumer reads, and in which order, is
// the same as without batching.
#pragma once

#include <algorithm>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <variant>
#include <vector>

#include "rvio/core/messages.h"

namespace rvio::sim {

using Message = std::variant<ImuSample, Image, RadarScan>;

class BroadcastQueue {
 public:
  BroadcastQueue(size_t capacity, size_t consumers)
      : slots_(capacity),
        read_(consumers, 0),
        wake_at_(consumers, kNotWaiting),
        wake_batch_(std::max<size_t>(1, std::min(kWakeBatch, capacity / 4))),
        resume_lag_(capacity - std::max<size_t>(1, capacity / 4)) {}

  void push(Message m) {
    std::unique_lock lock(mutex_);
    if (full()) {
      producer_waiting_ = true;
      not_full_.wait(lock, [&] { return write_ - slowest() <= resume_lag_; });
      producer_waiting_ = false;
    }
    slots_[write_ % slots_.size()] = std::move(m);
    ++write_;
    // A sleeping consumer wakes for a batch. It never holds the producer up: it lags less than
    // a batch, so while the queue is full the slowest consumer is awake.
    if (consumers_waiting_ > 0 && write_ >= earliestWake()) not_empty_.notify_all();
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
    if (read_[c] == write_ && !closed_) {
      wake_at_[c] = write_ + wake_batch_;
      ++consumers_waiting_;
      not_empty_.wait(lock, [&] { return write_ >= wake_at_[c] || closed_; });
      --consumers_waiting_;
      wake_at_[c] = kNotWaiting;
    }
    if (read_[c] == write_) return nullptr;
    // slots in [slowest, write_) are not written by push(), so reading outside the lock is safe
    return &slots_[read_[c] % slots_.size()];
  }

  void release(size_t c) {
    std::lock_guard lock(mutex_);
    ++read_[c];
    if (producer_waiting_ && write_ - slowest() <= resume_lag_) not_full_.notify_one();
  }

 private:
  static constexpr size_t kWakeBatch = 32;
  static constexpr uint64_t kNotWaiting = UINT64_MAX;

  uint64_t slowest() const { return *std::min_element(read_.begin(), read_.end()); }
  bool full() const { return write_ - slowest() >= slots_.size(); }
  uint64_t earliestWake() const { return *std::min_element(wake_at_.begin(), wake_at_.end()); }

  std::vector<Message> slots_;
  std::vector<uint64_t> read_;     // per consumer: messages consumed
  std::vector<uint64_t> wake_at_;  // per sleeping consumer: the write count it waits for
  const size_t wake_batch_;        // messages queued before a sleeping consumer is woken
  const size_t resume_lag_;        // a blocked producer resumes when the slowest lags this much
  uint64_t write_ = 0;             // messages pushed
  bool closed_ = false, producer_waiting_ = false;
  int consumers_waiting_ = 0;
  std::mutex mutex_;
  std::condition_variable not_full_, not_empty_;
};

}  // namespace rvio::sim
