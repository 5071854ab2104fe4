#include "web/helm_order_queue.h"

namespace vw::web {

bool HelmOrderQueue::push(HelmOrder order) {
  std::lock_guard lock(mutex_);
  if (orders_.size() >= capacity_) return false;
  orders_.push_back(std::move(order));
  return true;
}

std::vector<HelmOrder> HelmOrderQueue::take_all() {
  std::lock_guard lock(mutex_);
  std::vector<HelmOrder> out(std::make_move_iterator(orders_.begin()),
                             std::make_move_iterator(orders_.end()));
  orders_.clear();
  return out;
}

}  // namespace vw::web
