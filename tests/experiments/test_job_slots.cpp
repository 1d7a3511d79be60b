#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include "experiments/job_slots.hpp"

using namespace pendular;

TEST_CASE("job slots: never more bodies at once than slots, and every slot is used", "[slots]") {
  JobSlots slots(2);
  std::atomic<int> running{0}, most{0};
  std::vector<std::thread> workers;
  for (int w = 0; w < 8; ++w)
    workers.emplace_back([&] {
      for (int k = 0; k < 20; ++k) {
        const JobSlots::Hold hold(slots, 1.0);
        const int now = ++running;
        for (int seen = most.load(); now > seen && !most.compare_exchange_weak(seen, now);) {
        }
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        --running;
      }
    });
  for (auto& t : workers) t.join();
  CHECK(most.load() == 2);
  CHECK(slots.waiting() == 0);
  // 160 holds of at least 0.2 ms each.
  CHECK(slots.busy_seconds() >= 160 * 200e-6);
}

TEST_CASE("job slots: a freed slot goes to the waiting body of the highest priority, then the earliest", "[slots]") {
  JobSlots slots(1);
  std::vector<int> served;
  std::mutex served_mutex;
  std::vector<std::thread> waiters;
  {
    const JobSlots::Hold held(slots, 0.0);  // the one slot is taken while the others line up
    const double priorities[] = {1.0, 3.0, 2.0, 3.0};
    for (int w = 0; w < 4; ++w) {
      waiters.emplace_back([&, w] {
        const JobSlots::Hold hold(slots, priorities[w]);
        std::lock_guard lock(served_mutex);
        served.push_back(w);
      });
      while (slots.waiting() < static_cast<std::size_t>(w + 1)) std::this_thread::yield();  // in line, in order
    }
  }
  for (auto& t : waiters) t.join();
  CHECK(served == std::vector<int>{1, 3, 2, 0});  // priority 3 (the earlier first), then 2, then 1
}

TEST_CASE("job slots: a body waiting for another lends its slot for the wait", "[slots]") {
  JobSlots slots(1);
  std::atomic<bool> other_ran{false};
  {
    const JobSlots::Hold held(slots, 1.0);
    std::thread other([&] {
      const JobSlots::Hold hold(slots, 1.0);  // could never start if the waiting body kept the one slot
      other_ran = true;
    });
    {
      const JobSlots::Lend lend(&slots, 1.0);
      while (!other_ran) std::this_thread::yield();
    }
    other.join();
  }
  CHECK(other_ran.load());
  const JobSlots::Lend nothing(nullptr, 0.0);  // without shared slots a lend does nothing
  CHECK(slots.waiting() == 0);
}

TEST_CASE("job slots: the last body takes the idle slots and gives them back once another waits", "[slots]") {
  JobSlots slots(3);
  std::atomic<bool> started{false};
  std::thread later;
  {
    JobSlots::Hold held(slots, 1.0);
    CHECK(JobSlots::current() == &held);
    CHECK(held.share_idle() == 3);  // nobody waits: both free slots
    CHECK(held.share_idle() == 3);  // and it keeps them
    later = std::thread([&] {
      CHECK(JobSlots::current() == nullptr);  // a hold belongs to its own thread
      const JobSlots::Hold hold(slots, 1.0);
      started = true;
    });
    while (slots.waiting() == 0) std::this_thread::yield();
    CHECK_FALSE(started.load());  // every slot is out
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    CHECK(held.share_idle() == 1);  // someone waits: all given back
    while (!started) std::this_thread::yield();
    later.join();
    // Free again; a lend gives borrowed slots back before it lends its own.
    CHECK(held.share_idle() == 3);
    {
      const JobSlots::Lend lend(&slots, 1.0);
      const JobSlots::Hold a(slots, 1.0), b(slots, 1.0), c(slots, 1.0);  // all three free during the lend
      CHECK(JobSlots::current() == &c);
    }
    CHECK(JobSlots::current() == &held);  // holds nest
  }
  CHECK(JobSlots::current() == nullptr);
  CHECK(slots.waiting() == 0);
  // The two borrowed slots were busy for at least the 20 ms the waiter was kept.
  CHECK(slots.busy_seconds() >= 3 * 20e-3);
}
