#pragma once
// Real-time runs: AIS datagrams leave at the wall-clock time of their slot, as a receiver would
// put them out when it has heard the burst, not in one burst when the simulation step that
// judged them is done. One sender thread per AIS system with a time-ordered, bounded queue: the
// step thread only queues (never waits for a slot); a datagram that finds the queue full is
// dropped and counted. Runs that are not paced do not use it (their outputs must not depend on
// the wall clock). docs/ais.md, "Real time".
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "io/udp_sender.h"

namespace vw::ais {

// Per destination, written by the sender thread, read at any time.
struct SlotReleaseCounters {
  std::atomic<std::uint64_t> queued{0};
  std::atomic<std::uint64_t> dropped_queue_full{0};
  std::atomic<std::uint64_t> released_late{0};     // more than kLateAfter after their slot time
  std::atomic<std::uint64_t> unsent_after_end{0};  // due or posted after the end of the run
  std::atomic<std::int64_t> max_late_us{0};
};

class SlotReleaseQueue {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::size_t kDefaultCapacity = 1 << 16;
  static constexpr std::chrono::milliseconds kLateAfter{10};

  explicit SlotReleaseQueue(std::size_t capacity = kDefaultCapacity);
  ~SlotReleaseQueue();  // stops the thread; what is still queued is not sent (counted)
  SlotReleaseQueue(const SlotReleaseQueue&) = delete;
  SlotReleaseQueue& operator=(const SlotReleaseQueue&) = delete;

  // Queues `datagram` for `udp` to leave at `due` (at once when `due` has passed). Never waits
  // for the release; false (counted in `counters`) when the queue is full or the run has ended.
  // `udp` and `counters` must outlive this queue. The thread starts with the first post, so it
  // takes the scheduling policy of the thread that posts (SCHED_FIFO in a real-time run that got
  // it).
  bool post(Clock::time_point due, io::UdpSender& udp, SlotReleaseCounters& counters,
            std::string datagram);
  // Sends what is queued and due by `until`, each at its time, drops the rest (counted in
  // unsent_after_end), then stops the thread. The end of a run: its last step's slots still
  // go out at their times; slots after the end the simulation never reached.
  void drain(Clock::time_point until);
  std::size_t capacity() const { return capacity_; }

 private:
  struct Item {
    Clock::time_point due;
    std::uint64_t order = 0;  // queue order breaks ties: one slot's datagrams keep their order
    io::UdpSender* udp = nullptr;
    SlotReleaseCounters* counters = nullptr;
    std::string datagram;
  };
  struct LaterFirst {
    bool operator()(const Item& a, const Item& b) const {
      return a.due != b.due ? a.due > b.due : a.order > b.order;
    }
  };
  void loop();
  static void send(const Item& item);

  const std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<Item> queue_;  // a heap, the earliest at the front
  std::uint64_t next_order_ = 0;
  bool stop_ = false;
  bool draining_ = false;
  Clock::time_point drain_until_{};
  std::thread thread_;
};

}  // namespace vw::ais
