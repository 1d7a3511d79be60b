#include "experiments/run_context.hpp"

#include <fmt/core.h>
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <sstream>
#include <thread>
#include <vector>

#include "experiments/job_slots.hpp"

#ifndef PENDULAR_GIT_REVISION
#define PENDULAR_GIT_REVISION "unknown"
#endif
#ifndef PENDULAR_BUILD_FLAGS
#define PENDULAR_BUILD_FLAGS "unknown"
#endif

namespace pendular::run {

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char c : text) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

std::string sample_identity(const Manifest& m, double water_content) {
  const PreparationSpec& p = m.preparation;
  std::ostringstream id;
  id.precision(17);
  // v2: the contact law's every parameter (its description, engine/contact/parameters.hpp) and the free lid.
  id << "v2|" << m.material.text << "|" << m.profile << "|" << p.seed << "|" << p.geometry.diameter << "|"
     << p.geometry.lower_height << "|" << p.geometry.upper_sample_height << "|" << p.geometry.upper_ring_height << "|"
     << water_content << "|" << p.consolidation_stress << "|" << p.target_solid_fraction << "|" << p.time_step << "|"
     << p.grains << "|" << p.max_consolidation_time << "|" << p.lid_mass << "|" << p.material.wall_friction << "|"
     << p.skin_fraction;
  for_each_contact_value(p.material.grain_law,
                         [&](std::string_view key, double value) { id << "|" << key << "=" << value; });
  // The placement's keys only where they differ from their defaults: samples made before them keep their identity.
  if (p.placement != PreparationSpec{}.placement)
    id << "|placement=" << (p.placement == PlacementMethod::random ? "random" : "lattice");
  if (p.placement_solid_fraction != PreparationSpec{}.placement_solid_fraction)
    id << "|placement_solid_fraction=" << p.placement_solid_fraction;
  return id.str();
}

std::string pendular_revision() { return PENDULAR_GIT_REVISION; }

void write_sample_provenance(const store::Group& root, const Manifest& m, int threads) {
  root.attribute("pendular_git_revision", std::string(PENDULAR_GIT_REVISION));
  root.attribute("compiler", std::string(__VERSION__));
  root.attribute("build_flags", std::string(PENDULAR_BUILD_FLAGS));
  root.attribute("threads", static_cast<std::int64_t>(threads));
  root.attribute("seed", static_cast<std::int64_t>(m.preparation.seed));
  root.attribute("profile", m.profile);
  root.attribute("material_card", m.material.text);
  root.attribute("preparation_time_step_s", m.preparation.time_step);  // its steps, for `pendular plan`'s rates
  // The contact law as run, from its one description (engine/contact/parameters.hpp).
  const ContactLawParameters& law = m.preparation.material.grain_law;
  root.attribute("tangential_law", std::string(keyword_of(law.tangential)));
  for (const auto& field : contact_parameter_fields)
    root.attribute("contact_" + std::string(field.key), law.*field.member);
}

void write_provenance(const store::Group& root, const Manifest& m, int threads) {
  write_sample_provenance(root, m, threads);
  root.attribute("experiment", m.experiment);
  root.attribute("manifest_file", m.file);
  root.attribute("manifest_resolved", m.resolved_yaml);
  root.attribute("material_card_file", m.material.file);
}

void Board::line(const std::string& text) {
  std::lock_guard lock(mutex_);
  fmt::print(stderr, "{}{}\n", prefix_, text);
}

WorkPool::WorkPool(const RunOptions& options)
    : jobs_(std::max(1, options.jobs)),
      threads_per_job_(std::max(1, omp_get_max_threads() / std::max(1, options.jobs))),
      rank_(options.rank),
      ranks_(std::max(1, options.ranks)),
      owners_(options.owners),
      slots_(options.slots),
      priority_(options.priority) {}

bool WorkPool::owns(const std::filesystem::path& file, std::size_t index) const {
  if (owners_)
    if (const auto found = owners_->find(job_key(file)); found != owners_->end()) return found->second == rank_;
  return mine(index);
}

void WorkPool::for_each(std::size_t count, const std::function<void(std::size_t)>& body) const {
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> workers;
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(jobs_));
  for (int w = 0; w < jobs_; ++w)
    workers.emplace_back([&, w] {
      omp_set_num_threads(threads_per_job_);
      try {
        for (;;) {
          if (next.load() >= count) break;     // no slot taken for no work
          std::optional<JobSlots::Hold> hold;  // one of the run's cores, while the body runs
          if (slots_) hold.emplace(*slots_, priority_);
          const std::size_t k = next++;
          if (k >= count) break;
          body(k);
          omp_set_num_threads(threads_per_job_);  // a body that shared idle cores gave them back with its hold
        }
      } catch (...) {
        errors[static_cast<std::size_t>(w)] = std::current_exception();  // rethrown once all have stopped
        next = count;
      }
    });
  for (auto& t : workers) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

void WorkPool::share_idle_cores() const {
  JobSlots::Hold* hold = JobSlots::current();
  if (!hold) return;
  thread_local auto last = std::chrono::steady_clock::time_point{};
  const auto now = std::chrono::steady_clock::now();
  if (now - last < std::chrono::milliseconds(200)) return;
  last = now;
  const int threads = threads_per_job_ * hold->share_idle();
  if (threads != omp_get_max_threads()) omp_set_num_threads(threads);
}

RunContext::RunContext(const Manifest& m, const RunOptions& o) : manifest(m), options(o), pool(o) {}

RunSummary RunContext::summary() {
  std::lock_guard lock(mutex_);
  RunSummary s = tally_.summary;
  s.wall_seconds = seconds_since(start);
  return s;
}

std::optional<RunSummary> RunContext::ended_before_the_cases() {
  if (stop_requested()) {
    tally([](Tally& t) { t.summary.interrupted = std::max<std::size_t>(t.summary.interrupted, 1); });
    return summary();
  }
  if (options.prepare_only) return summary();
  return std::nullopt;
}

std::optional<store::File> RunContext::whole(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) return std::nullopt;
  try {
    return store::File::open(file);
  } catch (const store::Hdf5Error& e) {
    set_aside(file, e.what());
    return std::nullopt;
  }
}

void RunContext::set_aside(const std::filesystem::path& file, const std::string& why) {
  const std::filesystem::path aside = file.string() + ".rejected";
  std::error_code ec;
  std::filesystem::rename(file, aside, ec);
  if (ec) throw store::Hdf5Error(why + "; it cannot be set aside: " + ec.message());
  board.line(fmt::format("{}; set aside as {}, its work is done again", why, aside.string()));
}

}  // namespace pendular::run
