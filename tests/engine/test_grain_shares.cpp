#include <catch2/catch.hpp>

#include "engine/grain_shares.hpp"

using namespace pendular;

namespace {
// The shares of a team cover the blocks in order, each thread a run of whole blocks.
void check_cover(const GrainShares& shares, std::size_t grains, int team) {
  std::size_t next_block = 0, next_grain = 0;
  for (int t = 0; t < team; ++t) {
    const auto [first, last] = shares.blocks_of(t, team);
    const auto [begin, end] = shares.grains_of(t, team);
    CHECK(first == next_block);
    CHECK(begin == next_grain);
    CHECK(begin == std::min(grains, first * grain_block));
    CHECK(end == std::min(grains, last * grain_block));
    next_block = last;
    next_grain = end;
  }
  CHECK(next_block == grain_blocks(grains));
  CHECK(next_grain == grains);
}
}  // namespace

TEST_CASE("threads' shares are runs of whole blocks that cover the grains", "[shares]") {
  GrainShares shares;
  for (const std::size_t grains : {std::size_t{1}, grain_block, 10 * grain_block + 7}) {
    for (const int threads : {1, 2, 3}) {
      shares.reset(grains, threads);
      CAPTURE(grains, threads);
      check_cover(shares, grains, threads);
      check_cover(shares, grains, threads + 1);  // a team of another size splits evenly
    }
  }
}

TEST_CASE("the busier thread gives a block to its neighbor, one a window, down to one", "[shares]") {
  GrainShares shares;
  const std::size_t grains = 20 * grain_block;
  shares.reset(grains, 2);
  REQUIRE(shares.blocks_of(0, 2).second == 10);
  // Thread 0 three times as busy: per window it loses a block while the difference exceeds one block's time.
  for (std::size_t step = 0; step + 1 < GrainShares::window; ++step) {
    shares.add_busy(0, 3.0), shares.add_busy(1, 1.0);
    shares.step_done();
  }
  CHECK(shares.blocks_of(0, 2).second == 10);  // not before the window is full
  shares.add_busy(0, 3.0), shares.add_busy(1, 1.0);
  shares.step_done();
  CHECK(shares.blocks_of(0, 2).second == 9);
  check_cover(shares, grains, 2);
  // Equal times keep the split; the same split comes back after a reset with the same sizes.
  for (std::size_t step = 0; step < GrainShares::window; ++step) {
    shares.add_busy(0, 1.0), shares.add_busy(1, 1.0);
    shares.step_done();
  }
  CHECK(shares.blocks_of(0, 2).second == 9);
  shares.reset(grains, 2);
  CHECK(shares.blocks_of(0, 2).second == 9);
  // A thread always keeps one block, however idle its neighbor.
  for (std::size_t window = 0; window < 40; ++window)
    for (std::size_t step = 0; step < GrainShares::window; ++step) {
      shares.add_busy(0, 1.0), shares.add_busy(1, 0.0);
      shares.step_done();
    }
  CHECK(shares.blocks_of(0, 2) == std::pair<std::size_t, std::size_t>{0, 1});
  check_cover(shares, grains, 2);
  // Within a block's time of each other the split holds (no moving back and forth).
  shares.reset(grains, 3);
  const auto before = shares.blocks_of(1, 3);
  for (std::size_t step = 0; step < GrainShares::window; ++step) {
    shares.add_busy(0, 1.0), shares.add_busy(1, 1.05), shares.add_busy(2, 1.0);
    shares.step_done();
  }
  CHECK(shares.blocks_of(1, 3) == before);
}
