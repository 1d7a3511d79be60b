#pragma once
// Which grains each thread takes in a step. Grains go by blocks of `grain_block`, a constant: the unit
// of the pair sums' order (GrainSums, engine/pair_kernel.hpp), so the bits depend on the blocks and on
// nothing else. Each thread takes a run of whole blocks, the same run in every phase of a step (the
// kicks, the pair forces, the walls), so that it reads back what it wrote: on the bench bed a grain
// written on one core and read on the other halved the speed of two threads. The runs follow each
// thread's measured busy time, so a slower core, or a part of the packing with more pairs or more
// wall contacts, takes fewer blocks; the results stay the same bit for bit.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace pendular {

inline constexpr std::size_t grain_block = 512;

inline std::size_t grain_blocks(std::size_t grains) { return (grains + grain_block - 1) / grain_block; }

class GrainShares {
 public:
  // An equal split of `grains` over `threads`; keeps the current split when neither changed.
  void reset(std::size_t grains, int threads);
  int threads() const { return static_cast<int>(busy_.size()); }
  // Thread `thread`'s blocks and grains [begin, end) in a team of `team` threads (a team of another
  // size than threads(), as a nested or limited region may get, splits the blocks evenly).
  std::pair<std::size_t, std::size_t> blocks_of(int thread, int team) const;
  std::pair<std::size_t, std::size_t> grains_of(int thread, int team) const;
  // What `thread` spent in a parallel region before its closing barrier (called by that thread alone).
  void add_busy(int thread, double seconds) { busy_[static_cast<std::size_t>(thread)].seconds += seconds; }
  // Waits for other threads' progress in place of a barrier. A thread's pairs reach grains of its own
  // share or of higher ones, so a thread's sums wait only for the lower threads' blocks that own their
  // far pairs, and its kick only for the lower threads' whole pass (no one reads its grains after).
  // open() once before the region; publish(thread, n): `thread` has evaluated n of its blocks (it
  // takes them from the top, where the next thread's far pairs lie); wait_for(thread, n) returns
  // once it has.
  void open() { ++generation_; }
  void publish(int thread, std::size_t blocks) {
    published_[static_cast<std::size_t>(thread)].progress.store(generation_ << 32 | blocks, std::memory_order_release);
  }
  void wait_for(int thread, std::size_t blocks) const;
  // Once a step: every `window` steps, moves one block across each boundary whose two sides' busy
  // times differ by more than a block's (moving it narrows the difference).
  void step_done();
  static constexpr std::size_t window = 16;

 private:
  struct alignas(64) Busy {  // one cache line a thread: the threads add to their own at once
    double seconds = 0.0;
  };
  struct alignas(64) Published {  // the generation in the high 32 bits, the blocks done in the low ones
    std::atomic<std::uint64_t> progress{0};
  };
  std::vector<std::size_t> first_block_;  // per thread, then the end: threads + 1 entries
  std::vector<Busy> busy_;
  std::unique_ptr<Published[]> published_;  // per thread (atomics do not move, so not a vector)
  std::uint64_t generation_ = 0;
  std::size_t grains_ = 0;
  std::size_t steps_ = 0;
};

}  // namespace pendular
