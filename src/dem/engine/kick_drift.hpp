#pragma once
// The kick-drift of the DEM step, grain by grain, four grains at a time
// (AVX2) and eight at a time (AVX-512): internal to src/dem (system.cpp
// kick_drift_span). In a run without external forces it follows the
// contact pass slab by slab (System::run_fused), so that a slab's records
// are still in cache. (Called from inside the contact loop instead, on each
// grain as soon as its forces are complete, it gains nothing over a pass of
// its own.)
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "dem/contact/contact_model.hpp"
#include "dem/contact/pair_law.hpp"
#include "dem/engine/lanes.hpp"
#include "dem/domain.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/particles.hpp"
#include "dem/engine/simd.hpp"

namespace sedrans::dem::detail {

// The floor law (contact/pair_law.hpp) on grain (r, mo) with overlap delta
// and floor history xi: F_n, F_t (x, y).
template <bool Is3D, class Kernel>
inline void floor_contact(Kernel law, double r, const Motion& mo, double delta, double* xi, double& fn, double& ftx,
                          double& fty) {
  law.set_floor(r, mo.inv_mass);
  if constexpr (Is3D) law.floor_3d(delta, mo.vx, mo.vy, mo.vz, mo.ux, mo.uy, xi[0], xi[1], true, fn, ftx, fty);
  else law.floor_2d(delta, mo.vx, mo.vz, mo.uy, xi[0], true, fn, ftx);
}
// The laws other than the linear one, out of the kick-drift's hot loops.
template <bool Is3D>
[[gnu::noinline, gnu::cold]] void floor_contact_other(const ContactModel& m, double h, double r, const Motion& mo,
                                                     double delta, double* xi, double& fn, double& ftx, double& fty) {
  floor_contact<Is3D>(HertzContact(m, h), r, mo, delta, xi, fn, ftx, fty);
}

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
      double fn, ftx, fty = 0.0;
      if (m.is_linear()) [[likely]]
        floor_contact<Is3D>(ContactLanes<double>(m, h), p.pos[i].r, mo, delta, xi, fn, ftx, fty);
      else
        floor_contact_other<Is3D>(m, h, p.pos[i].r, mo, delta, xi, fn, ftx, fty);
      fx += ftx; fz += fn; my -= ftx;  // m = F_t x n, n = +z
      if constexpr (Is3D) { fy += fty; mx += fty; }
    } else if (xi[0] != 0.0 || xi[1] != 0.0) {
      xi[0] = 0.0; xi[1] = 0.0;
    }
  }
  p.load[i] = Load{fx, fy, fz, mx, my, 0.0, 0.0, 0.0};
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
  // A bound on the speed of the grains whose inner displacement was not
  // checked (KickDrift4 / KickDrift8 groups with Check = false; 0: all
  // were), HUGE_VAL where a velocity or spin is not finite.
  double speed = 0.0;
  void take(const Moved& m) {  // the larger of each
    outer = std::max(outer, m.outer);
    inner = std::max(inner, m.inner);
    speed = std::max(speed, m.speed);
  }
};

inline double nan_huge(double r) { return std::isnan(r) ? HUGE_VAL : r; }

// Moved::speed from the largest |v_x|, |v_y|, |v_z| (v[0..2]) and the
// sums of the Motion rows (w[0..n)): HUGE_VAL where one is not finite.
inline double speed_bound(const double* v, const double* w, int n) {
  const double s = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  bool finite = std::isfinite(s);
  for (int q = 0; q < n; ++q) finite = finite && std::isfinite(w[q]);
  return finite ? s : HUGE_VAL;
}

// Grain i's squared displacement since the inner build in units of its q_i
// (x, y, z: its position; NaN: HUGE_VAL): the check of kick_drift_one and
// of System::run_fused's exact pass, so the two give the same value.
template <bool Is3D>
inline double inner_moved(const NeighborList& nl, std::size_t i, double x, double y, double z, double L, double hL,
                          double W, double hW) {
  const double ex = min_image(x - nl.xi0[i], L, hL), ez = z - nl.zi0[i];
  double e2 = ex * ex + ez * ez;
  if constexpr (Is3D) {
    const double ey = min_image(y - nl.yi0[i], W, hW);
    e2 += ey * ey;
  }
  return nan_huge(e2 * nl.inv_q2[i]);
}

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
  // By reference: with a local copy GCC spilled it to the stack and read it
  // back misaligned (a store-forwarding stall).
  const Load& f = p.load[i];
  PosRad& q = p.pos[i];
  if constexpr (Pending) kick_grain<Is3D>(mo, f, hdt, im, r2I);
  kick_grain<Is3D>(mo, f, hdt, im, r2I);
  double xn = q.x + dt * mo.vx;
  if (xn >= L) xn -= L; else if (xn < 0.0) xn += L;
  q.x = xn;
  q.z += dt * mo.vz;
  if constexpr (Is3D) {
    double yn = q.y + dt * mo.vy;
    if (yn >= W) yn -= W; else if (yn < 0.0) yn += W;
    q.y = yn;
  }
  body_and_floor<Is3D>(p, dom, model, fh, dt, i);
  const double ri = inner_moved<Is3D>(nl, i, q.x, q.y, q.z, L, hL, W, hW);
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
// same values (test every_engine_form_follows_the_reference_pass). A group with a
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

// The constants and the per-grain and per-group steps of the kick-drift of
// four grains at a time. Pending: the last step's second half-kick comes first.
template <bool Is3D>
struct KickDrift4 {
  PosRad* pos;
  Motion* mot;
  Load* load;
  const double* mass;
  const double *xi0, *yi0, *zi0, *iq2, *x0, *y0, *z0, *is2;
  bool floor;
  const ContactLanes<lanes::Lanes4> law;  // (the floor's, four grains at a time)
  // lanes that change: (x, y, z, r) / (vx, vy, vz, ux) and (uy, uz, 1/m, r^2/I)
  static constexpr int moving0 = Is3D ? 0xf : 0x5, moving1 = Is3D ? 0xf : 0x1;
  __m256d zero, hdt, dtv, Lrow, nLrow, Lcap, Lc, hLc, Wc, hWc, grow, fz0, amax, bmax;
  // Groups with Check = false: the largest |v_x|, |v_y|, |v_z| (lanes 0-2)
  // and the sum of the Motion rows (a NaN stays there; vmaxpd drops it).
  __m256d vabs, vsum;

  __attribute__((target("avx2"), always_inline)) KickDrift4(Particles& p, const Domain& dom, const ContactModel& m,
                                                             const NeighborList& l, double dt)
      : pos(p.pos.data()), mot(p.mot.data()), load(p.load.data()), mass(p.mass.data()), xi0(l.xi0.data()),
        yi0(l.yi0.data()), zi0(l.zi0.data()), iq2(l.inv_q2.data()), x0(l.x0.data()), y0(l.y0.data()),
        z0(l.z0.data()), is2(l.inv_s2.data()), floor(dom.floor_z.has_value()), law(m, dt) {
    const double L = dom.length_x, W = Is3D ? dom.width_y : 0.0;
    zero = _mm256_setzero_pd();
    hdt = _mm256_set1_pd(0.5 * dt);
    dtv = _mm256_blend_pd(_mm256_set1_pd(dt), zero, 0x8);  // (dt, dt, dt, 0)
    Lrow = _mm256_setr_pd(L, Is3D ? W : 0.0, 0.0, 0.0);  // (lanes that never wrap: +0)
    nLrow = _mm256_setr_pd(-L, Is3D ? -W : 0.0, 0.0, 0.0);
    Lcap = _mm256_setr_pd(L, Is3D ? W : HUGE_VAL, HUGE_VAL, HUGE_VAL);  // lanes that never wrap: +inf
    Lc = _mm256_set1_pd(L); hLc = _mm256_set1_pd(0.5 * L);
    Wc = _mm256_set1_pd(W); hWc = _mm256_set1_pd(0.5 * W);
    grow = _mm256_setr_pd(dom.gravity.x, Is3D ? dom.gravity.y : 0.0, dom.gravity.z, 0.0);
    fz0 = _mm256_set1_pd(floor ? *dom.floor_z : 0.0);
    amax = zero;
    bmax = zero;
    vabs = zero;
    vsum = zero;
  }
  bool has_fixed(std::size_t i) const {
    return mot[i].inv_mass == 0.0 || mot[i + 1].inv_mass == 0.0 || mot[i + 2].inv_mass == 0.0 ||
           mot[i + 3].inv_mass == 0.0;
  }
  // Grain i's Motion, Load and PosRad rows updated as rows ((v, u_x) +=
  // dt/2 (f, m_x) (1/m, 1/m, 1/m, r^2/I), ...; in quasi-2D only the lanes of
  // x, z, v_x, v_z and u_y change); returns its new position row.
  template <bool Pending, bool Check = true>
  __attribute__((target("avx2"), always_inline)) __m256d grain(std::size_t i) {
    Motion& mo = mot[i];
    const Load& f = load[i];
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
    if constexpr (!Check) {
      vabs = _mm256_max_pd(_mm256_andnot_pd(_mm256_set1_pd(-0.0), m0), vabs);
      vsum = _mm256_add_pd(vsum, _mm256_add_pd(m0, m1));
    }
    __m256d x = _mm256_load_pd(&pos[i].x);
    x = _mm256_blend_pd(x, _mm256_add_pd(x, _mm256_mul_pd(dtv, m0)), moving0 & 0x7);  // (r + 0 = r in 3D)
    // the periodic wrap: x - L where x >= L, x + L (as x - (-L)) where x < 0;
    // x - (+0) = x elsewhere, to the last bit (and for x = -0): no blends
    x = _mm256_sub_pd(x, _mm256_and_pd(_mm256_cmp_pd(x, Lcap, _CMP_GE_OQ), Lrow));
    x = _mm256_sub_pd(x, _mm256_and_pd(_mm256_cmp_pd(x, zero, _CMP_LT_OQ), nLrow));
    _mm256_store_pd(&pos[i].x, x);
    _mm256_store_pd(&load[i].fx, _mm256_mul_pd(_mm256_set1_pd(mass[i]), grow));
    _mm256_store_pd(&load[i].my, zero);
    return x;
  }
  // The four mobile grains from i: kick-drift, displacement checks, floor
  // (grains touching it, or with a floor history to clear, through the
  // scalar body_and_floor).
  // Check = false: KickDrift8::group's (their inner displacements not
  // computed, their speeds noted).
  template <bool Pending, bool Outer, bool Check = true>
  __attribute__((target("avx2"), always_inline)) void group(std::size_t i, Particles& p, const Domain& dom,
                                                             const ContactModel& model, double* fh, double dt) {
    __m256d P[4];
    for (int q = 0; q < 4; ++q) P[q] = grain<Pending, Check>(i + q);
    __m256d c[4];  // x, y, z, r of the four grains
    rows(P[0], P[1], P[2], P[3], c);
    if constexpr (Check) bmax = _mm256_max_pd(moved4<Is3D>(c, xi0 + i, yi0 + i, zi0 + i, iq2 + i, Lc, hLc, Wc, hWc), bmax);
    if constexpr (Outer) amax = _mm256_max_pd(moved4<Is3D>(c, x0 + i, y0 + i, z0 + i, is2 + i, Lc, hLc, Wc, hWc), amax);
    if (floor) {
      // r - (z - floor_z) > 0: touching the floor; else a floor history to clear
      const int touching = _mm256_movemask_pd(_mm256_cmp_pd(_mm256_sub_pd(c[3], _mm256_sub_pd(c[2], fz0)), zero, _CMP_GT_OQ));
      const __m256d h0 = _mm256_loadu_pd(fh + 2 * i), h1 = _mm256_loadu_pd(fh + 2 * i + 4);
      const int held = _mm256_movemask_pd(_mm256_cmp_pd(h0, zero, _CMP_NEQ_UQ)) |
                       _mm256_movemask_pd(_mm256_cmp_pd(h1, zero, _CMP_NEQ_UQ)) << 4;
      if (touching | held) {
        if constexpr (Is3D) {
          floor4(i, c, touching, held, h0, h1, fh, dt);
        } else {
          for (int q = 0; q < 4; ++q)
            if (((touching >> q) & 1) || ((held >> (2 * q)) & 3)) body_and_floor<Is3D>(p, dom, model, fh, dt, i + q);
        }
      }
    }
  }
  // body_and_floor<true> on the four mobile grains from i (c: their x, y, z,
  // r columns after the drift; h0, h1: their floor histories): the floor law
  // of contact/pair_law.hpp on four lanes, so the same values: the grains on the
  // floor are contiguous on a spatially sorted bed (cells by z first), and
  // four scalar calls per group each saved and restored the pass's registers.
  __attribute__((target("avx2"), always_inline)) void floor4(std::size_t i, const __m256d* c, int touching, int held,
                                                             __m256d h0, __m256d h1, double* fh, double /*dt: law.h*/) const {
    const __m256d delta = _mm256_sub_pd(c[3], _mm256_sub_pd(c[2], fz0));
    __m256d v[4];  // vx, vy, vz, ux after the kick
    rows(_mm256_load_pd(&mot[i].vx), _mm256_load_pd(&mot[i + 1].vx), _mm256_load_pd(&mot[i + 2].vx),
         _mm256_load_pd(&mot[i + 3].vx), v);
    const __m256d uy = _mm256_setr_pd(mot[i].uy, mot[i + 1].uy, mot[i + 2].uy, mot[i + 3].uy);
    // the floor law (contact/pair_law.hpp) on four lanes
    const __m256d h0x = _mm256_permute4x64_pd(_mm256_unpacklo_pd(h0, h1), 0xd8);
    const __m256d h0y = _mm256_permute4x64_pd(_mm256_unpackhi_pd(h0, h1), 0xd8);
    using V = lanes::Lanes4;
    V hx{h0x}, hy{h0y}, fn, tx, ty;
    law.floor_3d(V{delta}, V{v[0]}, V{v[1]}, V{v[2]}, V{v[3]}, V{uy}, hx, hy, lanes::Mask4{_mm256_cmp_pd(delta, zero, _CMP_GT_OQ)}, fn, tx, ty);
    const __m256d nhx = hx.v, nhy = hy.v;
    // the loads (gravity, stored by grain(), plus the floor force) and the histories
    alignas(32) double Tx[4], Ty[4], Fn[4], Hx[4], Hy[4];
    _mm256_store_pd(Tx, tx.v); _mm256_store_pd(Ty, ty.v); _mm256_store_pd(Fn, fn.v);
    _mm256_store_pd(Hx, nhx); _mm256_store_pd(Hy, nhy);
    for (int q = 0; q < 4; ++q) {
      double* xi = fh + 2 * (i + q);
      if ((touching >> q) & 1) {
        Load& l = load[i + q];
        l.fx += Tx[q]; l.fy += Ty[q]; l.fz += Fn[q];
        l.mx = 0.0 + Ty[q]; l.my = 0.0 - Tx[q];  // (m = F_t x n, n = +z, from 0 as body_and_floor)
        xi[0] = Hx[q]; xi[1] = Hy[q];
      } else if ((held >> (2 * q)) & 3) {
        xi[0] = 0.0; xi[1] = 0.0;
      }
    }
  }
  // The largest displacements of the groups so far, with those of `tail`.
  __attribute__((target("avx2"), always_inline)) Moved result(Moved tail) const {
    alignas(32) double a[4], b[4], v[4], w[4];
    _mm256_store_pd(a, amax);
    _mm256_store_pd(b, bmax);
    _mm256_store_pd(v, vabs);
    _mm256_store_pd(w, vsum);
    for (int q = 0; q < 4; ++q) tail.take({a[q], b[q]});
    tail.speed = std::max(tail.speed, speed_bound(v, w, 4));
    return tail;
  }
};

// The kick-drift of eight mobile grains at a time, with AVX-512 (the same
// CPU test as the AVX-512 contact passes, EngineOptions::avx512_kick): KickDrift4's
// operations lane for lane, so the same values (test
// every_engine_form_follows_the_reference_pass). Faster than KickDrift4 where it
// follows the fused contact pass (no faster as a pass of its own, whose
// records stream from L3). Each grain's Motion and Load
// rows are one 64-byte register each (the lanes that do not change masked
// off instead of blended), and the eight position rows are transposed once
// for the displacement checks and the floor test. The floor contacts go
// through KickDrift4::floor4, four grains at a time, and a group with a fixed
// grain through KickDrift4 (and its scalar form).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
template <bool Is3D>
struct KickDrift8 {
  KickDrift4<Is3D> k4;
  // Motion lanes that change ((vx, vy, vz, ux, uy, uz); quasi-2D: vx, vz,
  // uy), position lanes that drift ((x, y, z); x, z) and that wrap ((x, y); x)
  static constexpr __mmask8 moving = Is3D ? 0x3f : 0x15, drifting = Is3D ? 0x7 : 0x5, wrapping = Is3D ? 0x3 : 0x1;
  __m512d hdt, grow, L, hL, W, hW, fz0, amax, bmax;
  // Groups with Check = false: the largest |v_x|, |v_y|, |v_z| (lanes 0-2)
  // and the sum of the Motion rows (a NaN in any lane stays; vrangepd would
  // drop it).
  __m512d vabs, vsum;
  __m256d dt4, Lrow;
  __m512i kick_lanes;

  SEDRANS_AVX512 KickDrift8(Particles& p, const Domain& dom, const ContactModel& m, const NeighborList& l,
                            double dt)
      : k4(p, dom, m, l, dt) {
    const double Lx = dom.length_x, Wy = Is3D ? dom.width_y : 0.0;
    hdt = _mm512_set1_pd(0.5 * dt);
    grow = _mm512_setr_pd(dom.gravity.x, Is3D ? dom.gravity.y : 0.0, dom.gravity.z, 0, 0, 0, 0, 0);
    L = _mm512_set1_pd(Lx); hL = _mm512_set1_pd(0.5 * Lx);
    W = _mm512_set1_pd(Wy); hW = _mm512_set1_pd(0.5 * Wy);
    fz0 = _mm512_set1_pd(k4.floor ? *dom.floor_z : 0.0);
    amax = _mm512_setzero_pd();
    bmax = _mm512_setzero_pd();
    vabs = _mm512_setzero_pd();
    vsum = _mm512_setzero_pd();
    dt4 = _mm256_set1_pd(dt);
    Lrow = _mm256_setr_pd(Lx, Wy, 0.0, 0.0);
    kick_lanes = _mm512_setr_epi64(6, 6, 6, 7, 7, 7, 6, 7);  // (1/m, 1/m, 1/m, r^2/I, r^2/I, r^2/I, -, -)
  }
  // KickDrift4::grain on one 64-byte row: v += dt/2 f (1/m), u += dt/2 m
  // (r^2/I) (twice if Pending), x += dt v, the wrap x - L where x >= L and
  // x - (-L) (= x + L to the last bit) where x < 0; returns the position row.
  template <bool Pending, bool Check>
  SEDRANS_AVX512 __m256d grain(std::size_t i) {
    Motion& mo = k4.mot[i];
    __m512d m = _mm512_load_pd(&mo.vx);
    const __m512d k = _mm512_mul_pd(_mm512_mul_pd(hdt, _mm512_load_pd(&k4.load[i].fx)),
                                    _mm512_permutexvar_pd(kick_lanes, m));
    if constexpr (Pending) m = _mm512_mask_add_pd(m, moving, m, k);
    m = _mm512_mask_add_pd(m, moving, m, k);
    _mm512_store_pd(&mo.vx, m);
    if constexpr (!Check) {
      vabs = _mm512_range_pd(vabs, m, 0x0b);  // (0x0b: the larger magnitude, sign cleared)
      vsum = _mm512_add_pd(vsum, m);
    }
    __m256d x = _mm256_load_pd(&k4.pos[i].x);
    x = _mm256_mask_add_pd(x, drifting, x, _mm256_mul_pd(dt4, _mm512_castpd512_pd256(m)));
    x = _mm256_mask_sub_pd(x, _mm256_mask_cmp_pd_mask(wrapping, x, Lrow, _CMP_GE_OQ), x, Lrow);
    x = _mm256_mask_add_pd(x, _mm256_mask_cmp_pd_mask(wrapping, x, _mm256_setzero_pd(), _CMP_LT_OQ), x, Lrow);
    _mm256_store_pd(&k4.pos[i].x, x);
    _mm512_store_pd(&k4.load[i].fx, _mm512_mul_pd(_mm512_set1_pd(k4.mass[i]), grow));  // (torques and pads +0)
    return x;
  }
  // moved4 on eight lanes.
  SEDRANS_AVX512 __m512d moved8(const __m512d* c, const double* X, const double* Y, const double* Z,
                                const double* inv) const {
    const __m512d dx = min_image8(_mm512_sub_pd(c[0], _mm512_loadu_pd(X)), L, hL);
    const __m512d dz = _mm512_sub_pd(c[2], _mm512_loadu_pd(Z));
    __m512d d2 = _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dz, dz));
    if constexpr (Is3D) {
      const __m512d dy = min_image8(_mm512_sub_pd(c[1], _mm512_loadu_pd(Y)), W, hW);
      d2 = _mm512_add_pd(d2, _mm512_mul_pd(dy, dy));
    }
    const __m512d r = _mm512_mul_pd(d2, _mm512_loadu_pd(inv));
    return _mm512_mask_mov_pd(r, _mm512_cmp_pd_mask(r, r, _CMP_UNORD_Q), _mm512_set1_pd(HUGE_VAL));
  }
  // The eight mobile grains from i (KickDrift4::group's steps). Check =
  // false: their displacements since the inner build are not computed, only
  // their speeds noted (System::run_fused bounds the displacements with them).
  template <bool Pending, bool Outer, bool Check = true>
  SEDRANS_AVX512 void group(std::size_t i, Particles& p, const Domain& dom, const ContactModel& model, double* fh,
                            double dt) {
    __m256d P[8];
    for (int q = 0; q < 8; ++q) P[q] = grain<Pending, Check>(i + q);
    __m512d z[4], c[4];  // c: x, y, z, r of the eight grains
    for (int q = 0; q < 4; ++q) z[q] = _mm512_insertf64x4(_mm512_castpd256_pd512(P[q]), P[q + 4], 1);
    columns8(z, c);
    const KickDrift4<Is3D>& f = k4;
    if constexpr (Check) bmax = _mm512_max_pd(moved8(c, f.xi0 + i, f.yi0 + i, f.zi0 + i, f.iq2 + i), bmax);
    if constexpr (Outer) amax = _mm512_max_pd(moved8(c, f.x0 + i, f.y0 + i, f.z0 + i, f.is2 + i), amax);
    if (!f.floor) return;
    const __m512d zero = _mm512_setzero_pd();
    const unsigned touching =
        _mm512_cmp_pd_mask(_mm512_sub_pd(c[3], _mm512_sub_pd(c[2], fz0)), zero, _CMP_GT_OQ);
    const __m512d h0 = _mm512_loadu_pd(fh + 2 * i), h1 = _mm512_loadu_pd(fh + 2 * i + 8);
    const unsigned held = _mm512_cmp_pd_mask(h0, zero, _CMP_NEQ_UQ) |
                          unsigned{_mm512_cmp_pd_mask(h1, zero, _CMP_NEQ_UQ)} << 8;
    if ((touching | held) == 0) return;
    for (int half = 0; half < 2; ++half) {
      const int t = (touching >> (4 * half)) & 0xf, hd = (held >> (8 * half)) & 0xff;
      if ((t | hd) == 0) continue;
      const std::size_t i4 = i + 4 * half;
      if constexpr (Is3D) {
        __m256d c4[4];
        for (int k = 0; k < 4; ++k) c4[k] = half ? _mm512_extractf64x4_pd(c[k], 1) : _mm512_castpd512_pd256(c[k]);
        const __m512d h = half ? h1 : h0;
        f.floor4(i4, c4, t, hd, _mm512_castpd512_pd256(h), _mm512_extractf64x4_pd(h, 1), fh, dt);
      } else {
        for (int q = 0; q < 4; ++q)
          if (((t >> q) & 1) || ((hd >> (2 * q)) & 3)) body_and_floor<Is3D>(p, dom, model, fh, dt, i4 + q);
      }
    }
  }
  // The largest displacements of the groups so far (both widths), with those of `tail`.
  SEDRANS_AVX512 Moved result(Moved tail) const {
    alignas(64) double a[8], b[8], v[8], w[8];
    _mm512_store_pd(a, amax);
    _mm512_store_pd(b, bmax);
    _mm512_store_pd(v, vabs);
    _mm512_store_pd(w, vsum);
    for (int q = 0; q < 8; ++q) tail.take({a[q], b[q]});
    tail.speed = std::max(tail.speed, speed_bound(v, w, 8));
    return k4.result(tail);
  }
};
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#endif

}  // namespace sedrans::dem::detail
