#pragma once
// The cores of one run, shared by every manifest it has in flight: `reproduce` runs its manifests
// side by side, and a body of any work pool (a sample, a case) runs only while it holds a slot. A
// free slot goes to the waiting body of the highest priority (the manifest with the most work:
// longest first), then the earliest, so no core idles while any manifest has work ready. The slots
// also measure how busy they were.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <set>
#include <utility>

namespace pendular {

class JobSlots {
 public:
  explicit JobSlots(int count);
  int count() const { return count_; }
  // Slot-seconds held so far (the sum over slots of the time each was held).
  double busy_seconds() const;
  std::size_t waiting() const;  // bodies waiting for a slot now

  // One slot, held for the holder's lifetime; the calling thread's current() while it lives.
  class Hold {
   public:
    Hold(JobSlots& slots, double priority);
    ~Hold();
    Hold(const Hold&) = delete;
    Hold& operator=(const Hold&) = delete;
    // Takes the slots that are free while no body waits for one, and gives them all back once one
    // does (or a Lend begins); returns the slots held now, its own included. The body calls it between
    // steps and runs that many threads' worth: the last case of a queue gets the idle cores.
    int share_idle();
    void give_back_borrowed();

   private:
    JobSlots& slots_;
    std::chrono::steady_clock::time_point since_;
    int borrowed_ = 0;
    std::chrono::steady_clock::time_point borrowed_since_;
    Hold* previous_ = nullptr;  // the thread's hold before this one (holds nest)
  };
  static Hold* current();  // the calling thread's hold, or none

  // A body that must wait for another (a sample another manifest is preparing) gives its slot back
  // for the wait and takes one again after, so the wait keeps no core idle. Not counted as busy.
  class Lend {
   public:
    Lend(JobSlots* slots, double priority);  // none: nothing to lend
    ~Lend();
    Lend(const Lend&) = delete;
    Lend& operator=(const Lend&) = delete;

   private:
    JobSlots* slots_;
    double priority_;
    std::chrono::steady_clock::time_point since_;
  };

 private:
  // `lent_since`: when a Lend gave its slot back; the time until the slot is taken again was not busy
  // and comes off the busy sum (the Lend's Hold counts the whole body).
  void acquire(double priority, std::optional<std::chrono::steady_clock::time_point> lent_since = std::nullopt);
  void release(double held_seconds);

  const int count_;
  mutable std::mutex mutex_;
  std::condition_variable freed_;
  int free_;
  std::uint64_t next_ticket_ = 0;
  std::set<std::pair<double, std::uint64_t>> waiting_;  // (-priority, ticket): the first is served first
  double busy_seconds_ = 0;
};

}  // namespace pendular
