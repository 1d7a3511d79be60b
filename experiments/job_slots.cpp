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

namespace {
thread_local JobSlots::Hold* current_hold = nullptr;
}

JobSlots::Hold* JobSlots::current() { return current_hold; }

JobSlots::Hold::Hold(JobSlots& slots, double priority) : slots_(slots) {
  slots_.acquire(priority);
  since_ = std::chrono::steady_clock::now();
  previous_ = current_hold;
  current_hold = this;
}

JobSlots::Hold::~Hold() {
  current_hold = previous_;
  give_back_borrowed();
  slots_.release(std::chrono::duration<double>(std::chrono::steady_clock::now() - since_).count());
}

int JobSlots::Hold::share_idle() {
  bool freed = false;
  {
    std::lock_guard lock(slots_.mutex_);
    const auto now = std::chrono::steady_clock::now();
    slots_.busy_seconds_ += borrowed_ * std::chrono::duration<double>(now - borrowed_since_).count();
    borrowed_since_ = now;
    if (!slots_.waiting_.empty() && borrowed_ > 0) {
      slots_.free_ += borrowed_, borrowed_ = 0, freed = true;
    } else if (slots_.waiting_.empty() && slots_.free_ > 0) {
      borrowed_ += slots_.free_, slots_.free_ = 0;
    }
  }
  if (freed) slots_.freed_.notify_all();
  return 1 + borrowed_;
}

void JobSlots::Hold::give_back_borrowed() {
  if (borrowed_ == 0) return;
  {
    std::lock_guard lock(slots_.mutex_);
    slots_.busy_seconds_ +=
        borrowed_ * std::chrono::duration<double>(std::chrono::steady_clock::now() - borrowed_since_).count();
    slots_.free_ += borrowed_;
    borrowed_ = 0;
  }
  slots_.freed_.notify_all();
}

JobSlots::Lend::Lend(JobSlots* slots, double priority) : slots_(slots), priority_(priority) {
  if (!slots_) return;
  if (Hold* hold = JobSlots::current()) hold->give_back_borrowed();  // a waiting body keeps no core
  since_ = std::chrono::steady_clock::now();
  slots_->release(0.0);
}

JobSlots::Lend::~Lend() {
  if (!slots_) return;
  slots_->acquire(priority_, since_);
}

}  // namespace pendular
