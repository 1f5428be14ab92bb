#include "dem/system.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <sstream>

#include "core/errors.hpp"
#include "dem/engine/contact_pass.hpp"
#include "dem/engine/kick_drift.hpp"
#include "dem/engine/simd.hpp"

namespace sedrans::dem {
using detail::Moved;
using detail::merge_spills;
using detail::RowSplit;
using detail::Sink;
using detail::UnitQueue;
using detail::body_and_floor;
using detail::kick_drift_one;
using detail::kick_grain;
using detail::min_image;
#if defined(__x86_64__)
using detail::KickDrift4;
using detail::KickDrift8;
#endif

void System::set_work_units(int units) {
  if (units < 0 || units > max_work_units) {
    std::ostringstream s;
    s << "DEM work units = " << units << " (allowed 0 to " << max_work_units << "; 0: the default for the grain count)";
    throw InputError(s.str());
  }
  work_units_ = units;
}

int System::work_units_for(std::size_t n) {
  // Units of 1250 to 2500 rows: 12 per 15000 grains, a multiple of 12 from
  // there (whole units for 2, 3, 4 or 6 threads; at most 60), an even count
  // (at least 2) below. More units balance the threads better but cost more
  // spills (sedrans_bench --threads 2 --units S times a count).
  if (n < 15000) return static_cast<int>(std::max<std::size_t>(2, 2 * (n / 2500)));
  return static_cast<int>(std::min<std::size_t>(60, 12 * (n / 15000)));
}

namespace {

template <bool Is3D>
void contact_rows(const Particles& p, const Domain& dom, const ContactModel& m, NeighborList& nl, double h,
                  std::size_t i0, std::size_t i1, const Sink& sink, const EngineForms& f) {
  if constexpr (Is3D) detail::contact_rows_3d(p, dom, m, nl, h, i0, i1, sink, f);
  else detail::contact_rows_2d(p, dom, m, nl, h, i0, i1, sink, f);
}

// contact_rows on the rows [a, b) of work unit u: the rows that reach past
// the unit's range into its spill entries (sink), the others without the
// spill test (q: the unit's first spill run that may still lie at or past a).
template <bool Is3D>
void unit_rows(const Particles& p, const Domain& dom, const ContactModel& m, NeighborList& nl, double h,
               std::size_t a, std::size_t b, const Sink& sink, const detail::RowSplit& split, int u,
               std::size_t& q, const EngineForms& f) {
  const Sink clean{sink.main, sink.hi};
  const auto& runs = split.spill_rows;
  const std::size_t qe = split.srow_start[u + 1];
  for (std::size_t i = a; i < b;) {
    while (q < qe && runs[q][1] <= i) ++q;
    if (q == qe || runs[q][0] >= b) {
      contact_rows<Is3D>(p, dom, m, nl, h, i, b, clean, f);
      return;
    }
    const std::size_t s0 = std::max<std::size_t>(i, runs[q][0]), s1 = std::min<std::size_t>(b, runs[q][1]);
    if (i < s0) contact_rows<Is3D>(p, dom, m, nl, h, i, s0, clean, f);
    contact_rows<Is3D>(p, dom, m, nl, h, s0, s1, sink, f);
    i = s1;
  }
}

template <bool Is3D>
void compute_impl(Particles& p, const Domain& dom, const ContactModel& m, NeighborList& nl,
                  std::vector<double>& fh, std::vector<Load>& buf, double h, int threads, int units,
                  bool body_done, detail::RowSplit& split, const EngineForms& f) {
  const std::size_t n = p.size();
  if (units == 0) {  // (one thread: no units, no spills)
    if (!body_done)
      for (std::size_t i = 0; i < n; ++i) body_and_floor<Is3D>(p, dom, m, fh.data(), h, i);
    contact_rows<Is3D>(p, dom, m, nl, h, 0, n, Sink{p.load.data(), n}, f);
    return;
  }
  split.update(nl, n, units);
  buf.assign(split.off[units], Load{0, 0, 0, 0, 0, 0, 0, 0});
#pragma omp parallel num_threads(threads)
  {
    if (!body_done) {
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) body_and_floor<Is3D>(p, dom, m, fh.data(), h, i);
    }
#pragma omp for schedule(dynamic, 1)
    for (int u = 0; u < units; ++u) {
      std::size_t q = split.srow_start[u];
      unit_rows<Is3D>(p, dom, m, nl, h, split.lo[u], split.hi[u], split.sink(p.load.data(), buf.data(), u), split,
                      u, q, f);
    }
    merge_spills(p, split, buf);
  }
}

inline double wrap(double v, double L) {
  if (v >= L) v -= L; else if (v < 0.0) v += L;
  if (v >= L || v < 0.0) v -= L * std::floor(v / L);  // far outside: rare
  return v;
}

}  // namespace


System::System(Domain domain, ContactModel contact, double dt, double skin)
    : dom_(domain), model_(contact), dt_(dt) {
  dom_.validate();
  model_.validate();
  if (!(skin > 0.0)) {
    std::ostringstream s;
    s << "neighbour skin = " << skin << " (allowed > 0, in d; typical 0.2)";
    throw InputError(s.str());
  }
  nl_.skin = skin;
  if (dt_ <= 0.0) dt_ = model_.pair_contact_time() / default_steps_per_contact;
  nl_.fast_time = fast_skin_steps * dt_;
  nl_.inner_time = inner_skin_steps * dt_;
}

void System::count_fixed() {
  any_fixed_ = std::any_of(p_.mot.begin(), p_.mot.end(), [](const Motion& m) { return m.inv_mass == 0.0; });
}

void System::prepare() {
  finish_kick();
  count_fixed();
  const std::size_t n = p_.size();
  floor_hist_.resize(2 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    p_.pos[i].x = wrap(p_.pos[i].x, dom_.length_x);
    if (dom_.is_3d()) p_.pos[i].y = wrap(p_.pos[i].y, dom_.width_y);
  }
  nl_.build(p_, dom_, threads_);
  compute_forces(false);
}

void System::compute_forces(bool advance) {
  const double h = advance ? dt_ : 0.0;
  // when advancing, kick_drift has already set gravity + floor forces
  if (dom_.is_3d())
    compute_impl<true>(p_, dom_, model_, nl_, floor_hist_, buf_, h, threads_, pass_units(), advance, split_, forms_);
  else
    compute_impl<false>(p_, dom_, model_, nl_, floor_hist_, buf_, h, threads_, pass_units(), advance, split_, forms_);
}

#if defined(__x86_64__)
// kick_drift_one for four mobile grains at a time, with AVX2 (KickDrift4):
// the same operations as the scalar form, so the same values (test
// every_engine_form_follows_the_reference_pass). A group with a fixed grain goes
// through the scalar form; fixed = false: no grain is fixed (System::any_fixed_),
// no test per group.
// check = false: as in kick_drift_range8.
template <bool Is3D, bool Pending, bool Outer>
__attribute__((target("avx2"))) Moved kick_drift_range(Particles& p, const Domain& dom, const ContactModel& model,
                                                       const NeighborList& nl, double* fh, double dt,
                                                       std::size_t i0, std::size_t i1, bool fixed, bool check) {
  KickDrift4<Is3D> k(p, dom, model, nl, dt);
  Moved tail;
  std::size_t i = i0;
  for (; i + 4 <= i1; i += 4) {
    if (fixed && k.has_fixed(i)) {
      for (std::size_t u = i; u < i + 4; ++u) tail.take(kick_drift_one<Is3D, Pending, Outer>(p, dom, model, nl, fh, dt, u));
      continue;
    }
    if (check || Outer) k.template group<Pending, Outer>(i, p, dom, model, fh, dt);
    else k.template group<Pending, Outer, false>(i, p, dom, model, fh, dt);
  }
  for (; i < i1; ++i) tail.take(kick_drift_one<Is3D, Pending, Outer>(p, dom, model, nl, fh, dt, i));
  return k.result(tail);
}

// kick_drift_range eight grains at a time, with AVX-512 (KickDrift8); a
// group of eight with a fixed grain, and the last four, go four at a time.
// check = false: the groups of eight do not check their grains' inner
// displacements but return a bound on their speeds (Moved::speed).
template <bool Is3D, bool Pending, bool Outer>
__attribute__((target("avx512f,avx512dq,avx512vl,fma"))) Moved kick_drift_range8(
    Particles& p, const Domain& dom, const ContactModel& model, const NeighborList& nl, double* fh, double dt,
    std::size_t i0, std::size_t i1, bool fixed, bool check) {
  KickDrift8<Is3D> k(p, dom, model, nl, dt);
  Moved tail;
  std::size_t i = i0;
  for (; i + 4 <= i1;) {
    const bool by8 = i + 8 <= i1 && (!fixed || (!k.k4.has_fixed(i) && !k.k4.has_fixed(i + 4)));
    if (by8) {
      if (check || Outer) k.template group<Pending, Outer>(i, p, dom, model, fh, dt);
      else k.template group<Pending, Outer, false>(i, p, dom, model, fh, dt);
      i += 8;
      continue;
    }
    if (!fixed || !k.k4.has_fixed(i)) k.k4.template group<Pending, Outer>(i, p, dom, model, fh, dt);
    else
      for (std::size_t u = i; u < i + 4; ++u) tail.take(kick_drift_one<Is3D, Pending, Outer>(p, dom, model, nl, fh, dt, u));
    i += 4;
  }
  for (; i < i1; ++i) tail.take(kick_drift_one<Is3D, Pending, Outer>(p, dom, model, nl, fh, dt, i));
  return k.result(tail);
}
#endif

// kick_drift_one on the grains [i0, i1), in the widest form the CPU has
// (fixed: whether some grain may be fixed; check = false: the vector forms
// may leave inner displacements unchecked, kick_drift_range8).
template <bool Is3D, bool Pending, bool Outer>
Moved kick_drift_span(Particles& p, const Domain& dom, const ContactModel& model, const NeighborList& nl,
                      double* fh, double dt, std::size_t i0, std::size_t i1, const EngineForms& f, bool fixed,
                      bool check = true) {
#if defined(__x86_64__)
  // (the vector kick-drift's floor is the linear law's; other laws: the scalar form)
  if (f.avx512_kick && model.is_linear())
    return kick_drift_range8<Is3D, Pending, Outer>(p, dom, model, nl, fh, dt, i0, i1, fixed, check);
  if (f.avx2 && model.is_linear()) return kick_drift_range<Is3D, Pending, Outer>(p, dom, model, nl, fh, dt, i0, i1, fixed, check);
#else
  (void)fixed;
#endif
  (void)check;
  Moved m;
  for (std::size_t i = i0; i < i1; ++i) m.take(kick_drift_one<Is3D, Pending, Outer>(p, dom, model, nl, fh, dt, i));
  return m;
}

template <bool Is3D, bool Pending, bool Outer>
Moved kick_drift_all(Particles& p, const Domain& dom, const ContactModel& model, const NeighborList& nl,
                     double* fh, double dt, int threads, const EngineForms& f, bool fixed) {
  const std::size_t n = p.size();
  if (threads <= 1) return kick_drift_span<Is3D, Pending, Outer>(p, dom, model, nl, fh, dt, 0, n, f, fixed);
  double a = 0.0, b = 0.0;
#pragma omp parallel num_threads(threads) reduction(max : a, b)
  {
    // ranges of whole groups of eight (the vector forms' width)
    const std::size_t t = omp_get_thread_num(), T = omp_get_num_threads(), n8 = n / 8;
    const std::size_t lo = n8 * t / T * 8, hi = t + 1 == T ? n : n8 * (t + 1) / T * 8;
    const Moved m = kick_drift_span<Is3D, Pending, Outer>(p, dom, model, nl, fh, dt, lo, hi, f, fixed);
    a = std::max(a, m.outer);
    b = std::max(b, m.inner);
  }
  return {a, b};
}

// kick_drift_all for the run-time flags.
template <bool Is3D>
Moved kick_drift_any(Particles& p, const Domain& dom, const ContactModel& model, const NeighborList& nl,
                     double* fh, double dt, int threads, const EngineForms& f, bool pending, bool outer,
                     bool fixed) {
  if (pending) return outer ? kick_drift_all<Is3D, true, true>(p, dom, model, nl, fh, dt, threads, f, fixed)
                            : kick_drift_all<Is3D, true, false>(p, dom, model, nl, fh, dt, threads, f, fixed);
  return outer ? kick_drift_all<Is3D, false, true>(p, dom, model, nl, fh, dt, threads, f, fixed)
               : kick_drift_all<Is3D, false, false>(p, dom, model, nl, fh, dt, threads, f, fixed);
}

// The force pass of a step fused with the next step's kick-drift
// (System::run_fused): the rows in slabs of fused_slab; once a slab's
// contacts are added, its grains' forces are complete and no later row
// reads them (row k holds the pairs (k, j > k)), so they are kicked and
// drifted at once, while their records are still in cache. Each grain gets
// the same operations in the same order as from compute_impl and
// kick_drift_all, so the same values. With threads, the grains that another
// thread's rows reach (RowSplit::spilled) wait for the spill merge.
// Slabs of 512 to 4096 grains do equally well (`sedrans_bench --unfused`
// times the passes one after the other); smaller slabs lose the gain.
constexpr std::size_t fused_slab = 1024;

template <bool Is3D>
Moved fused_impl(Particles& p, const Domain& dom, const ContactModel& m, NeighborList& nl, std::vector<double>& fh,
                 std::vector<Load>& buf, double dt, int threads, int units, detail::RowSplit& split,
                 const EngineForms& f, bool fixed, bool check) {
  const std::size_t n = p.size();
  if (units == 0) {  // (one thread: no units, no spills)
    const Sink all{p.load.data(), n};
    Moved moved;
    for (std::size_t a = 0; a < n; a += fused_slab) {
      const std::size_t b = std::min(n, a + fused_slab);
      contact_rows<Is3D>(p, dom, m, nl, dt, a, b, all, f);
      moved.take(kick_drift_span<Is3D, true, false>(p, dom, m, nl, fh.data(), dt, a, b, f, fixed, check));
    }
    return moved;
  }
  split.update(nl, n, units);
  buf.assign(split.off[units], Load{0, 0, 0, 0, 0, 0, 0, 0});
  const auto& deferred = split.deferred;
  std::copy(split.need.begin(), split.need.end(), split.countdown.begin());
  UnitQueue queue(units, threads);
  double inner = 0.0, speed = 0.0;
#pragma omp parallel num_threads(threads) reduction(max : inner, speed)
  {
    Moved moved;
    // a deferred range counted down; the last count-down merges its spills
    // and kick-drifts it
    auto count_down = [&](std::size_t d) {
      if (std::atomic_ref<int>(split.countdown[d]).fetch_sub(1, std::memory_order_acq_rel) != 1) return;
      merge_spills(p, split, buf, split.dspill[d][0], split.dspill[d][1]);
      moved.take(kick_drift_span<Is3D, true, false>(p, dom, m, nl, fh.data(), dt, deferred[d][0], deferred[d][1], f, fixed, check));
    };
    const int t = omp_get_thread_num();
    for (int u; (u = queue.take(t)) >= 0;) {
      const Sink sink = split.sink(p.load.data(), buf.data(), u);
      const std::size_t hi = split.hi[u], r1 = split.dstart[u + 1];
      std::size_t g = split.lo[u], r = split.dstart[u], own = r;  // g: the first grain not yet kick-drifted
      std::size_t q = split.srow_start[u];
      for (std::size_t a = split.lo[u]; a < hi; a += fused_slab) {
        const std::size_t b = std::min(hi, a + fused_slab);
        unit_rows<Is3D>(p, dom, m, nl, dt, a, b, sink, split, u, q, f);
        while (g < b) {  // the grains of [a, b) outside the deferred ranges
          if (r < r1 && deferred[r][0] < b) {
            if (g < deferred[r][0])
              moved.take(kick_drift_span<Is3D, true, false>(p, dom, m, nl, fh.data(), dt, g, deferred[r][0], f, fixed, check));
            g = std::max<std::size_t>(g, deferred[r][1]);
            ++r;
          } else {
            moved.take(kick_drift_span<Is3D, true, false>(p, dom, m, nl, fh.data(), dt, g, b, f, fixed, check));
            g = b;
          }
        }
        // the unit's rows up to b are done: its deferred ranges that end there
        for (; own < r1 && deferred[own][1] <= b; ++own) count_down(own);
      }
      // the unit's rows are done: the deferred ranges it reaches
      for (std::size_t e = split.dep_start[u]; e < split.dep_start[u + 1]; ++e) count_down(split.deps[e]);
    }
    inner = std::max(inner, moved.inner);
    speed = std::max(speed, moved.speed);
  }
  return {0.0, inner, speed};
}

namespace {
// The largest squared displacement of a mobile grain since the inner build,
// in units of its q_i (detail::inner_moved, the passes' check: the same values).
template <bool Is3D>
double inner_moved_all(const Particles& p, const Domain& dom, const NeighborList& nl) {
  const std::size_t n = p.size();
  if (nl.inv_q2.size() != n) return HUGE_VAL;
  const double L = dom.length_x, W = dom.width_y, hL = 0.5 * L, hW = 0.5 * W;
  double m = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (p.mot[i].inv_mass == 0.0) continue;
    const PosRad& q = p.pos[i];
    m = std::max(m, detail::inner_moved<Is3D>(nl, i, q.x, q.y, q.z, L, hL, W, hW));
  }
  return m;
}

// 1/q of the grain with the smallest inner allowance q_i (HUGE_VAL without an inner level).
double inner_inv_q_max(const Particles& p, const NeighborList& nl) {
  if (nl.inv_q2.size() != p.size()) return HUGE_VAL;
  double m = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.mot[i].inv_mass != 0.0) m = std::max(m, nl.inv_q2[i]);
  return std::isfinite(m) ? std::sqrt(m) : HUGE_VAL;
}
}  // namespace

// The inner list is rebuilt at the first step where some grain's
// displacement since the inner build exceeds its q_i (after_drift: rho_i =
// |x_i - xi0_i| / q_i > 1). Most steps cannot reach that: rho_i grows by at
// most dt |v_i| / q_i per step, so rho = max_i rho_i is bounded by its
// value at the last exact check plus dt v_max / q_min for every step since
// (v_max from the velocities the drift used, a bound on |v| of each
// axis). While that bound, with a margin for the rounding of the positions
// and the next step's growth guessed from the last one, stays below 1, the
// fused kick-drift leaves the inner check of its vector groups out (eight
// grains with AVX-512, four with AVX2; the scalar form checks every step),
// which saves the stream of the four reference arrays. It notes their
// speeds instead; the grains it
// checks anyway (the last ones of a range, fixed groups, spilled grains)
// bound themselves. Where the bound after the drift reaches 1 every grain
// is checked exactly before the builds are decided. So the builds come at
// the same steps as with the check in every step, and the trajectories are
// the same to the last bit (test inner_bound_keeps_the_builds_and_trajectories,
// which also counts both cases). A non-finite velocity or spin makes the
// bound infinite (Moved::speed).
void System::run_fused(long steps) {
  if (steps <= 0) return;
  if (!ready_) {
    prepare();
    ready_ = true;
  }
  constexpr double limit = 1.0 - 1e-6;  // (rebuilds come at rho > 1)
  // per step: |x + dt v - x| <= dt |v| (1 + 2^-52) + the rounding of the sum (2^-52 |x| <= 1e-12 (L + W + 1e4) here)
  const double slop = 1e-12 * (dom_.length_x + dom_.width_y + 1e4);
#if defined(__x86_64__)
  const bool vector_kick = (forms_.avx512_kick || forms_.avx2) && model_.is_linear();  // (the scalar kick-drift checks every step)
#else
  const bool vector_kick = false;
#endif
  Moved moved = kick_drift_pass();  // (checks every grain)
  bool checked = true;
  double rho = 0.0, grow = 0.0, inv_q = inner_inv_q_max(p_, nl_);
  long builds = nl_.builds, inner_builds = nl_.inner_builds;
  for (long s = 0;; ++s) {
    if (checked) {
      rho = std::sqrt(moved.inner);
    } else {
      grow = (dt_ * moved.speed * (1.0 + 1e-9) + slop) * inv_q;
      rho = std::max(rho + grow, std::sqrt(moved.inner));
      if (!(rho < limit)) {  // (NaN too)
        moved.inner = std::max(moved.inner, dom_.is_3d() ? inner_moved_all<true>(p_, dom_, nl_)
                                                         : inner_moved_all<false>(p_, dom_, nl_));
        rho = std::sqrt(moved.inner);
        ++inner_redone_;
      }
    }
    after_drift(moved);
    if (nl_.builds != builds || nl_.inner_builds != inner_builds) {  // new reference positions: rho = 0
      builds = nl_.builds;
      inner_builds = nl_.inner_builds;
      rho = 0.0;
      inv_q = inner_inv_q_max(p_, nl_);
    }
    time_ += dt_;
    ++step_;
    if (s + 1 == steps) break;
    checked = !engine_.inner_bound || !vector_kick || !(rho + 2.0 * grow < limit);
    if (!checked) ++inner_skipped_;
    // this step's forces and the next step's kick-drift (its pending second
    // half-kick first, Pending = true)
    moved = dom_.is_3d()
                ? fused_impl<true>(p_, dom_, model_, nl_, floor_hist_, buf_, dt_, threads_, pass_units(), split_, forms_, any_fixed_, checked)
                : fused_impl<false>(p_, dom_, model_, nl_, floor_hist_, buf_, dt_, threads_, pass_units(), split_, forms_, any_fixed_, checked);
  }
  compute_forces(true);
  kick_pending_ = true;
}

void System::kick_drift() { after_drift(kick_drift_pass()); }

Moved System::kick_drift_pass() {
  const bool is3d = dom_.is_3d();
  double* fh = floor_hist_.data();
  const bool pending = kick_pending_;
  // The contact passes read only the inner list, which holds every pair
  // that can touch while no grain has moved q_i since it was built from a
  // valid outer list. So the outer list is checked only when the inner one
  // is stale (one pass then, about every hundred steps on a settled bed),
  // except in a run that reorders the grains at outer builds
  // (set_sort_interval): there the outer builds must come at the same steps
  // whatever the inner builds did (a resumed run rebuilds the inner list),
  // and the kick-drift pass checks both lists every step. Elsewhere the
  // trajectories do not depend on when the lists are built (the forces are
  // summed in the lists' canonical order: rows by i, j ascending).
  const bool outer_each_step = this->outer_each_step();
  const bool fixed = any_fixed_;
  const Moved moved = is3d ? kick_drift_any<true>(p_, dom_, model_, nl_, fh, dt_, threads_, forms_, pending, outer_each_step, fixed)
                           : kick_drift_any<false>(p_, dom_, model_, nl_, fh, dt_, threads_, forms_, pending, outer_each_step, fixed);
  kick_pending_ = false;
  return moved;
}

void System::after_drift(const Moved& moved) {
  const std::size_t n = p_.size();
  const double L = dom_.length_x, W = dom_.width_y;
  const bool is3d = dom_.is_3d();
  PosRad* pos = p_.pos.data();
  Motion* mot = p_.mot.data();
  const double* z0 = nl_.z0.data();
  const bool outer_each_step = this->outer_each_step();
  const bool inner_stale = moved.inner > 1.0 || nl_.inner_stale;
  if (!outer_each_step && !inner_stale) return;
  // Checked every step, the outer list only has to hold the pairs that can
  // touch (no grain has moved s_i); checked only now, it must hold every pair
  // the new inner list may meet before it is stale (|x_i - x0_i| + q_i <= s_i).
  const bool outer_valid = outer_each_step ? moved.outer <= 1.0 : nl_.inner_fits(p_, dom_);
  if (outer_valid && inner_stale) {  // (an outer build rebuilds both)
    // An inner build costs about one walk of the outer list; when they come
    // more often than every inner_min_steps steps (grains in transport) the
    // tight list does not pay: off until inner_retry_builds outer builds on.
    if (step_ - last_inner_step_ < inner_min_steps_) {
      nl_.inner_active = false;
      inner_off_builds_ = inner_retry_builds;
    }
    nl_.sync_hist();  // (the passes keep the history in inner order)
    nl_.build_inner(p_, dom_, threads_);
    last_inner_step_ = step_;
  }
  if (!outer_valid) {
    const double maxd2 = moved.outer;  // (the largest squared displacement in units of the grain's skin)
    const double s_big = std::max(nl_.max_skin, 0.5 * nl_.skin);
    if (!outer_each_step || !std::isfinite(maxd2) || maxd2 * s_big * s_big > 1e6) {
      // find the culprit for the message
      for (std::size_t i = 0; i < n; ++i) {
        const PosRad& q = pos[i];
        const Motion& mo = mot[i];
        if (!std::isfinite(q.x + q.y + q.z + mo.vx + mo.vy + mo.vz) || std::abs(q.z - z0[i]) > 1e3) {
          std::ostringstream s;
          s << "DEM step " << step_ << ": particle " << i << " (tag " << p_.tag[i]
            << ") has a non-finite or exploding state (z = " << q.z << ", vz = " << mo.vz
            << "); dt = " << dt_ << " too large for k = " << model_.normal.k
            << " or an external force is not finite";
          throw NumericalError(s.str());
        }
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (pos[i].x >= L || pos[i].x < 0.0) pos[i].x = wrap(pos[i].x, L);
      if (is3d && (pos[i].y >= W || pos[i].y < 0.0)) pos[i].y = wrap(pos[i].y, W);
    }
    if (sort_interval_ > 0 && step_ - last_sort_step_ >= sort_interval_) {
      reorder_grains();  // (no inner level: the build below makes both)
      last_sort_step_ = step_;
    }
    nl_.inner_active = inner_off_builds_ == 0;
    if (inner_off_builds_ > 0) --inner_off_builds_;
    nl_.build(p_, dom_, threads_);
    last_inner_step_ = step_;
  }
}

template <bool Is3D>
inline void kick_one(Particles& p, double hdt, std::size_t i) {
  Motion& mo = p.mot[i];
  const double im = mo.inv_mass;
  if (im == 0.0) return;
  kick_grain<Is3D>(mo, p.load[i], hdt, im, mo.r2_inv_inertia);
}

template <bool Is3D>
void kick_all(Particles& p, double hdt, int threads) {
  const std::size_t n = p.size();
  if (threads <= 1) {
    for (std::size_t i = 0; i < n; ++i) kick_one<Is3D>(p, hdt, i);
    return;
  }
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < n; ++i) kick_one<Is3D>(p, hdt, i);
}

void System::kick() const {
  if (dom_.is_3d()) kick_all<true>(p_, 0.5 * dt_, threads_);
  else kick_all<false>(p_, 0.5 * dt_, threads_);
  kick_pending_ = false;
}

std::vector<std::size_t> System::spatial_permutation() const {
  // Cells of size c ~ 1 d. Boxes narrower than morton_min_columns cells in
  // y (every quasi-2D box, the peer scene, the channels): ordered by
  // (x-column, z-slab, y), so that neighbours end up close in memory (the
  // rows of the half list reach the next x-column). Wider 3D boxes: the
  // (x, y) columns in Morton (Z-curve) order, z within a column; there an
  // x-column holds thousands of grains and the Z-curve keeps most
  // neighbouring columns close (sedrans_bench --order-study compares the
  // orders; figures in validation/perf/README.md).
  const std::size_t n = p_.size();
  const double c = 2.0 * p_.max_radius() + nl_.skin;
  const bool morton = dom_.is_3d() && dom_.width_y >= morton_min_columns * c;
  struct Key {
    std::uint64_t hi, lo;
  };
  std::vector<Key> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto ix = static_cast<std::uint64_t>(std::max(0.0, std::floor(p_.pos[i].x / c)));
    const auto iy = static_cast<std::uint64_t>(std::max(0.0, std::floor(p_.pos[i].y / c)));
    const auto iz = static_cast<std::uint64_t>(std::max(0.0, std::floor(p_.pos[i].z / c + 1e3)));
    if (morton) {
      std::uint64_t m = 0;  // (x, y) bits interleaved, 32 each
      for (int b = 0; b < 32; ++b) m |= ((ix >> b) & 1u) << (2 * b) | ((iy >> b) & 1u) << (2 * b + 1);
      key[i] = {m, iz};
    } else {
      key[i] = {(ix << 40) | (iz << 20) | iy, 0};
    }
  }
  std::vector<std::size_t> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  std::stable_sort(perm.begin(), perm.end(), [&](auto a, auto b) {
    return key[a].hi < key[b].hi || (key[a].hi == key[b].hi && key[a].lo < key[b].lo);
  });
  return perm;
}

void System::apply_permutation(const std::vector<std::size_t>& perm) {
  const std::size_t n = p_.size();
  auto apply = [&](auto& v) {
    auto old = v;
    for (std::size_t k = 0; k < n; ++k) v[k] = old[perm[k]];
  };
  apply(p_.pos);
  apply(p_.mot);
  apply(p_.load);
  apply(p_.mass);
  apply(p_.fixed);
  apply(p_.tag);
}

void System::sort_spatially() {
  finish_kick();
  const std::size_t n = p_.size();
  apply_permutation(spatial_permutation());
  NeighborList fresh;
  fresh.skin = nl_.skin;
  fresh.fast_time = nl_.fast_time;
  fresh.max_skin = nl_.max_skin;
  fresh.inner_skin = nl_.inner_skin;
  fresh.inner_time = nl_.inner_time;
  fresh.builds = nl_.builds;
  nl_ = std::move(fresh);
  split_ = RowSplit{};
  floor_hist_.assign(2 * n, 0.0);
  ready_ = false;
}

void System::reorder_keep_history() {
  if (reorder_grains()) rebuild_inner_level();
}

bool System::reorder_grains() {
  finish_kick();
  const std::size_t n = p_.size();
  const auto perm = spatial_permutation();
  std::vector<std::uint32_t> inv(n);
  for (std::size_t k = 0; k < n; ++k) inv[perm[k]] = static_cast<std::uint32_t>(k);
  apply_permutation(perm);
  {
    const auto old = floor_hist_;
    for (std::size_t k = 0; k < n; ++k) {
      floor_hist_[2 * k] = old[2 * perm[k]];
      floor_hist_[2 * k + 1] = old[2 * perm[k] + 1];
    }
  }
  // Pair history to the new indices. A pair stored as (a, b) with a < b holds
  // the tangential displacement of a relative to b; if the order flips, the
  // 3D vector changes sign, the quasi-2D scalar (along t = (n_z, -n_x), n
  // from b to a) does not: both the displacement and t flip.
  const int hd = nl_.hist_dim;
  if (nl_.start.size() != n + 1 || nl_.x0.size() != n) return false;  // no list yet: nothing to carry
  nl_.sync_hist();  // (the passes keep the history in inner order)
  if (nl_.s_out.size() != n) nl_.s_out.clear();  // (build_inner derives it again from inv_s2)
  for (auto* v : {&nl_.x0, &nl_.y0, &nl_.z0, &nl_.inv_s2, &nl_.s_out}) {
    if (v->size() != n) continue;
    const auto old = *v;
    for (std::size_t k = 0; k < n; ++k) (*v)[k] = old[perm[k]];
  }
  struct Entry {
    std::uint64_t key;
    double h[3];
  };
  std::vector<Entry> e;
  e.reserve(nl_.nbr.size());
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t q = nl_.start[i]; q < nl_.start[i + 1]; ++q) {
      std::uint32_t a = inv[i], b = inv[nl_.nbr[q]];
      const double sign = a > b && hd == 3 ? -1.0 : 1.0;
      if (a > b) std::swap(a, b);
      Entry x{(static_cast<std::uint64_t>(a) << 32) | b, {0, 0, 0}};
      for (int c = 0; c < hd; ++c) x.h[c] = sign * nl_.hist[q * hd + c];
      e.push_back(x);
    }
  std::sort(e.begin(), e.end(), [](const Entry& x, const Entry& y) { return x.key < y.key; });
  std::fill(nl_.start.begin(), nl_.start.end(), 0u);
  for (std::size_t q = 0; q < e.size(); ++q) {
    ++nl_.start[(e[q].key >> 32) + 1];
    nl_.nbr[q] = static_cast<std::uint32_t>(e[q].key & 0xffffffffu);
    for (int c = 0; c < hd; ++c) nl_.hist[q * hd + c] = e[q].h[c];
  }
  for (std::size_t i = 0; i < n; ++i) nl_.start[i + 1] += nl_.start[i];
  // The inner level refers to the old indices: dropped (its histories are
  // in `hist` already), so that nothing writes them back to the new ones.
  nl_.drop_inner();
  ++sorts_;
  return true;
}

void System::rebuild_inner_level() {
  nl_.build_inner(p_, dom_, threads_);
  // Checked every step, the outer list is valid for any inner build; checked
  // at inner builds only, it may not be: then the next kick-drift, which
  // comes before any force is computed from the lists, rebuilds them
  // (there, after its checks of the grains' state; no cell search here).
  if (!outer_each_step() && !nl_.inner_fits(p_, dom_)) nl_.inner_stale = true;
}

double System::kinetic_energy() const {
  finish_kick();
  double e = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (p_.mot[i].inv_mass == 0.0) continue;
    e += 0.5 * p_.mass[i] * (p_.mot[i].vx * p_.mot[i].vx + p_.mot[i].vy * p_.mot[i].vy + p_.mot[i].vz * p_.mot[i].vz);
    if (p_.mot[i].r2_inv_inertia > 0.0)  // I w^2 / 2 = u^2 / (2 r^2/I)
      e += 0.5 / p_.mot[i].r2_inv_inertia * (p_.mot[i].ux * p_.mot[i].ux + p_.mot[i].uy * p_.mot[i].uy + p_.mot[i].uz * p_.mot[i].uz);
  }
  return e;
}

double System::potential_energy() const {
  double e = 0.0;
  const Vec3 g = dom_.gravity;
  for (std::size_t i = 0; i < p_.size(); ++i)
    if (p_.mot[i].inv_mass > 0.0) e -= p_.mass[i] * (g.x * p_.pos[i].x + g.y * p_.pos[i].y + g.z * p_.pos[i].z);
  return e;
}

double System::elastic_energy() const {
  const double L = dom_.length_x, W = dom_.width_y;
  const double k = model_.normal.k, kt = model_.tangential.k_t;
  // Hertz-Mindlin: (8/15) E* sqrt(R) delta^(5/2) + k_t(delta) xi^2 / 2
  auto hertz_energy = [&](double R, double delta, double xi2) {
    const double a = std::sqrt(R * delta), E = model_.hertz.E_star;
    return 8.0 / 15.0 * E * a * delta * delta + 0.5 * 2.0 * E * model_.hertz.shear_ratio() * a * xi2;
  };
  double e = 0.0;
  const int hd = nl_.hist_dim;
  std::vector<double> hist;
  nl_.synced_hist(hist);
  for (std::size_t i = 0; i + 1 < nl_.start.size(); ++i) {
    for (std::uint32_t q = nl_.start[i]; q < nl_.start[i + 1]; ++q) {
      const std::uint32_t j = nl_.nbr[q];
      double dx = p_.pos[i].x - p_.pos[j].x;
      dx -= L * std::round(dx / L);
      double dy = 0;
      if (dom_.is_3d()) { dy = p_.pos[i].y - p_.pos[j].y; dy -= W * std::round(dy / W); }
      const double dz = p_.pos[i].z - p_.pos[j].z;
      const double delta = p_.pos[i].r + p_.pos[j].r - std::sqrt(dx * dx + dy * dy + dz * dz);
      if (delta <= 0) continue;
      double xi2 = 0;
      for (int c = 0; c < hd; ++c) xi2 += hist[q * hd + c] * hist[q * hd + c];
      e += model_.is_linear() ? 0.5 * k * delta * delta + 0.5 * kt * xi2
                              : hertz_energy(p_.pos[i].r * p_.pos[j].r / (p_.pos[i].r + p_.pos[j].r), delta, xi2);
    }
  }
  if (dom_.floor_z) {
    for (std::size_t i = 0; i < p_.size(); ++i) {
      const double delta = p_.pos[i].r - (p_.pos[i].z - *dom_.floor_z);
      const double xi2 = floor_hist_[2 * i] * floor_hist_[2 * i] + floor_hist_[2 * i + 1] * floor_hist_[2 * i + 1];
      if (delta > 0 && p_.mot[i].inv_mass > 0)
        e += model_.is_linear() ? 0.5 * k * delta * delta + 0.5 * kt * xi2 : hertz_energy(p_.pos[i].r, delta, xi2);
    }
  }
  return e;
}

Vec3 System::momentum() const {
  finish_kick();
  Vec3 m;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (p_.mot[i].inv_mass == 0.0) continue;
    m = m + p_.mass[i] * p_.velocity(i);
  }
  return m;
}

template <class Pair, class Floor>
void System::for_each_contact(Pair&& pair, Floor&& floor) const {
  const double L = dom_.length_x, W = dom_.width_y;
  for (std::size_t i = 0; i + 1 < nl_.start.size(); ++i) {
    for (std::uint32_t q = nl_.start[i]; q < nl_.start[i + 1]; ++q) {
      const std::uint32_t j = nl_.nbr[q];
      double dx = p_.pos[i].x - p_.pos[j].x;
      dx -= L * std::round(dx / L);
      double dy = 0;
      if (dom_.is_3d()) { dy = p_.pos[i].y - p_.pos[j].y; dy -= W * std::round(dy / W); }
      const double dz = p_.pos[i].z - p_.pos[j].z, rs = p_.pos[i].r + p_.pos[j].r;
      if (dx * dx + dy * dy + dz * dz < rs * rs) pair(i, j);
    }
  }
  if (dom_.floor_z)
    for (std::size_t i = 0; i < p_.size(); ++i)
      if (p_.mot[i].inv_mass > 0 && p_.pos[i].z - *dom_.floor_z < p_.pos[i].r) floor(i);
}

std::size_t System::contact_count() const {
  std::size_t c = 0;
  for_each_contact([&](std::size_t, std::size_t) { ++c; }, [&](std::size_t) { ++c; });
  return c;
}

std::vector<std::uint32_t> System::contacts_per_grain() const {
  std::vector<std::uint32_t> c(p_.size(), 0);
  for_each_contact([&](std::size_t i, std::size_t j) { ++c[i]; ++c[j]; }, [&](std::size_t i) { ++c[i]; });
  return c;
}

}  // namespace sedrans::dem
