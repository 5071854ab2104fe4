// The real-time release queue of AIS datagrams (ais_slot_release.h), through a real UDP socket
// on 127.0.0.1: datagrams leave in the order of their times, never before them; a full queue
// refuses (counted); drain() sends what is due by the end on time, drops (counts) the rest.
#include "ais/ais_slot_release.h"

#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

#include "../loopback_socket.h"

using namespace vw::ais;
using Clock = SlotReleaseQueue::Clock;
using std::chrono::milliseconds;

namespace {

struct Receiver {
  int fd = -1;
  std::uint16_t port = 0;
  Receiver() { fd = vw::test::bound_loopback_socket(SOCK_DGRAM, port); }
  ~Receiver() { ::close(fd); }
  // The next datagram and when it was read; "" after `timeout` without one.
  std::pair<std::string, Clock::time_point> next(milliseconds timeout = milliseconds(2000)) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return {"", Clock::now()};
    char buf[2048];
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    return {std::string(buf, n > 0 ? static_cast<std::size_t>(n) : 0), Clock::now()};
  }
};

vw::io::UdpSender sender_to(std::uint16_t port) {
  vw::io::UdpSenderOptions o;
  o.port = port;
  return vw::io::UdpSender(o);
}

}  // namespace

TEST(AisSlotRelease, DatagramsLeaveInTimeOrderAndNeverBeforeTheirTime) {
  Receiver rx;
  auto udp = sender_to(rx.port);
  SlotReleaseCounters counters;
  SlotReleaseQueue queue;
  const Clock::time_point t0 = Clock::now();
  // Posted out of order, two for the same time (they keep their posting order).
  const std::vector<std::pair<int, std::string>> posts = {
      {120, "c"}, {40, "a"}, {80, "b1"}, {80, "b2"}, {0, "now"}};
  for (const auto& [ms, text] : posts)
    ASSERT_TRUE(queue.post(t0 + milliseconds(ms), udp, counters, text));
  const std::vector<std::pair<int, std::string>> expected = {
      {0, "now"}, {40, "a"}, {80, "b1"}, {80, "b2"}, {120, "c"}};
  for (const auto& [ms, text] : expected) {
    const auto [got, at] = rx.next();
    EXPECT_EQ(got, text);
    EXPECT_GE(at, t0 + milliseconds(ms)) << text << " arrived before its time";
  }
  queue.drain(Clock::now());  // the sender thread has finished counting
  EXPECT_EQ(counters.queued.load(), 5u);
  EXPECT_EQ(counters.dropped_queue_full.load(), 0u);
  EXPECT_EQ(udp.counters().sent_datagrams, 5u);
}

TEST(AisSlotRelease, AFullQueueRefusesAndCounts) {
  Receiver rx;
  auto udp = sender_to(rx.port);
  SlotReleaseCounters counters;
  SlotReleaseQueue queue(2);
  const Clock::time_point later = Clock::now() + std::chrono::hours(1);
  EXPECT_TRUE(queue.post(later, udp, counters, "1"));
  EXPECT_TRUE(queue.post(later, udp, counters, "2"));
  EXPECT_FALSE(queue.post(later, udp, counters, "3"));
  EXPECT_EQ(counters.dropped_queue_full.load(), 1u);
  EXPECT_EQ(counters.queued.load(), 2u);
}

TEST(AisSlotRelease, DrainSendsTheLastStepOnTimeAndNothingAfterTheEnd) {
  Receiver rx;
  auto udp = sender_to(rx.port);
  SlotReleaseCounters counters;
  SlotReleaseQueue queue;
  const Clock::time_point t0 = Clock::now();
  ASSERT_TRUE(queue.post(t0 + std::chrono::hours(1), udp, counters, "after the end"));
  ASSERT_TRUE(queue.post(t0 + milliseconds(60), udp, counters, "last step"));
  queue.drain(t0 + milliseconds(100));
  // drain() returned without waiting for the far one: the one within the run went at its time.
  EXPECT_LT(Clock::now(), t0 + std::chrono::minutes(1));
  const auto [first, first_at] = rx.next();
  EXPECT_EQ(first, "last step");
  EXPECT_GE(first_at, t0 + milliseconds(60));
  EXPECT_EQ(counters.unsent_after_end.load(), 1u);
  EXPECT_FALSE(queue.post(Clock::now(), udp, counters, "too late"));
  EXPECT_EQ(rx.next(milliseconds(100)).first, "");
  EXPECT_EQ(udp.counters().sent_datagrams, 1u);
  // A post after the end is not a full queue: it is one more datagram the run never sent.
  EXPECT_EQ(counters.unsent_after_end.load(), 2u);
  EXPECT_EQ(counters.dropped_queue_full.load(), 0u);
}

TEST(AisSlotRelease, AQueueStoppedBeforeTheEndCountsWhatItDiscards) {
  Receiver rx;
  auto udp = sender_to(rx.port);
  SlotReleaseCounters counters;
  {
    SlotReleaseQueue queue;
    const Clock::time_point later = Clock::now() + std::chrono::hours(1);
    ASSERT_TRUE(queue.post(later, udp, counters, "1"));
    ASSERT_TRUE(queue.post(later, udp, counters, "2"));
  }  // destroyed without drain(), as when a run is stopped by an error
  EXPECT_EQ(counters.queued.load(), 2u);
  EXPECT_EQ(counters.unsent_after_end.load(), 2u);
  EXPECT_EQ(udp.counters().sent_datagrams, 0u);
}
