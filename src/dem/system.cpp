#include "dem/system.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <sstream>

#include "core/errors.hpp"
#include "dem/contact_pass.hpp"
#include "dem/simd.hpp"

namespace sedrans::dem {
using detail::Sink;
using detail::min_image;
#if defined(__x86_64__)
using detail::avx2_paths;
using detail::blend;
using detail::min_image4;
using detail::rows;
#endif
namespace {

// ---- body forces (gravity) and the flat frictional floor, grain i ---------
// Floor contact: n = +z, contact point at -r z; v_rel = v + w x (-r z).
template <bool Is3D>
inline void body_and_floor(Particles& p, const Domain& dom, const ContactModel& m, double* fh,
                           double h, std::size_t i) {
  const Vec3 g = dom.gravity;
  const Motion& mo = p.mot[i];
  const double mi = mo.inv_mass > 0.0 ? p.mass[i] : 0.0;
  double fx = mi * g.x, fy = Is3D ? mi * g.y : 0.0, fz = mi * g.z, mx = 0, my = 0;  // (m = T / r)
  if (dom.floor_z && mi > 0.0) {
    const double r = p.pos[i].r, delta = r - (p.pos[i].z - *dom.floor_z);
    double* xi = fh + 2 * i;
    if (delta > 0.0) {
      const double fn = m.normal.force(delta, mo.vz);
      if constexpr (Is3D) {
        const double vtx = mo.vx - mo.uy, vty = mo.vy + mo.ux;
        double hz = 0.0, ftx, fty, ftz;
        m.tangential.force_3d(xi[0], xi[1], hz, 0.0, 0.0, 1.0, vtx, vty, 0.0, h, std::abs(fn), ftx, fty, ftz);
        fx += ftx; fy += fty; fz += fn;
        mx += fty; my -= ftx;  // F_t x n, n = +z
      } else {
        const double vtx = mo.vx - mo.uy;
        const double ftx = m.tangential.force_2d(xi[0], vtx, h, std::abs(fn));
        fx += ftx; fz += fn; my -= ftx;
      }
    } else if (xi[0] != 0.0 || xi[1] != 0.0) {
      xi[0] = 0.0; xi[1] = 0.0;
    }
  }
  p.load[i] = Load{fx, fy, fz, mx, my, 0.0, 0.0, 0.0};
}

}  // namespace

// Row ranges of the threads (equal numbers of walked pairs) and their spill
// slots (the grains past the range end that its rows reach), for one list:
// recomputed only when the list or the thread count changes (it was a serial
// pass over every row, every step).
void System::RowSplit::update(const NeighborList& nl, std::size_t n, int threads) {
  if (threads == this->threads && builds == nl.builds && inner_builds == nl.inner_builds && rows == n) return;
  this->threads = threads;
  builds = nl.builds;
  inner_builds = nl.inner_builds;
  rows = n;
  const std::size_t pairs = nl.inbr.size();
  lo.assign(threads, 0);
  hi.assign(threads, 0);
  auto row_at = [&](int q) -> std::size_t {
    const std::uint32_t target = static_cast<std::uint32_t>(pairs * q / threads);
    return static_cast<std::size_t>(std::lower_bound(nl.istart.begin(), nl.istart.end() - 1, target) -
                                    nl.istart.begin());
  };
  for (int t = 0; t < threads; ++t) {
    lo[t] = t == 0 ? 0 : row_at(t);
    hi[t] = t == threads - 1 ? n : row_at(t + 1);
  }
  // Slots only for the grains reached, numbered in grain order. (The window
  // of every grain from hi[t] to the farthest one reached, as before, held
  // all of the next thread's grains on a spatially sorted bed, since the
  // first rows reach the last grains through the periodic boundary: 7500
  // loads zeroed and added every step at 2 threads on the peer scene.)
  off.assign(threads + 1, 0);
  soff.assign(threads + 1, 0);
  slot.clear();
  std::vector<std::uint8_t> reached(n, 0);
  std::size_t count = 0;
  for (int t = 0; t < threads; ++t) {
    soff[t] = slot.size();
    slot.resize(slot.size() + (n - hi[t]), no_slot);
    std::uint32_t* s = slot.data() + soff[t];
    for (std::uint32_t e = nl.istart[lo[t]]; e < nl.istart[hi[t]]; ++e)
      if (nl.inbr[e] >= hi[t]) s[nl.inbr[e] - hi[t]] = 0;
    std::uint32_t k = 0;
    for (std::size_t g = hi[t]; g < n; ++g)
      if (s[g - hi[t]] != no_slot) {
        s[g - hi[t]] = k++;
        reached[g] = 1;
      }
    count += k;
    off[t + 1] = count;
  }
  soff[threads] = slot.size();
  spilled.clear();
  for (std::size_t g = 0; g < n; ++g)
    if (reached[g]) spilled.push_back(static_cast<std::uint32_t>(g));
}

namespace {

template <bool Is3D>
void compute_impl(Particles& p, const Domain& dom, const ContactModel& m, NeighborList& nl,
                  std::vector<double>& fh, std::vector<Load>& buf, double h, int threads, bool body_done,
                  System::RowSplit& split) {
  const std::size_t n = p.size();
  if (threads <= 1) {
    if (!body_done)
      for (std::size_t i = 0; i < n; ++i) body_and_floor<Is3D>(p, dom, m, fh.data(), h, i);
    const Sink all{p.load.data(), n, nullptr, nullptr};
    if constexpr (Is3D) detail::contact_rows_3d(p, dom, m, nl, h, 0, n, all);
    else detail::contact_rows_2d(p, dom, m, nl, h, 0, n, all);
    return;
  }
  // contiguous row ranges holding equal numbers of pairs, and the spill
  // window of each (grains past the range end that its pairs reach)
  split.update(nl, n, threads);
  const auto& lo = split.lo;
  const auto& hi = split.hi;
  const auto& off = split.off;
  const auto& soff = split.soff;
  const std::uint32_t* slot = split.slot.data();
  const auto& spilled = split.spilled;
  buf.assign(off[threads], Load{0, 0, 0, 0, 0, 0, 0, 0});
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    if (!body_done) {
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) body_and_floor<Is3D>(p, dom, m, fh.data(), h, i);
    }
    const Sink sink{p.load.data(), hi[t], buf.data() + off[t], slot + soff[t]};
    if constexpr (Is3D) detail::contact_rows_3d(p, dom, m, nl, h, lo[t], hi[t], sink);
    else detail::contact_rows_2d(p, dom, m, nl, h, lo[t], hi[t], sink);
#pragma omp barrier
    // the spills: each grain reached gets them in thread order (deterministic)
#pragma omp for schedule(static)
    for (std::size_t d = 0; d < spilled.size(); ++d) {
      const std::size_t g = spilled[d];
      Load& l = p.load[g];
      for (int u = 0; u < threads; ++u) {
        if (g < hi[u]) continue;
        const std::uint32_t k = slot[soff[u] + g - hi[u]];
        if (k == System::RowSplit::no_slot) continue;
        const Load& b = buf[off[u] + k];
        l.fx += b.fx; l.fy += b.fy; l.fz += b.fz;
        l.mx += b.mx; l.my += b.my; l.mz += b.mz;
      }
    }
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
  if (dt_ <= 0.0) dt_ = model_.normal.contact_time(0.5) / default_steps_per_contact;
  nl_.fast_time = fast_skin_steps * dt_;
  nl_.inner_time = inner_skin_steps * dt_;
}

void System::prepare() {
  finish_kick();
  const std::size_t n = p_.size();
  floor_hist_.resize(2 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    p_.pos[i].x = wrap(p_.pos[i].x, dom_.length_x);
    if (dom_.is_3d()) p_.pos[i].y = wrap(p_.pos[i].y, dom_.width_y);
  }
  nl_.build(p_, dom_);
  compute_forces(false);
}

void System::compute_forces(bool advance) {
  const double h = advance ? dt_ : 0.0;
  // when advancing, kick_drift has already set gravity + floor forces
  if (dom_.is_3d())
    compute_impl<true>(p_, dom_, model_, nl_, floor_hist_, buf_, h, threads_, advance, split_);
  else
    compute_impl<false>(p_, dom_, model_, nl_, floor_hist_, buf_, h, threads_, advance, split_);
}

// Half-kick of one mobile grain: v += dt/2 f/m, u = r w += dt/2 r T/I =
// dt/2 (r^2/I) m (r2I = Motion::r2_inv_inertia).
template <bool Is3D>
inline void kick_grain(Motion& mo, const Load& f, double hdt, double im, double r2I) {
  mo.vx += hdt * f.fx * im;
  mo.vz += hdt * f.fz * im;
  mo.uy += hdt * f.my * r2I;
  if constexpr (Is3D) {
    mo.vy += hdt * f.fy * im;
    mo.ux += hdt * f.mx * r2I;
    mo.uz += hdt * f.mz * r2I;
  }
}

// Squared displacements since the last list builds, in units of the grain's
// own skin: outer list (s_i) and inner list (q_i). > 1: that list is stale.
// The outer one is computed in the passes only where its rebuild time
// matters (Outer: a run that reorders the grains at outer builds, see
// System::kick_drift); otherwise it stays 0 and is checked when the inner
// list is stale.
struct Moved {
  double outer = 0.0, inner = 0.0;
  void take(const Moved& m) {  // the larger of each
    outer = std::max(outer, m.outer);
    inner = std::max(inner, m.inner);
  }
};

inline double nan_huge(double r) { return std::isnan(r) ? HUGE_VAL : r; }

// First half-kick + drift of grain i; returns its displacements since the
// last list builds (NaN-safe), and starts the next force evaluation
// (gravity + floor) while the grain is in cache.
// Pending: the last step's second half-kick (the same forces) comes first,
// as kick_one() would have done it.
template <bool Is3D, bool Pending, bool Outer>
inline Moved kick_drift_one(Particles& p, const Domain& dom, const ContactModel& model, const NeighborList& nl,
                            double* fh, double dt, std::size_t i) {
  Motion& mo = p.mot[i];
  const double im = mo.inv_mass;
  if (im == 0.0) { p.load[i] = Load{0, 0, 0, 0, 0, 0, 0, 0}; return {}; }
  const double hdt = 0.5 * dt, L = dom.length_x, W = dom.width_y, hL = 0.5 * L, hW = 0.5 * W;
  const double r2I = mo.r2_inv_inertia;
  // By reference: GCC spilled a local copy to the stack and read it back
  // misaligned, a store-forwarding stall that held 25 % of this pass's perf
  // samples (3D bench). The share of the pass fell only from 17.5 to 16.9 %.
  const Load& f = p.load[i];
  PosRad& q = p.pos[i];
  if constexpr (Pending) kick_grain<Is3D>(mo, f, hdt, im, r2I);
  kick_grain<Is3D>(mo, f, hdt, im, r2I);
  double xn = q.x + dt * mo.vx;
  if (xn >= L) xn -= L; else if (xn < 0.0) xn += L;
  q.x = xn;
  q.z += dt * mo.vz;
  const double ex = min_image(xn - nl.xi0[i], L, hL), ez = q.z - nl.zi0[i];
  double e2 = ex * ex + ez * ez;
  if constexpr (Is3D) {
    double yn = q.y + dt * mo.vy;
    if (yn >= W) yn -= W; else if (yn < 0.0) yn += W;
    q.y = yn;
    const double ey = min_image(yn - nl.yi0[i], W, hW);
    e2 += ey * ey;
  }
  body_and_floor<Is3D>(p, dom, model, fh, dt, i);
  const double ri = nan_huge(e2 * nl.inv_q2[i]);
  if constexpr (!Outer) return {0.0, ri};
  const double dx = min_image(q.x - nl.x0[i], L, hL), dz = q.z - nl.z0[i];
  const double dy = Is3D ? min_image(q.y - nl.y0[i], W, hW) : 0.0;
  return {nan_huge((dx * dx + dz * dz + dy * dy) * nl.inv_s2[i]), ri};
}

#if defined(__x86_64__)
// kick_drift_one for four mobile grains at a time, with AVX2: each grain's
// Motion, Load and PosRad rows are updated as rows ((v, u_x) += (dt/2 (f,
// m_x)) (1/m, 1/m, 1/m, r^2/I), ...; in quasi-2D only the lanes of x, z, v_x, v_z and u_y
// change), and only the positions are transposed for the displacement
// checks and the floor test. The same operations as the scalar form, so the
// same values (test vector_and_scalar_gather_scatter_agree). A group with a
// fixed grain, and grains touching the floor or with a floor history to
// clear, go through the scalar form (body_and_floor).
// Squared displacements of four grains (c: their x, y, z, r columns) from
// the reference positions at X, Y, Z, times the inverse squared skins at
// inv (kick_drift_one's operations; NaN: HUGE_VAL).
template <bool Is3D>
__attribute__((target("avx2"), always_inline)) inline __m256d moved4(const __m256d* c, const double* X,
                                                                      const double* Y, const double* Z,
                                                                      const double* inv, __m256d L, __m256d hL,
                                                                      __m256d W, __m256d hW) {
  const __m256d dx = min_image4(_mm256_sub_pd(c[0], _mm256_loadu_pd(X)), L, hL);
  const __m256d dz = _mm256_sub_pd(c[2], _mm256_loadu_pd(Z));
  __m256d d2 = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dz, dz));
  if constexpr (Is3D) {
    const __m256d dy = min_image4(_mm256_sub_pd(c[1], _mm256_loadu_pd(Y)), W, hW);
    d2 = _mm256_add_pd(d2, _mm256_mul_pd(dy, dy));
  }
  const __m256d r = _mm256_mul_pd(d2, _mm256_loadu_pd(inv));
  return blend(r, _mm256_set1_pd(HUGE_VAL), _mm256_cmp_pd(r, r, _CMP_UNORD_Q));
}

template <bool Is3D, bool Pending, bool Outer>
__attribute__((target("avx2"))) Moved kick_drift_range(Particles& p, const Domain& dom, const ContactModel& model,
                                                       const NeighborList& nl, double* fh, double dt,
                                                       std::size_t i0, std::size_t i1) {
  PosRad* pos = p.pos.data();
  Motion* mot = p.mot.data();
  Load* load = p.load.data();
  const double* mass = p.mass.data();
  const double *x0 = nl.x0.data(), *y0 = nl.y0.data(), *z0 = nl.z0.data();
  const double *xi0 = nl.xi0.data(), *yi0 = nl.yi0.data(), *zi0 = nl.zi0.data();
  const double *is2 = nl.inv_s2.data(), *iq2 = nl.inv_q2.data();
  const double L = dom.length_x, W = Is3D ? dom.width_y : 0.0;
  const bool floor = dom.floor_z.has_value();
  // lanes that change: (x, y, z, r) / (vx, vy, vz, ux) and (uy, uz, 1/m, r^2/I)
  constexpr int moving0 = Is3D ? 0xf : 0x5, moving1 = Is3D ? 0xf : 0x1;
  const __m256d zero = _mm256_setzero_pd(), hdt = _mm256_set1_pd(0.5 * dt);
  const __m256d dtv = _mm256_blend_pd(_mm256_set1_pd(dt), zero, 0x8);  // (dt, dt, dt, 0)
  const __m256d Lrow = _mm256_setr_pd(L, W, 0.0, 0.0);
  const __m256d Lcap = _mm256_setr_pd(L, Is3D ? W : HUGE_VAL, HUGE_VAL, HUGE_VAL);  // lanes that never wrap: +inf
  const __m256d wrap_lanes = _mm256_castsi256_pd(_mm256_setr_epi64x(-1, Is3D ? -1 : 0, 0, 0));
  const __m256d Lc = _mm256_set1_pd(L), hLc = _mm256_set1_pd(0.5 * L);
  const __m256d Wc = _mm256_set1_pd(W), hWc = _mm256_set1_pd(0.5 * W);
  const __m256d grow = _mm256_setr_pd(dom.gravity.x, Is3D ? dom.gravity.y : 0.0, dom.gravity.z, 0.0);
  const __m256d fz0 = _mm256_set1_pd(floor ? *dom.floor_z : 0.0);
  __m256d amax = zero, bmax = zero;
  Moved tail;
  std::size_t i = i0;
  for (; i + 4 <= i1; i += 4) {
    if (mot[i].inv_mass == 0.0 || mot[i + 1].inv_mass == 0.0 || mot[i + 2].inv_mass == 0.0 ||
        mot[i + 3].inv_mass == 0.0) {
      for (std::size_t u = i; u < i + 4; ++u) {
        tail.take(kick_drift_one<Is3D, Pending, Outer>(p, dom, model, nl, fh, dt, u));
      }
      continue;
    }
    __m256d P[4];
    for (int q = 0; q < 4; ++q) {
      Motion& mo = mot[i + q];
      const Load& f = load[i + q];
      __m256d m0 = _mm256_load_pd(&mo.vx), m1 = _mm256_load_pd(&mo.uy);  // (vx, vy, vz, ux), (uy, uz, 1/m, r^2/I)
      const __m256d c0 = _mm256_permute4x64_pd(m1, 0xea);                 // (1/m, 1/m, 1/m, r^2/I)
      const __m256d c1 = _mm256_blend_pd(_mm256_permute4x64_pd(m1, 0xff), zero, 0xc);  // (r^2/I, r^2/I, 0, 0)
      const __m256d k0 = _mm256_mul_pd(_mm256_mul_pd(hdt, _mm256_load_pd(&f.fx)), c0);
      const __m256d k1 = _mm256_mul_pd(_mm256_mul_pd(hdt, _mm256_load_pd(&f.my)), c1);  // (pads are 0)
      if constexpr (Pending) {
        m0 = _mm256_blend_pd(m0, _mm256_add_pd(m0, k0), moving0);
        m1 = _mm256_blend_pd(m1, _mm256_add_pd(m1, k1), moving1);
      }
      m0 = _mm256_blend_pd(m0, _mm256_add_pd(m0, k0), moving0);
      m1 = _mm256_blend_pd(m1, _mm256_add_pd(m1, k1), moving1);
      _mm256_store_pd(&mo.vx, m0);
      _mm256_store_pd(&mo.uy, m1);
      __m256d x = _mm256_load_pd(&pos[i + q].x);
      x = _mm256_blend_pd(x, _mm256_add_pd(x, _mm256_mul_pd(dtv, m0)), moving0 & 0x7);  // (r + 0 = r in 3D)
      x = blend(x, _mm256_sub_pd(x, Lrow), _mm256_cmp_pd(x, Lcap, _CMP_GE_OQ));
      x = blend(x, _mm256_add_pd(x, Lrow), _mm256_and_pd(_mm256_cmp_pd(x, zero, _CMP_LT_OQ), wrap_lanes));
      _mm256_store_pd(&pos[i + q].x, x);
      _mm256_store_pd(&load[i + q].fx, _mm256_mul_pd(_mm256_set1_pd(mass[i + q]), grow));
      _mm256_store_pd(&load[i + q].my, zero);
      P[q] = x;
    }
    __m256d c[4];  // x, y, z, r of the four grains
    rows(P[0], P[1], P[2], P[3], c);
    bmax = _mm256_max_pd(moved4<Is3D>(c, xi0 + i, yi0 + i, zi0 + i, iq2 + i, Lc, hLc, Wc, hWc), bmax);
    if constexpr (Outer) amax = _mm256_max_pd(moved4<Is3D>(c, x0 + i, y0 + i, z0 + i, is2 + i, Lc, hLc, Wc, hWc), amax);
    if (floor) {
      // r - (z - floor_z) > 0: touching the floor; else a floor history to clear
      const int touching = _mm256_movemask_pd(_mm256_cmp_pd(_mm256_sub_pd(c[3], _mm256_sub_pd(c[2], fz0)), zero, _CMP_GT_OQ));
      const __m256d h0 = _mm256_loadu_pd(fh + 2 * i), h1 = _mm256_loadu_pd(fh + 2 * i + 4);
      const int held = _mm256_movemask_pd(_mm256_cmp_pd(h0, zero, _CMP_NEQ_UQ)) |
                       _mm256_movemask_pd(_mm256_cmp_pd(h1, zero, _CMP_NEQ_UQ)) << 4;
      if (touching | held)
        for (int q = 0; q < 4; ++q)
          if (((touching >> q) & 1) || ((held >> (2 * q)) & 3)) body_and_floor<Is3D>(p, dom, model, fh, dt, i + q);
    }
  }
  for (; i < i1; ++i) tail.take(kick_drift_one<Is3D, Pending, Outer>(p, dom, model, nl, fh, dt, i));
  alignas(32) double a[4], b[4];
  _mm256_store_pd(a, amax);
  _mm256_store_pd(b, bmax);
  for (int q = 0; q < 4; ++q) tail.take({a[q], b[q]});
  return tail;
}
#endif

template <bool Is3D, bool Pending, bool Outer>
Moved kick_drift_all(Particles& p, const Domain& dom, const ContactModel& model, const NeighborList& nl,
                     double* fh, double dt, int threads) {
  const std::size_t n = p.size();
  double a = 0.0, b = 0.0;
#if defined(__x86_64__)
  if (avx2_paths) {
    if (threads <= 1) return kick_drift_range<Is3D, Pending, Outer>(p, dom, model, nl, fh, dt, 0, n);
#pragma omp parallel num_threads(threads) reduction(max : a, b)
    {
      const std::size_t t = omp_get_thread_num(), T = omp_get_num_threads(), n4 = n / 4;
      const std::size_t lo = n4 * t / T * 4, hi = t + 1 == T ? n : n4 * (t + 1) / T * 4;
      const Moved m = kick_drift_range<Is3D, Pending, Outer>(p, dom, model, nl, fh, dt, lo, hi);
      a = std::max(a, m.outer);
      b = std::max(b, m.inner);
    }
    return {a, b};
  }
#endif
  if (threads <= 1) {
    for (std::size_t i = 0; i < n; ++i) {
      const Moved m = kick_drift_one<Is3D, Pending, Outer>(p, dom, model, nl, fh, dt, i);
      a = std::max(a, m.outer);
      b = std::max(b, m.inner);
    }
    return {a, b};
  }
#pragma omp parallel for num_threads(threads) reduction(max : a, b) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Moved m = kick_drift_one<Is3D, Pending, Outer>(p, dom, model, nl, fh, dt, i);
    a = std::max(a, m.outer);
    b = std::max(b, m.inner);
  }
  return {a, b};
}

// kick_drift_all for the run-time flags.
template <bool Is3D>
Moved kick_drift_any(Particles& p, const Domain& dom, const ContactModel& model, const NeighborList& nl,
                     double* fh, double dt, int threads, bool pending, bool outer) {
  if (pending) return outer ? kick_drift_all<Is3D, true, true>(p, dom, model, nl, fh, dt, threads)
                            : kick_drift_all<Is3D, true, false>(p, dom, model, nl, fh, dt, threads);
  return outer ? kick_drift_all<Is3D, false, true>(p, dom, model, nl, fh, dt, threads)
               : kick_drift_all<Is3D, false, false>(p, dom, model, nl, fh, dt, threads);
}

void System::kick_drift() {
  const std::size_t n = p_.size();
  const double L = dom_.length_x, W = dom_.width_y;
  const bool is3d = dom_.is_3d();
  PosRad* pos = p_.pos.data();
  Motion* mot = p_.mot.data();
  const double* z0 = nl_.z0.data();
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
  const Moved moved = is3d ? kick_drift_any<true>(p_, dom_, model_, nl_, fh, dt_, threads_, pending, outer_each_step)
                           : kick_drift_any<false>(p_, dom_, model_, nl_, fh, dt_, threads_, pending, outer_each_step);
  kick_pending_ = false;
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
    nl_.build_inner(p_, dom_);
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
      reorder_keep_history();
      last_sort_step_ = step_;
    }
    nl_.inner_active = inner_off_builds_ == 0;
    if (inner_off_builds_ > 0) --inner_off_builds_;
    nl_.build(p_, dom_);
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
  // Order by (x-column, z-slab, y) cell of size ~ 1 d: neighbours end up
  // close in memory (the rows of the half list reach the next x-column).
  const std::size_t n = p_.size();
  std::vector<std::uint64_t> key(n);
  const double c = 2.0 * p_.max_radius() + nl_.skin;
  for (std::size_t i = 0; i < n; ++i) {
    const auto ix = static_cast<std::uint64_t>(std::max(0.0, std::floor(p_.pos[i].x / c)));
    const auto iy = static_cast<std::uint64_t>(std::max(0.0, std::floor(p_.pos[i].y / c)));
    const auto iz = static_cast<std::uint64_t>(std::max(0.0, std::floor(p_.pos[i].z / c + 1e3)));
    key[i] = (ix << 40) | (iz << 20) | iy;
  }
  std::vector<std::size_t> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  std::stable_sort(perm.begin(), perm.end(), [&](auto a, auto b) { return key[a] < key[b]; });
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
  if (nl_.start.size() != n + 1 || nl_.x0.size() != n) return;  // no list yet: nothing to carry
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
  // (the inner level refers to the old indices; it is built from the outer
  // list if that is still valid, kick_drift)
  rebuild_inner_level();
  ++sorts_;
}

void System::rebuild_inner_level() {
  nl_.build_inner(p_, dom_);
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
      e += 0.5 * k * delta * delta + 0.5 * kt * xi2;
    }
  }
  if (dom_.floor_z) {
    for (std::size_t i = 0; i < p_.size(); ++i) {
      const double delta = p_.pos[i].r - (p_.pos[i].z - *dom_.floor_z);
      if (delta > 0 && p_.mot[i].inv_mass > 0)
        e += 0.5 * k * delta * delta +
             0.5 * kt * (floor_hist_[2 * i] * floor_hist_[2 * i] + floor_hist_[2 * i + 1] * floor_hist_[2 * i + 1]);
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

std::size_t System::contact_count() const {
  const double L = dom_.length_x, W = dom_.width_y;
  std::size_t c = 0;
  for (std::size_t i = 0; i + 1 < nl_.start.size(); ++i) {
    for (std::uint32_t q = nl_.start[i]; q < nl_.start[i + 1]; ++q) {
      const std::uint32_t j = nl_.nbr[q];
      double dx = p_.pos[i].x - p_.pos[j].x;
      dx -= L * std::round(dx / L);
      double dy = 0;
      if (dom_.is_3d()) { dy = p_.pos[i].y - p_.pos[j].y; dy -= W * std::round(dy / W); }
      const double dz = p_.pos[i].z - p_.pos[j].z, rs = p_.pos[i].r + p_.pos[j].r;
      if (dx * dx + dy * dy + dz * dz < rs * rs) ++c;
    }
  }
  if (dom_.floor_z)
    for (std::size_t i = 0; i < p_.size(); ++i)
      if (p_.mot[i].inv_mass > 0 && p_.pos[i].z - *dom_.floor_z < p_.pos[i].r) ++c;
  return c;
}

}  // namespace sedrans::dem
