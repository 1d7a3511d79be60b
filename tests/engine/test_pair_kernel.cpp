#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "engine/bridges.hpp"
#include "engine/capillary_law.hpp"
#include "engine/contact/model.hpp"
#include "engine/pair_kernel.hpp"

using namespace pendular;

// The vectorized kernel gathers each pair's geometry, velocities, law and history and calls the
// contact model (engine/contact/model.hpp); it must give what the scalar evaluate_contact (tested
// against hand values in test_contact_law.cpp) gives, pair by pair, in every regime: apart, touching
// below and above the Coulomb cap, at rest, across a periodic edge, with one law or with a table of
// them, for both tangential laws (the spring law with histories off the tangent plane).
namespace {

struct Scene {
  std::vector<Vec3> position, velocity, spin;
  std::vector<double> radius, damping, effective_mass, tangential_damping;
  TangentialHistory history;
  mutable TangentialHistory history_after;  // what an evaluation writes
  TangentialLaw tangential = TangentialLaw::spring;
  double time_step = 2e-6;
  std::vector<Index> owner, partner, law;
  PairLawColumns laws;
  std::vector<ContactLaw> contact_laws;
  PeriodicFrame frame;
};

Scene random_pairs(std::size_t pairs, std::size_t law_count, bool periodic, std::uint32_t seed,
                   TangentialLaw tangential = TangentialLaw::spring) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), fraction(0.0, 1.0);
  Scene s;
  s.tangential = tangential;
  const double side = 20e-3;
  if (periodic) {
    s.frame.periodic = {true, true};
    s.frame.length = Vec3(side, side, 0);
  }
  for (std::size_t l = 0; l < law_count; ++l) {
    ContactLawParameters p;
    p.normal_stiffness = 1e3 * (1.0 + static_cast<double>(l));
    p.restitution = 0.3 + 0.2 * static_cast<double>(l);
    p.friction = 0.4 + 0.1 * static_cast<double>(l);
    p.tangential = tangential;
    p.tangential_stiffness_ratio = 2.0 / 7.0 + 0.1 * static_cast<double>(l);
    p.tangential_damping_ratio = 1.0 + 3.0 * static_cast<double>(l);
    p.viscous_fraction = 0.2 + 0.1 * static_cast<double>(l);
    s.contact_laws.push_back(ContactLaw::from(p));
    s.laws.stiffness.push_back(s.contact_laws.back().normal_stiffness);
    s.laws.friction.push_back(s.contact_laws.back().friction);
    s.laws.tangential_stiffness.push_back(s.contact_laws.back().tangential_stiffness);
    s.laws.inverse_tangential_stiffness.push_back(1.0 / s.contact_laws.back().tangential_stiffness);
  }
  for (std::size_t p = 0; p < pairs; ++p) {
    const double ri = 0.5e-3 + 0.5e-3 * fraction(rng), rj = 0.5e-3 + 0.5e-3 * fraction(rng);
    // Gaps from 5 % overlap to 10 % of a radius apart; a third of the pairs straddle the periodic edge.
    const double gap = (-0.05 + 0.15 * fraction(rng)) * std::min(ri, rj);
    Vec3 direction(unit(rng), unit(rng), unit(rng));
    direction.normalize();
    Vec3 xi(side * fraction(rng), side * fraction(rng), side * fraction(rng));
    if (periodic && p % 3 == 0) xi.x() = side - 0.2e-3;
    Vec3 xj = xi + (ri + rj + gap) * direction;
    if (periodic) xj.x() -= side * std::floor(xj.x() / side);  // wrapped into the box
    // Slow slips (viscous friction) and fast ones (Coulomb cap); some pairs at rest.
    const double speed = (p % 5 == 0) ? 0.0 : std::pow(10.0, -4.0 + 3.0 * fraction(rng));
    s.owner.push_back(static_cast<Index>(s.position.size()));
    s.position.push_back(xi);
    s.velocity.push_back(speed * Vec3(unit(rng), unit(rng), unit(rng)));
    s.spin.push_back(speed / ri * Vec3(unit(rng), unit(rng), unit(rng)));
    s.radius.push_back(ri);
    s.partner.push_back(static_cast<Index>(s.position.size()));
    s.position.push_back(xj);
    s.velocity.push_back(speed * Vec3(unit(rng), unit(rng), unit(rng)));
    s.spin.push_back(speed / rj * Vec3(unit(rng), unit(rng), unit(rng)));
    s.radius.push_back(rj);
    const Index l = static_cast<Index>(p % law_count);
    s.law.push_back(l);
    const double mi = 2500.0 * 4.0 / 3.0 * M_PI * ri * ri * ri, mj = 2500.0 * 4.0 / 3.0 * M_PI * rj * rj * rj;
    const double m_eff = mi * mj / (mi + mj);
    s.effective_mass.push_back(m_eff);
    s.damping.push_back(s.contact_laws[l].normal_damping(m_eff));
    s.tangential_damping.push_back(s.contact_laws[l].tangential_damping(m_eff, s.damping.back(), s.time_step));
    // Histories of up to 1.5 times the cap's length (some slide at once), in any direction (the kernel
    // must turn them into the tangent plane); a fifth of the pairs have none.
    const ContactLaw& law = s.contact_laws[l];
    const double cap_length = law.friction * law.normal_stiffness * std::max(0.0, -gap) / law.tangential_stiffness;
    const Vec3 h = p % 5 == 1 ? Vec3(Vec3::Zero())
                              : Vec3(1.5 * fraction(rng) * cap_length * Vec3(unit(rng), unit(rng), unit(rng)));
    s.history.x.push_back(h.x()), s.history.y.push_back(h.y()), s.history.z.push_back(h.z());
  }
  return s;
}

PairKernelInput kernel_input(const Scene& s) {
  PairKernelInput in;
  in.position = s.position.data();
  in.velocity = s.velocity.data();
  in.spin = s.spin.data();
  in.radius = s.radius.data();
  in.owner = s.owner.data();
  in.partner = s.partner.data();
  in.damping = s.damping.data();
  in.tangential_damping = s.tangential_damping.data();
  in.tangential = s.tangential;
  in.history_before = &s.history;
  s.history_after.resize(s.owner.size());
  in.history_after = &s.history_after;
  in.advance = s.time_step;
  in.law = s.law.data();
  in.laws = &s.laws;
  in.frame = s.frame;
  in.pairs = s.owner.size();
  return in;
}

void check_against_scalar_law(const Scene& s, bool parallel) {
  PairKernelInput in = kernel_input(s);
  in.overlap_bound = 0.05;
  PairColumns out;
  out.resize(in.pairs);
  TangentialHistory after;
  after.resize(in.pairs);
  in.history_after = &after;
  const double worst = evaluate_pair_contacts(in, out, parallel).worst_excess;
  std::size_t touching = 0, capped = 0;
  double largest_overlap_excess = -1.0;
  for (std::size_t p = 0; p < in.pairs; ++p) {
    const Index i = s.owner[p], j = s.partner[p];
    const Vec3 d = s.frame.wrap(s.position[j] - s.position[i]);
    const Vec3 n = d.normalized();
    const double gap = d.norm() - s.radius[i] - s.radius[j];
    const Vec3 u =
        (s.velocity[j] - s.radius[j] * s.spin[j].cross(n)) - (s.velocity[i] + s.radius[i] * s.spin[i].cross(n));
    const ContactLaw& law = s.contact_laws[s.law[p]];
    const PairForce f =
        evaluate_contact(law, s.effective_mass[p], n, gap, u, 0.0, s.time_step, s.time_step, s.history.at(p));
    INFO("pair " << p << ", gap " << gap);
    INFO("pair " << p << ", gap " << gap);
    // Both are the same arithmetic in another order: agreement to round-off of the largest term, plus
    // k_n times the gap's own round-off (1e-15 m, checked below; the gap is a difference of millimetres).
    const double scale =
        1e-12 * (std::abs(f.normal_force) + f.force_on_first.norm() + 1e-12) + law.normal_stiffness * 1e-15;
    CHECK(std::abs(out.gap[p] - gap) <= 1e-15);
    CHECK((out.force(p) - f.force_on_first).norm() <= scale);
    CHECK((out.torque_axis(p) - f.torque_axis).norm() <= scale);
    CHECK(std::abs(out.normal_force[p] - f.normal_force) <= scale);
    // Sliding, the history is (f_t - gamma_t v_t) / k_t, a difference of forces: round-off of both over
    // k_t, where the dashpot nearly cancels the capped force.
    const double m = s.effective_mass[p];
    const double dashpot = law.tangential_damping(m, law.normal_damping(m), s.time_step) * (u - u.dot(n) * n).norm();
    if (s.tangential == TangentialLaw::spring)
      CHECK((after.at(p) - f.history).norm() <=
            1e-12 *
                (f.history.norm() + 1e-12 + (f.force_on_first.norm() + dashpot) * law.inverse_tangential_stiffness));
    if (gap < 0.0) {
      ++touching;
      const Vec3 t = f.torque_axis.cross(n);  // n x f_t crossed with n again: f_t itself
      capped += std::abs(t.norm() - law.friction * f.elastic_force) <= 1e-9 * f.elastic_force;
    }
    largest_overlap_excess = std::max(largest_overlap_excess, -gap - 0.05 * std::min(s.radius[i], s.radius[j]));
  }
  CHECK(worst == Approx(largest_overlap_excess).margin(1e-15));
  // The scene covers every regime: pairs apart, touching below and at the Coulomb cap.
  CHECK(touching > in.pairs / 5);
  CHECK(touching < in.pairs);
  CHECK(capped > 0);
  CHECK(capped < touching);
}

}  // namespace

TEST_CASE("the vectorized pair kernel gives the scalar contact law pair by pair", "[contact_law][kernel]") {
  for (const auto& entry : tangential_laws) {  // every registered law
    const TangentialLaw law = entry.law;
    INFO("tangential law " << keyword_of(law));
    SECTION(std::string(keyword_of(law)) + ", one law") {
      check_against_scalar_law(random_pairs(1003, 1, false, 5, law), false);
    }
    SECTION(std::string(keyword_of(law)) + ", a table of laws") {
      check_against_scalar_law(random_pairs(1003, 3, false, 6, law), false);
    }
    SECTION(std::string(keyword_of(law)) + ", periodic in x and y") {
      check_against_scalar_law(random_pairs(1003, 1, true, 7, law), false);
    }
    SECTION(std::string(keyword_of(law)) + ", threads share the pairs") {
      check_against_scalar_law(random_pairs(1003, 3, true, 8, law), true);
    }
  }
}

namespace {

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// A neighbor list's shape: rows of pairs by owner, partners above their owner, some grains with no
// row and some never a partner; pair results drawn at random, a third of them zero (apart).
struct Rows {
  std::vector<Index> first, owner, partner, incoming_first, incoming_pair;
  PairColumns pairs;
  std::vector<double> mass, radius;
  std::vector<Vec3> velocity, applied;
};

Rows random_rows(std::size_t grains, std::uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> row_length(0, 6);
  Rows r;
  r.first.push_back(0);
  for (std::size_t i = 0; i < grains; ++i) {
    const int length = i + 1 < grains ? row_length(rng) : 0;
    for (int k = 0; k < length; ++k) {
      std::uniform_int_distribution<std::size_t> above(i + 1, std::min(grains - 1, i + 40));
      r.owner.push_back(static_cast<Index>(i));
      r.partner.push_back(static_cast<Index>(above(rng)));
    }
    r.first.push_back(static_cast<Index>(r.partner.size()));
    r.mass.push_back(1e-5 * (1.5 + unit(rng)));
    r.radius.push_back(1e-3 * (1.5 + unit(rng)));
    r.velocity.push_back(Vec3(unit(rng), unit(rng), unit(rng)));
    r.applied.push_back(i % 7 == 0 ? Vec3(unit(rng), unit(rng), unit(rng)) : Vec3::Zero());
  }
  const std::size_t pairs = r.partner.size();
  r.pairs.resize(pairs);
  for (std::size_t p = 0; p < pairs; ++p) {
    const bool apart = p % 3 == 0;
    for (auto* column :
         {&r.pairs.force_x, &r.pairs.force_y, &r.pairs.force_z, &r.pairs.axis_x, &r.pairs.axis_y, &r.pairs.axis_z})
      (*column)[p] = apart ? 0.0 : 1e-3 * unit(rng);
  }
  // Incoming lists: for each grain, the pairs naming it as partner, in pair order.
  std::vector<std::vector<Index>> incoming(grains);
  for (std::size_t i = 0; i < grains; ++i)
    for (Index p = r.first[i]; p < r.first[i + 1]; ++p) incoming[r.partner[p]].push_back(p);
  r.incoming_first.push_back(0);
  for (const auto& list : incoming) {
    r.incoming_pair.insert(r.incoming_pair.end(), list.begin(), list.end());
    r.incoming_first.push_back(static_cast<Index>(r.incoming_pair.size()));
  }
  return r;
}

GrainSumInput sum_input(const Rows& r, double drag) {
  GrainSumInput in;
  in.first = r.first.data();
  in.owner = r.owner.data();
  in.partner = r.partner.data();
  in.incoming_first = r.incoming_first.data();
  in.incoming_pair = r.incoming_pair.data();
  in.mass = r.mass.data();
  in.radius = r.radius.data();
  in.velocity = r.velocity.data();
  in.applied_force = r.applied.data();
  in.gravity = Vec3(0.0, 0.0, -9.81);
  in.drag = drag;
  in.grains = r.mass.size();
  return in;
}

std::vector<double> flat(const std::vector<Vec3>& v) {
  std::vector<double> out;
  for (const Vec3& x : v) out.insert(out.end(), {x.x(), x.y(), x.z()});
  return out;
}

}  // namespace

// One thread evaluates and sums the pairs block by block (engine/simulation.cpp); the results must
// be bit for bit those of one pass over all pairs, and of the threads' gathered sums, or a run would
// depend on the block size and the thread count.
TEST_CASE("pairs taken in blocks give the bits of one pass", "[kernel][determinism]") {
  SECTION("the kernel over blocks of pairs") {
    const Scene s = random_pairs(1003, 3, true, 9);
    const PairKernelInput in = kernel_input(s);
    PairColumns whole, blocks;
    whole.resize(in.pairs);
    blocks.resize(in.pairs);
    const double worst_whole = evaluate_pair_contacts(in, whole, false).worst_excess;
    const TangentialHistory history_whole = s.history_after;
    double worst_blocks = -1.0;
    for (std::size_t begin = 0, size = 1; begin < in.pairs; begin += size, size = 2 * size + 1)
      worst_blocks = std::max(worst_blocks,
                              evaluate_pair_contacts(in, blocks, begin, std::min(in.pairs, begin + size)).worst_excess);
    CHECK(worst_blocks == worst_whole);
    CHECK(same_bits(whole.force_x, blocks.force_x));
    CHECK(same_bits(whole.force_y, blocks.force_y));
    CHECK(same_bits(whole.force_z, blocks.force_z));
    CHECK(same_bits(whole.axis_x, blocks.axis_x));
    CHECK(same_bits(whole.axis_y, blocks.axis_y));
    CHECK(same_bits(whole.axis_z, blocks.axis_z));
    CHECK(same_bits(whole.normal_force, blocks.normal_force));
    CHECK(same_bits(whole.gap, blocks.gap));
    CHECK(same_bits(history_whole.x, s.history_after.x));
    CHECK(same_bits(history_whole.y, s.history_after.y));
    CHECK(same_bits(history_whole.z, s.history_after.z));
  }
  SECTION("the grains' sums, streamed, whole and threaded") {
    const double drag = GENERATE(0.0, 3.0);
    const Rows r = random_rows(2000, 11);
    GrainSumInput in = sum_input(r, drag);
    FarPairs far;  // what sum_pair_forces builds for itself; GrainSums reads it
    far.build(in);
    in.far = &far;
    const std::size_t n = in.grains, pairs = r.partner.size();
    std::vector<Vec3> force_whole(n), torque_whole(n), force_stream(n), torque_stream(n), force_threads(n),
        torque_threads(n);
    std::vector<double> scratch;
    sum_pair_forces(r.pairs, in, force_whole.data(), torque_whole.data(), scratch, false);
    {
      // The blocks in reverse order, each in random pieces, the far pairs gathered: what a team may do.
      // (sum_pair_forces without threads takes them in order, adding the far pairs as they stream by.)
      const GrainSums sums(r.pairs, in, force_stream.data(), torque_stream.data(), scratch);
      REQUIRE(sums.blocks() == 4);  // 2000 grains: blocks that cut rows, their pairs crossing edges
      std::mt19937_64 rng(3);
      std::uniform_int_distribution<std::size_t> step(0, 300);  // pieces that cut rows, and empty ones
      for (std::size_t b = sums.blocks(); b-- > 0;) {
        sums.start(b);
        for (std::size_t begin = sums.first_pair(b), end = begin; begin < sums.first_pair(b + 1); begin = end) {
          end = std::min(sums.first_pair(b + 1), begin + step(rng));
          sums.add(b, begin, end, 0);
        }
      }
      for (std::size_t b = sums.blocks(); b-- > 0;) sums.finish(b, false);
    }
    sum_pair_forces(r.pairs, in, force_threads.data(), torque_threads.data(), scratch, true);
    CHECK(same_bits(flat(force_whole), flat(force_stream)));
    CHECK(same_bits(flat(torque_whole), flat(torque_stream)));
    CHECK(same_bits(flat(force_whole), flat(force_threads)));
    CHECK(same_bits(flat(torque_whole), flat(torque_threads)));
    // The order the header gives, by hand for the grains just past a block edge (they have far pairs):
    // far from 0 in pair order, near from 0 in pair order, then body + (far + near). The body force is
    // the engine's, summed over pairs that exert nothing (x + 0 = x), so the test adds and never multiplies:
    // GCC may fuse a test's multiply-adds (the engine is built with -ffp-contract=off, the tests are not).
    PairColumns nothing = r.pairs;
    for (auto* column :
         {&nothing.force_x, &nothing.force_y, &nothing.force_z, &nothing.axis_x, &nothing.axis_y, &nothing.axis_z})
      std::fill(column->begin(), column->end(), 0.0);
    std::vector<Vec3> body(n), unused(n);
    sum_pair_forces(nothing, in, body.data(), unused.data(), scratch, false);
    std::size_t with_far = 0;
    for (std::size_t i = grain_block; i < grain_block + 20; ++i) {
      Vec3 far_sum = Vec3::Zero(), near = Vec3::Zero();
      std::vector<Index> far_of_i;
      for (std::size_t p = 0; p < pairs; ++p) {
        if (r.partner[p] == i) (r.owner[p] < grain_block ? far_sum : near) -= r.pairs.force(p);
        if (r.owner[p] == i) near += r.pairs.force(p);
        if (r.partner[p] == i && r.owner[p] < grain_block) far_of_i.push_back(static_cast<Index>(p));
      }
      with_far += far_of_i.size();
      CHECK(std::vector<Index>(far.pair.begin() + far.first[i], far.pair.begin() + far.first[i + 1]) == far_of_i);
      const Vec3 expected = body[i] + (far_sum + near);
      INFO("grain " << i);
      CHECK(same_bits({expected.x(), expected.y(), expected.z()},
                      {force_whole[i].x(), force_whole[i].y(), force_whole[i].z()}));
    }
    CHECK(with_far > 10);                                              // the check above saw far pairs
    CHECK(far.lowest_source == std::vector<std::size_t>{0, 0, 1, 2});  // partners lie within 40 grains
    // And the sums are the sums: body force plus +f as owner, -f as partner; torque r x (axes).
    std::vector<Vec3> force(n), axes(n, Vec3::Zero());
    for (std::size_t i = 0; i < n; ++i) force[i] = r.mass[i] * (in.gravity - drag * r.velocity[i]) + r.applied[i];
    for (std::size_t i = 0; i < n; ++i)
      for (Index p = r.first[i]; p < r.first[i + 1]; ++p) {
        force[i] += r.pairs.force(p), force[r.partner[p]] -= r.pairs.force(p);
        axes[i] += r.pairs.torque_axis(p), axes[r.partner[p]] += r.pairs.torque_axis(p);
      }
    for (std::size_t i = 0; i < n; ++i) {
      INFO("grain " << i);
      CHECK((force_stream[i] - force[i]).norm() <= 1e-15);
      CHECK((torque_stream[i] - r.radius[i] * axes[i]).norm() <= 1e-18);
    }
  }
}

// In wet runs the kernel adds Eq. cohesion-law to every bonded pair within rupture, in contact or
// across a gap: the pair's force must be the dry kernel's plus the bridge's own force() along the
// normal, every other pair's bits the dry kernel's; the bonds beyond rupture are counted; blocks and
// threads give the bits of one pass.
TEST_CASE("the wet kernel adds the bridges' force to bonded pairs within rupture", "[capillary][kernel]") {
  const Scene s = random_pairs(1003, 1, false, 21);
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> fraction(0.0, 1.0);
  const LiquidProperties water;
  const std::size_t pairs = s.owner.size();
  std::vector<double> volume(pairs, 0.0);
  std::vector<CapillaryBridge> law(pairs);
  for (std::size_t p = 0; p < pairs; ++p)
    if (fraction(rng) < 0.7) {
      // From 1e-16 m^3 (rupture at about 5 um, shorter than many of the scene's gaps) to 2e-11.
      volume[p] = std::pow(10.0, -16.0 + 5.3 * fraction(rng));
      law[p] = make_capillary_bridge(s.radius[s.owner[p]], s.radius[s.partner[p]], volume[p], water);
    }
  CapillaryColumns columns;  // as the engine keeps them (engine/bridges.hpp)
  columns.assign(pairs);
  for (std::size_t p = 0; p < pairs; ++p) columns.set(p, law[p]);
  const CapillaryInput bonds{volume.data(), columns.scaled_exp_b.data(), columns.scaled_c.data(), columns.decay.data(),
                             columns.rupture_gap.data()};
  PairKernelInput in = kernel_input(s);
  PairColumns dry, wet, blocks, threads;
  for (PairColumns* out : {&dry, &wet, &blocks, &threads}) out->resize(pairs);
  const PairOutcome dry_outcome = evaluate_pair_contacts(in, dry, false);
  in.bonds = &bonds;
  const PairOutcome wet_outcome = evaluate_pair_contacts(in, wet, false);
  CHECK(wet_outcome.worst_excess == dry_outcome.worst_excess);
  CHECK(dry_outcome.stretched == 0);
  std::size_t expected_beyond = 0, attracted = 0, touching_bonds = 0;
  for (std::size_t p = 0; p < pairs; ++p) {
    const double gap = dry.gap[p];
    CHECK(same_bits({wet.gap[p], wet.axis_x[p], wet.axis_y[p], wet.axis_z[p]},
                    {gap, dry.axis_x[p], dry.axis_y[p], dry.axis_z[p]}));
    if (volume[p] > 0.0 && gap > law[p].rupture_gap) ++expected_beyond;
    const bool holds = volume[p] > 0.0 && gap <= law[p].rupture_gap;
    if (!holds) {
      CHECK(same_bits({wet.force_x[p], wet.force_y[p], wet.force_z[p], wet.normal_force[p]},
                      {dry.force_x[p], dry.force_y[p], dry.force_z[p], dry.normal_force[p]}));
      continue;
    }
    ++attracted;
    touching_bonds += gap < 0.0;
    const Vec3 n = s.frame.wrap(s.position[s.partner[p]] - s.position[s.owner[p]]).normalized();
    const double f = law[p].force(gap);  // negative: attraction
    REQUIRE(f < 0.0);
    // The test's own arithmetic may contract to FMAs and its normal is computed apart: 1e-12 of the
    // largest term is far below any physics.
    const double scale = 1e-12 * (std::abs(f) + std::abs(dry.normal_force[p]) + dry.force(p).norm());
    INFO("pair " << p << ", gap " << gap);
    CHECK(std::abs(wet.normal_force[p] - (dry.normal_force[p] + f)) <= scale);
    CHECK((wet.force(p) - (dry.force(p) - f * n)).norm() <= scale);
  }
  CHECK(wet_outcome.stretched == expected_beyond);
  CHECK(expected_beyond > 10);  // the scene tests both sides of rupture
  CHECK(attracted > 200);
  CHECK(touching_bonds > 20);  // and bonds in contact as well as across gaps
  CHECK(touching_bonds < attracted);
  std::size_t beyond_in_blocks = 0;
  for (std::size_t begin = 0, size = 1; begin < pairs; begin += size, size = 2 * size + 1)
    beyond_in_blocks += evaluate_pair_contacts(in, blocks, begin, std::min(pairs, begin + size)).stretched;
  CHECK(beyond_in_blocks == expected_beyond);
  CHECK(evaluate_pair_contacts(in, threads, true).stretched == expected_beyond);
  for (const PairColumns* other : {&blocks, &threads}) {
    CHECK(same_bits(wet.force_x, other->force_x));
    CHECK(same_bits(wet.force_y, other->force_y));
    CHECK(same_bits(wet.force_z, other->force_z));
    CHECK(same_bits(wet.normal_force, other->normal_force));
  }
}
