#include "ais/ais_slot_release.h"

#include <algorithm>
#include <utility>

namespace vw::ais {

SlotReleaseQueue::SlotReleaseQueue(std::size_t capacity)
    : capacity_(std::max<std::size_t>(1, capacity)) {}

SlotReleaseQueue::~SlotReleaseQueue() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  // Never drained (the run stopped before its end): what was still queued is never sent.
  for (const Item& item : queue_)
    item.counters->unsent_after_end.fetch_add(1, std::memory_order_relaxed);
}

bool SlotReleaseQueue::post(Clock::time_point due, io::UdpSender& udp,
                            SlotReleaseCounters& counters, std::string datagram) {
  bool earliest = false;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    // Past the end of the run: after drain nothing is sent any more.
    if (stop_ || draining_) {
      counters.unsent_after_end.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    if (queue_.size() >= capacity_) {
      counters.dropped_queue_full.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    queue_.push_back({due, next_order_++, &udp, &counters, std::move(datagram)});
    std::push_heap(queue_.begin(), queue_.end(), LaterFirst());
    earliest = queue_.front().order == next_order_ - 1;
    counters.queued.fetch_add(1, std::memory_order_relaxed);
    if (!thread_.joinable()) thread_ = std::thread([this] { loop(); });
  }
  if (earliest) wake_.notify_one();  // the thread may be waiting for a later datagram
  return true;
}

void SlotReleaseQueue::drain(Clock::time_point until) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    draining_ = true;
    drain_until_ = until;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void SlotReleaseQueue::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    if (queue_.empty()) {
      if (draining_) return;
      wake_.wait(lock);
      continue;
    }
    const Clock::time_point due = queue_.front().due;
    if (draining_ && due > drain_until_) {
      for (const Item& item : queue_)
        item.counters->unsent_after_end.fetch_add(1, std::memory_order_relaxed);
      queue_.clear();
      return;
    }
    if (Clock::now() < due) {
      wake_.wait_until(lock, due);  // woken earlier by a datagram due sooner, or by drain()
      continue;
    }
    std::pop_heap(queue_.begin(), queue_.end(), LaterFirst());
    Item item = std::move(queue_.back());
    queue_.pop_back();
    lock.unlock();
    send(item);
    lock.lock();
  }
}

void SlotReleaseQueue::send(const Item& item) {
  item.udp->send(
      {reinterpret_cast<const std::uint8_t*>(item.datagram.data()), item.datagram.size()});
  const auto late = Clock::now() - item.due;
  if (late > kLateAfter) item.counters->released_late.fetch_add(1, std::memory_order_relaxed);
  const auto late_us = std::chrono::duration_cast<std::chrono::microseconds>(late).count();
  // One thread writes; a plain maximum is enough.
  if (late_us > item.counters->max_late_us.load(std::memory_order_relaxed))
    item.counters->max_late_us.store(late_us, std::memory_order_relaxed);
}

}  // namespace vw::ais
