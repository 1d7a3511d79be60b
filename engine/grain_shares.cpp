#include "engine/grain_shares.hpp"

#include <algorithm>
#include <thread>

#include "engine/types.hpp"

namespace pendular {

void GrainShares::reset(std::size_t grains, int threads) {
  const auto count = static_cast<std::size_t>(std::max(threads, 1));
  if (grains == grains_ && count == busy_.size()) return;
  grains_ = grains;
  busy_.assign(count, Busy{});
  published_ = std::make_unique<Published[]>(count);
  generation_ = 0;
  first_block_.resize(count + 1);
  for (std::size_t t = 0; t < count; ++t)
    first_block_[t] = static_block(grain_blocks(grains), static_cast<int>(t), static_cast<int>(count)).first;
  first_block_[count] = grain_blocks(grains);
  steps_ = 0;
}

std::pair<std::size_t, std::size_t> GrainShares::blocks_of(int thread, int team) const {
  if (team != threads()) return static_block(grain_blocks(grains_), thread, team);
  const auto t = static_cast<std::size_t>(thread);
  return {first_block_[t], first_block_[t + 1]};
}

std::pair<std::size_t, std::size_t> GrainShares::grains_of(int thread, int team) const {
  const auto [first, last] = blocks_of(thread, team);
  return {std::min(grains_, first * grain_block), std::min(grains_, last * grain_block)};
}

void GrainShares::wait_for(int thread, std::size_t blocks) const {
  const std::uint64_t target = generation_ << 32 | blocks;
  const auto& progress = published_[static_cast<std::size_t>(thread)].progress;
  for (int spins = 0; progress.load(std::memory_order_acquire) < target;)
    if (++spins > 256) std::this_thread::yield();  // a thread may share a core (more threads than cores)
}

void GrainShares::step_done() {
  if (busy_.size() < 2 || ++steps_ % window != 0) return;
  for (std::size_t t = 0; t + 1 < busy_.size(); ++t) {
    const double left = busy_[t].seconds, right = busy_[t + 1].seconds;
    const std::size_t blocks = first_block_[t + 2] - first_block_[t];
    const double per_block = blocks > 0 ? (left + right) / static_cast<double>(blocks) : 0.0;
    std::size_t& boundary = first_block_[t + 1];
    if (left - right > per_block && boundary > first_block_[t] + 1)
      --boundary;  // the left side keeps at least one block
    else if (right - left > per_block && boundary + 1 < first_block_[t + 2])
      ++boundary;
  }
  for (auto& busy : busy_) busy.seconds = 0.0;
}

}  // namespace pendular
