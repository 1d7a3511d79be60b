#pragma once
// Which grains each thread takes in a step. Grains go by blocks of `grain_block`, a constant: the unit
// of the pair sums' order (GrainSums, engine/pair_kernel.hpp), so the bits depend on the blocks and on
// nothing else. Each thread takes a run of whole blocks, the same run in every phase of a step (the
// kicks, the pair forces, the walls), so that it reads back what it wrote: on the bench bed a grain
// written on one core and read on the other halved the speed of two threads. The runs follow each
// thread's measured busy time, so a slower core, or a part of the packing with more pairs or more
// wall contacts, takes fewer blocks; the results stay the same bit for bit.
#include <cstddef>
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
  // What `thread` spent working in a parallel region, barriers left out (called by that thread alone).
  void add_busy(int thread, double seconds) { busy_[static_cast<std::size_t>(thread)].seconds += seconds; }
  // Once a step: every `window` steps, moves one block across each boundary whose two sides' busy
  // times differ by more than a block's (moving it narrows the difference).
  void step_done();
  static constexpr std::size_t window = 16;

 private:
  struct alignas(64) Busy {  // one cache line a thread: the threads add to their own at once
    double seconds = 0.0;
  };
  std::vector<std::size_t> first_block_;  // per thread, then the end: threads + 1 entries
  std::vector<Busy> busy_;
  std::size_t grains_ = 0;
  std::size_t steps_ = 0;
};

}  // namespace pendular
