#include "experiments/job_slots.hpp"

#include <algorithm>

namespace pendular {

JobSlots::JobSlots(int count) : count_(std::max(1, count)), free_(count_) {}

double JobSlots::busy_seconds() const {
  std::lock_guard lock(mutex_);
  return busy_seconds_;
}

std::size_t JobSlots::waiting() const {
  std::lock_guard lock(mutex_);
  return waiting_.size();
}

void JobSlots::acquire(double priority, std::optional<std::chrono::steady_clock::time_point> lent_since) {
  std::unique_lock lock(mutex_);
  const std::pair<double, std::uint64_t> me{-priority, next_ticket_++};
  waiting_.insert(me);
  freed_.wait(lock, [&] { return free_ > 0 && *waiting_.begin() == me; });
  waiting_.erase(waiting_.begin());
  --free_;
  if (lent_since)
    busy_seconds_ -= std::chrono::duration<double>(std::chrono::steady_clock::now() - *lent_since).count();
  if (free_ > 0 && !waiting_.empty()) freed_.notify_all();  // the next in line may take another free slot
}

void JobSlots::release(double held_seconds) {
  {
    std::lock_guard lock(mutex_);
    ++free_;
    busy_seconds_ += held_seconds;
  }
  freed_.notify_all();
}

JobSlots::Hold::Hold(JobSlots& slots, double priority) : slots_(slots) {
  slots_.acquire(priority);
  since_ = std::chrono::steady_clock::now();
}

JobSlots::Hold::~Hold() {
  slots_.release(std::chrono::duration<double>(std::chrono::steady_clock::now() - since_).count());
}

JobSlots::Lend::Lend(JobSlots* slots, double priority) : slots_(slots), priority_(priority) {
  if (!slots_) return;
  since_ = std::chrono::steady_clock::now();
  slots_->release(0.0);
}

JobSlots::Lend::~Lend() {
  if (!slots_) return;
  slots_->acquire(priority_, since_);
}

}  // namespace pendular
