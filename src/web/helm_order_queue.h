#pragma once
// Helm orders from the page on their way to the run loop: the web thread pushes, the run loop
// takes them all at its decide_serially stage. Bounded, so that a client flooding the API cannot
// grow the run's memory: a push into a full queue is refused (HTTP 503).
#include <cstddef>
#include <deque>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace vw::web {

struct HelmOrder {
  std::string vessel_id;
  std::vector<std::pair<std::string, std::string>> parameters;  // (vw.* key, value), checked
};

class HelmOrderQueue {
 public:
  explicit HelmOrderQueue(std::size_t capacity) : capacity_(capacity) {}
  bool push(HelmOrder order);
  std::vector<HelmOrder> take_all();

 private:
  std::mutex mutex_;
  std::size_t capacity_;
  std::deque<HelmOrder> orders_;
};

}  // namespace vw::web
