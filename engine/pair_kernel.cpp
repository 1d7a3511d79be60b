#include "engine/pair_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include <omp.h>

#include "engine/contact/model.hpp"

namespace pendular {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "the kernel reads Vec3 arrays as packed triples");

namespace {

// The separation of a pair under the minimum image along x and y (d -= L round(d / L); a direction
// that is not periodic has L = 0) and its gap; shared by both loops so that they agree bit for bit.
// Periodic = false (no direction periodic: walled scenes) leaves the image out; with L = 0 it
// subtracts 0 x round(0) = 0, so both give the same bits.
struct Separation {
  double dx, dy, dz, distance, gap;
};

template <bool Periodic>
inline Separation separation(const double* x, const double* r, Index owner, Index partner, double length_x,
                             double inverse_x, double length_y, double inverse_y) {
  const int i = 3 * static_cast<int>(owner), j = 3 * static_cast<int>(partner);
  Separation s;
  s.dx = x[j] - x[i];
  s.dy = x[j + 1] - x[i + 1];
  s.dz = x[j + 2] - x[i + 2];
  if constexpr (Periodic) {
    s.dx -= length_x * std::nearbyint(s.dx * inverse_x);
    s.dy -= length_y * std::nearbyint(s.dy * inverse_y);
  }
  s.distance = std::sqrt(s.dx * s.dx + s.dy * s.dy + s.dz * s.dz);
  s.gap = s.distance - (r[owner] + r[partner]);
  return s;
}
}  // namespace

void PairColumns::resize(std::size_t pairs) {
  for (auto* column : {&force_x, &force_y, &force_z, &axis_x, &axis_y, &axis_z, &normal_force, &gap})
    column->resize(pairs);
}

namespace {

// The contact model of one listed pair and (Adhesive) its bond's capillary force, written to its
// columns; returns its overlap beyond the bound (negative when within it) and adds 1 to `stretched`
// when its bond is beyond rupture (a double, so that both reductions run in the same lanes).
// UniformLaw: one law for every pair (one material), read once instead of gathered per pair. Inlined
// into the loops below, which the compiler vectorizes over pairs.
template <class Model, bool UniformLaw, bool Periodic>
struct ContactKernel {
  using Tangential = typename Model::tangential_part;
  using Adhesive = typename Model::adhesive_part;
  const double* x;
  const double* v;
  const double* w;
  const double* r;
  const Index* owner;
  const Index* partner;
  const double* damping;
  const double* tangential_damping;
  const Index* law;
  const double* stiffness;
  const double* friction;
  const double* tangential_stiffness;
  const double* inverse_tangential_stiffness;
  MinimumImage image;
  double bound;
  double advance;
  double* fx;
  double* fy;
  double* fz;
  double* ax;
  double* ay;
  double* az;
  double* fn_out;
  double* gap_out;
  HistoryColumns history;  // the spring law's, before and after
  // The bonds' columns (wet), each read whether or not its lane holds a bond: plain vector loads.
  const double* volume;
  const double* scaled_exp_b;
  const double* scaled_c;
  const double* decay;
  const double* rupture_gap;
  double uniform_stiffness, uniform_friction, uniform_k_t, uniform_inverse_k_t;

  ContactKernel(const PairKernelInput& in, PairColumns& out)
      : x(in.position->data()),
        v(in.velocity->data()),
        w(in.spin->data()),
        r(in.radius),
        owner(in.owner),
        partner(in.partner),
        damping(in.damping),
        tangential_damping(in.tangential_damping),
        law(in.law),
        stiffness(in.laws->stiffness.data()),
        friction(in.laws->friction.data()),
        tangential_stiffness(in.laws->tangential_stiffness.data()),
        inverse_tangential_stiffness(in.laws->inverse_tangential_stiffness.data()),
        image(in.frame),
        bound(in.overlap_bound),
        advance(in.advance),
        fx(out.force_x.data()),
        fy(out.force_y.data()),
        fz(out.force_z.data()),
        ax(out.axis_x.data()),
        ay(out.axis_y.data()),
        az(out.axis_z.data()),
        fn_out(out.normal_force.data()),
        gap_out(out.gap.data()),
        history(Tangential::has_history, in.history_before, in.history_after),
        volume(in.bonds ? in.bonds->volume : nullptr),
        scaled_exp_b(in.bonds ? in.bonds->scaled_exp_b : nullptr),
        scaled_c(in.bonds ? in.bonds->scaled_c : nullptr),
        decay(in.bonds ? in.bonds->decay : nullptr),
        rupture_gap(in.bonds ? in.bonds->rupture_gap : nullptr),
        uniform_stiffness(stiffness[0]),
        uniform_friction(friction[0]),
        uniform_k_t(tangential_stiffness[0]),
        uniform_inverse_k_t(inverse_tangential_stiffness[0]) {}

  [[gnu::always_inline]] inline double operator()(std::size_t p, double& stretched) const {
    const Separation s = separation<Periodic>(x, r, owner[p], partner[p], image.length_x, image.inverse_x,
                                              image.length_y, image.inverse_y);
    // Signed 32-bit offsets (below max_listed_grains): GCC then gathers all 20 values of a pair; with
    // 64-bit ones it loaded six of them lane by lane through the stack (with 256-bit vectors: 521
    // against 384 instructions per 8 pairs).
    const int i = 3 * static_cast<int>(owner[p]), j = 3 * static_cast<int>(partner[p]);
    const double ri = r[owner[p]], rj = r[partner[p]];
    const double inverse_distance = 1.0 / s.distance;
    const double nx = s.dx * inverse_distance, ny = s.dy * inverse_distance, nz = s.dz * inverse_distance;
    const double gap = s.gap;
    // Relative velocity at the contact: (v_j - r_j w_j x n) - (v_i + r_i w_i x n).
    const double wnx = rj * (w[j + 1] * nz - w[j + 2] * ny) + ri * (w[i + 1] * nz - w[i + 2] * ny);
    const double wny = rj * (w[j + 2] * nx - w[j] * nz) + ri * (w[i + 2] * nx - w[i] * nz);
    const double wnz = rj * (w[j] * ny - w[j + 1] * nx) + ri * (w[i] * ny - w[i + 1] * nx);
    const Index l = UniformLaw ? 0 : law[p];
    ContactInput in{nx,
                    ny,
                    nz,
                    gap,
                    v[j] - v[i] - wnx,
                    v[j + 1] - v[i + 1] - wny,
                    v[j + 2] - v[i + 2] - wnz,
                    UniformLaw ? uniform_stiffness : stiffness[l],
                    damping[p],
                    UniformLaw ? uniform_friction : friction[l],
                    UniformLaw ? uniform_k_t : tangential_stiffness[l],
                    UniformLaw ? uniform_inverse_k_t : inverse_tangential_stiffness[l],
                    tangential_damping[p],
                    advance,
                    0.0,
                    0.0,
                    0.0};
    if constexpr (Tangential::has_history) in.hx = history.x_in[p], in.hy = history.y_in[p], in.hz = history.z_in[p];
    const ContactResponse c = Model::respond(in);
    double force_x = c.fx, force_y = c.fy, force_z = c.fz, total_normal = c.normal_force;
    if constexpr (Adhesive::acts) {
      // Eq. cohesion-law while the bond holds, in contact or across a gap.
      const bool bonded = volume[p] > 0.0, beyond = gap > rupture_gap[p];
      const double capillary = Adhesive::attraction(scaled_exp_b[p], scaled_c[p], decay[p], gap);
      const bool holds = bonded && !beyond;
      total_normal = holds ? total_normal + capillary : total_normal;
      force_x = holds ? force_x - capillary * nx : force_x;
      force_y = holds ? force_y - capillary * ny : force_y;
      force_z = holds ? force_z - capillary * nz : force_z;
      stretched += bonded && beyond ? 1.0 : 0.0;
    }
    if constexpr (Tangential::has_history) history.x_out[p] = c.hx, history.y_out[p] = c.hy, history.z_out[p] = c.hz;
    fx[p] = force_x;
    fy[p] = force_y;
    fz[p] = force_z;
    ax[p] = ny * c.tz - nz * c.ty;
    ay[p] = nz * c.tx - nx * c.tz;
    az[p] = nx * c.ty - ny * c.tx;
    fn_out[p] = total_normal;
    gap_out[p] = gap;
    // Non-touching pairs have gap >= 0, so their excess is negative: no mask needed.
    return -gap - bound * std::min(ri, rj);
  }
};

template <class Model, bool UniformLaw, bool Periodic>
[[gnu::always_inline]] inline PairOutcome contact_loop(const PairKernelInput& in, PairColumns& out, std::size_t begin,
                                                       std::size_t end) {
  const ContactKernel<Model, UniformLaw, Periodic> kernel(in, out);
  double worst_excess = -1.0, stretched = 0.0;
#pragma omp simd reduction(max : worst_excess) reduction(+ : stretched)
  for (std::size_t p = begin; p < end; ++p) worst_excess = std::max(worst_excess, kernel(p, stretched));
  return {worst_excess, static_cast<std::size_t>(stretched)};
}

// The spring law's loops (dry and wet) compiled at their own preferred vector width
// (PENDULAR_SPRING_VECTOR_WIDTH, engine/CMakeLists.txt): on an AMD EPYC they ran fastest with 512-bit
// vectors while the viscous law's loop, the walls and the integration ran fastest with 256. The width
// changes no bit: without contracted FMAs every width computes the same operations.
#if defined(PENDULAR_SPRING_VECTOR_WIDTH) && !defined(__clang__)
#define PENDULAR_STRINGIZE_(x) #x
#define PENDULAR_STRINGIZE(x) PENDULAR_STRINGIZE_(x)
#define PENDULAR_SPRING_LOOP [[gnu::target("prefer-vector-width=" PENDULAR_STRINGIZE(PENDULAR_SPRING_VECTOR_WIDTH))]]
#else
#define PENDULAR_SPRING_LOOP
#endif
template <class Model, bool UniformLaw, bool Periodic>
PENDULAR_SPRING_LOOP PairOutcome spring_contact_loop(const PairKernelInput& in, PairColumns& out, std::size_t begin,
                                                     std::size_t end) {
  return contact_loop<Model, UniformLaw, Periodic>(in, out, begin, end);
}

template <class Model, bool UniformLaw, bool Periodic>
PairOutcome contacts_in_range(const PairKernelInput& in, PairColumns& out, std::size_t begin, std::size_t end) {
  if constexpr (std::is_same_v<typename Model::tangential_part, CoulombSpring>)
    return spring_contact_loop<Model, UniformLaw, Periodic>(in, out, begin, end);
  else
    return contact_loop<Model, UniformLaw, Periodic>(in, out, begin, end);
}

// Each thread a static block through its own kernel: a kernel shared by the team is read through a
// pointer that the column stores may alias, so GCC reloaded every field at every pair (3.2x the
// one-thread time on the bench bed). The reductions (a maximum, a count) are exact in any order.
template <class Model, bool UniformLaw, bool Periodic>
PairOutcome contacts(const PairKernelInput& in, PairColumns& out, bool parallel) {
  if (!parallel) return contacts_in_range<Model, UniformLaw, Periodic>(in, out, 0, in.pairs);
  double worst_excess = -1.0;
  std::size_t stretched = 0;
#pragma omp parallel reduction(max : worst_excess) reduction(+ : stretched)
  {
    const auto [begin, end] = static_block(in.pairs, omp_get_thread_num(), omp_get_num_threads());
    const PairOutcome outcome = contacts_in_range<Model, UniformLaw, Periodic>(in, out, begin, end);
    worst_excess = std::max(worst_excess, outcome.worst_excess);
    stretched += outcome.stretched;
  }
  return {worst_excess, stretched};
}

// Calls run.template operator()<Model, UniformLaw, Periodic>() with the input's law and flags as
// template arguments: each combination is its own loop, with no test of a flag inside it.
template <typename Run>
PairOutcome with_kernel_flags(const PairKernelInput& in, Run&& run) {
  const bool uniform = in.laws->stiffness.size() == 1;
  const bool periodic = in.frame.periodic[0] || in.frame.periodic[1];
  const bool wet = in.bonds != nullptr;
  return with_tangential_law(in.tangential, [&]<class Tangential>() {
    const auto with_periodic = [&]<class M, bool U>() {
      return periodic ? run.template operator()<M, U, true>() : run.template operator()<M, U, false>();
    };
    const auto with_uniform = [&]<class M>() {
      return uniform ? with_periodic.template operator()<M, true>() : with_periodic.template operator()<M, false>();
    };
    return wet ? with_uniform.template operator()<GranularModel<Tangential, SoulieCapillary>>()
               : with_uniform.template operator()<GranularModel<Tangential, NoAdhesion>>();
  });
}

}  // namespace

PairOutcome evaluate_pair_contacts(const PairKernelInput& in, PairColumns& out, bool parallel) {
  return with_kernel_flags(in, [&]<class M, bool U, bool P>() { return contacts<M, U, P>(in, out, parallel); });
}

PairOutcome evaluate_pair_contacts(const PairKernelInput& in, PairColumns& out, std::size_t begin, std::size_t end) {
  return with_kernel_flags(in,
                           [&]<class M, bool U, bool P>() { return contacts_in_range<M, U, P>(in, out, begin, end); });
}

namespace {

// m (g - drag v) + applied, with v read only when there is a drag (0 v adds nothing to g); its inputs
// in locals, so that a loop calling it keeps them in registers (through GrainSumInput GCC reloaded
// them at every grain: a store through a double* may alias them).
struct BodyForce {
  const double* __restrict m;
  const double* __restrict v;
  const double* __restrict applied;
  double gx, gy, gz, drag;

  explicit BodyForce(const GrainSumInput& in)
      : m(in.mass),
        v(in.velocity->data()),
        applied(in.applied_force->data()),
        gx(in.gravity.x()),
        gy(in.gravity.y()),
        gz(in.gravity.z()),
        drag(in.drag) {}

  [[gnu::always_inline]] inline void operator()(std::size_t i, double* f) const {
    const std::size_t c = 3 * i;
    f[0] = m[i] * (drag != 0.0 ? gx - drag * v[c] : gx) + applied[c];
    f[1] = m[i] * (drag != 0.0 ? gy - drag * v[c + 1] : gy) + applied[c + 1];
    f[2] = m[i] * (drag != 0.0 ? gz - drag * v[c + 2] : gz) + applied[c + 2];
  }
};

}  // namespace

GrainSums::GrainSums(const PairColumns& pairs, const GrainSumInput& in, Vec3* force, Vec3* torque,
                     std::vector<double>& records)
    : pairs_(pairs), in_(in), force_(force->data()), torque_(torque->data()) {
  records.resize(12 * in.grains);
  records_ = records.data();
}

void GrainSums::start(std::size_t block) const {
  std::fill(records_ + 12 * first_grain(block), records_ + 12 * first_grain(block + 1), 0.0);
}

void GrainSums::start_in_run(std::size_t block, std::size_t first, std::size_t last) const {
  const FarPairs& far = *in_.far;
  if (block == first) {
    for (std::size_t later = first; later < last; ++later)
      if (far.lowest_source[later] <= first) start(later);
    return;
  }
  if (far.lowest_source[block] == block) start(block);  // no earlier block adds to it
  for (Index k = far.fed_first[block]; k < far.fed_first[block + 1] && far.fed[k] < last; ++k) start(far.fed[k]);
}

void GrainSums::add(std::size_t block, std::size_t begin, std::size_t end, std::size_t far_limit) const {
  const double* __restrict fx = pairs_.force_x.data();
  const double* __restrict fy = pairs_.force_y.data();
  const double* __restrict fz = pairs_.force_z.data();
  const double* __restrict ax = pairs_.axis_x.data();
  const double* __restrict ay = pairs_.axis_y.data();
  const double* __restrict az = pairs_.axis_z.data();
  const Index* __restrict owner = in_.owner;
  const Index* __restrict partner = in_.partner;
  double* __restrict records = records_;
  const Index block_end = static_cast<Index>(first_grain(block + 1)), stream_end = static_cast<Index>(far_limit);
  // A partner beyond the block is far: its share goes to its far record (below far_limit) or to a sink,
  // by a select, not a branch (the loop stays flat; a loop over each grain's row mispredicted its exit once
  // a grain, 2.8 pairs on the bench bed).
  double sink[6];
  for (std::size_t p = begin; p < end; ++p) {
    const double px = fx[p], py = fy[p], pz = fz[p], qx = ax[p], qy = ay[p], qz = az[p];
    double* mine = records + 12 * std::size_t{owner[p]};
    double* record = records + 12 * std::size_t{partner[p]};
    double* theirs = partner[p] < block_end ? record : partner[p] < stream_end ? record + 6 : sink;
    mine[0] += px, mine[1] += py, mine[2] += pz, mine[3] += qx, mine[4] += qy, mine[5] += qz;
    theirs[0] -= px, theirs[1] -= py, theirs[2] -= pz, theirs[3] += qx, theirs[4] += qy, theirs[5] += qz;
  }
}

void GrainSums::finish(std::size_t block, bool streamed) const {
  const double* __restrict fx = pairs_.force_x.data();
  const double* __restrict fy = pairs_.force_y.data();
  const double* __restrict fz = pairs_.force_z.data();
  const double* __restrict ax = pairs_.axis_x.data();
  const double* __restrict ay = pairs_.axis_y.data();
  const double* __restrict az = pairs_.axis_z.data();
  const Index* __restrict far_first = in_.far->first.data();
  const Index* __restrict far_pair = in_.far->pair.data();
  const double* __restrict r = in_.radius;
  const double* __restrict records = records_;
  double* __restrict force = force_;
  double* __restrict torque = torque_;
  const BodyForce body(in_);
  for (std::size_t i = first_grain(block); i < first_grain(block + 1); ++i) {
    const double* record = records + 12 * i;
    double s[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    if (streamed) {
      for (int k = 0; k < 6; ++k) s[k] = record[6 + k];
    } else {
      for (Index k = far_first[i]; k < far_first[i + 1]; ++k) {
        const Index p = far_pair[k];
        s[0] -= fx[p], s[1] -= fy[p], s[2] -= fz[p], s[3] += ax[p], s[4] += ay[p], s[5] += az[p];
      }
    }
    for (int k = 0; k < 6; ++k) s[k] += record[k];
    double f[3];
    body(i, f);
    const std::size_t c = 3 * i;
    force[c] = f[0] + s[0], force[c + 1] = f[1] + s[1], force[c + 2] = f[2] + s[2];
    torque[c] = r[i] * s[3], torque[c + 1] = r[i] * s[4], torque[c + 2] = r[i] * s[5];
  }
}

void FarPairs::build(const GrainSumInput& in) {
  first.assign(in.grains + 1, 0);
  pair.clear();
  lowest_source.resize(grain_blocks(in.grains));
  for (std::size_t i = 0; i < in.grains; ++i) {
    const std::size_t block = i / grain_block, block_begin = block * grain_block;
    if (i == block_begin) lowest_source[block] = block;
    // The far pairs lead i's incoming list (pair order is owner order) and stop at the block's first owner.
    for (Index k = in.incoming_first[i]; k < in.incoming_first[i + 1] && in.owner[in.incoming_pair[k]] < block_begin;
         ++k) {
      pair.push_back(in.incoming_pair[k]);
      lowest_source[block] = std::min(lowest_source[block], std::size_t{in.owner[in.incoming_pair[k]]} / grain_block);
    }
    first[i + 1] = static_cast<Index>(pair.size());
  }
  const std::size_t blocks = lowest_source.size();
  fed_first.assign(blocks + 1, 0);
  for (std::size_t b = 0; b < blocks; ++b)
    if (lowest_source[b] < b) ++fed_first[lowest_source[b] + 1];
  for (std::size_t b = 0; b < blocks; ++b) fed_first[b + 1] += fed_first[b];
  fed.resize(fed_first[blocks]);
  std::vector<Index> fill(fed_first.begin(), fed_first.end() - 1);
  for (std::size_t b = 0; b < blocks; ++b)  // in block order, so each list is sorted
    if (lowest_source[b] < b) fed[fill[lowest_source[b]]++] = static_cast<Index>(b);
}

void sum_pair_forces(const PairColumns& pairs, const GrainSumInput& input, Vec3* force_out, Vec3* torque_out,
                     std::vector<double>& grain_records, bool parallel) {
  FarPairs far;
  far.build(input);
  GrainSumInput in = input;
  in.far = &far;
  const GrainSums sums(pairs, in, force_out, torque_out, grain_records);
  const std::size_t blocks = sums.blocks();
  if (!parallel) {  // in order, the far pairs added as they stream by
    for (std::size_t b = 0; b < blocks; ++b) {
      sums.start_in_run(b, 0, blocks);
      sums.add(b, sums.first_pair(b), sums.first_pair(b + 1), in.grains);
      sums.finish(b, true);
    }
    return;
  }
  const auto count = static_cast<std::ptrdiff_t>(blocks);
#pragma omp parallel
  {
#pragma omp for schedule(dynamic)
    for (std::ptrdiff_t b = 0; b < count; ++b) {
      sums.start(static_cast<std::size_t>(b));
      sums.add(static_cast<std::size_t>(b), sums.first_pair(static_cast<std::size_t>(b)),
               sums.first_pair(static_cast<std::size_t>(b) + 1), 0);
    }
#pragma omp for schedule(dynamic)
    for (std::ptrdiff_t b = 0; b < count; ++b) sums.finish(static_cast<std::size_t>(b), false);
  }
}

void evaluate_pair_gaps(const PairKernelInput& in, std::vector<double>& gaps) {
  const MinimumImage image(in.frame);
  gaps.resize(in.pairs);
  for (std::size_t p = 0; p < in.pairs; ++p)
    gaps[p] = separation<true>(in.position->data(), in.radius, in.owner[p], in.partner[p], image.length_x,
                               image.inverse_x, image.length_y, image.inverse_y)
                  .gap;
}

}  // namespace pendular
