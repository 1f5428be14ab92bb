#include "dem/system.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#if defined(__x86_64__)
#include <immintrin.h>
#endif
#include <numeric>
#include <sstream>

#include "core/errors.hpp"

namespace sedrans::dem {
namespace {

// ---- grain-grain contacts over the half list --------------------------------
// Pair law (n from j to i, v_rel of i relative to j at the contact point):
//   v_rel = v_i - v_j - (r_i w_i + r_j w_j) x n,  v_n = v_rel.n,  v_t = v_rel - v_n n
//   F_n = NormalLinear::force(delta, v_n), F_t = TangentialSpring (history per pair)
//   F_i = F_n n + F_t = -F_j,   T_i = -r_i n x F_t,   T_j = -r_j n x F_t
// Quasi-2D: x-z plane, rotation about y, tangent t = (n_z, -n_x), (n x t)_y = 1,
// so v_t = (v_i - v_j).t - (r_i w_i + r_j w_j) and T_y = -r F_t for both grains.

// Where a thread's contact forces go: grains below `hi` straight into the
// load array (a thread owns the rows [lo, hi), and j > i, so no other thread
// writes there), grains from `hi` on into a small private spill buffer that
// is added after the loop (a spatially sorted list reaches only a few
// hundred grains past hi).
// x if keep, else +0, without a branch. About half the listed pairs touch,
// so a branch here mispredicts often; written as `x *= keep ? 1 : 0` the
// compiler still emitted one (seen in the profile of the quasi-2D loop).
inline double keep_or_zero(double x, bool keep) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  b &= -static_cast<std::uint64_t>(keep);
  std::memcpy(&x, &b, sizeof b);
  return x;
}

// Minimum image along a periodic axis of length L (hL = L/2), without a
// branch (SSE2 compare masks; the same result as if (d > hL) d -= L; else
// if (d < -hL) d += L).
inline double min_image(double d, double L, double hL) {
#if defined(__SSE2__)
  const __m128d v = _mm_set_sd(d), l = _mm_set_sd(L);
  const __m128d gt = _mm_cmpgt_sd(v, _mm_set_sd(hL)), lt = _mm_cmplt_sd(v, _mm_set_sd(-hL));
  return _mm_cvtsd_f64(_mm_add_sd(_mm_sub_sd(v, _mm_and_pd(gt, l)), _mm_and_pd(lt, l)));
#else
  if (d > hL) d -= L; else if (d < -hL) d += L;
  return d;
#endif
}

struct Sink {
  Load* main;
  std::size_t hi;
  Load* spill;
  Load& at(std::size_t k) const { return k < hi ? main[k] : spill[k - hi]; }
};

// ---- 3D contacts, batched: gather -> vector kernel -> scatter ------------------
// The form used on CPUs without AVX and when set_vector_gather_scatter(false)
// asks for it (on x86-64 with AVX the fused pass further down runs instead,
// with the same values). The pair law above, arranged so that the
// arithmetic runs over plain arrays of touching pairs, which the compiler
// vectorises (AVX-512 / AVX2 / SSE2 clones chosen at run time; no fused
// multiply-add, sedrans_dem is built with -ffp-contract=off, so every clone
// gives the same roundings). The walk over the inner list (in order) fills
// only the geometry of each walked pair and notes the open ones, whose
// history the flush clears; velocities and histories are gathered at the
// flush, for the touching pairs alone. Forces are summed in list order,
// whatever the batching.
constexpr int batch_size = 128;
struct alignas(64) Batch3 {
  double dx[batch_size], dy[batch_size], dz[batch_size], r2[batch_size], rs[batch_size];
  double ri[batch_size], rj[batch_size];
  double dvx[batch_size], dvy[batch_size], dvz[batch_size];
  double Wx[batch_size], Wy[batch_size], Wz[batch_size];
  double hx[batch_size], hy[batch_size], hz[batch_size];
  double Fx[batch_size], Fy[batch_size], Fz[batch_size];
  double cx[batch_size], cy[batch_size], cz[batch_size];
  std::uint32_t i[batch_size], j[batch_size], k[batch_size];
  std::uint32_t open[batch_size];
};

__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
void batch_kernel_3d(Batch3& b, int n, const NormalLinear nl, const TangentialSpring tl, double h) {
  for (int q = 0; q < n; ++q) {
    const double r = std::sqrt(b.r2[q]), inv = 1.0 / r;
    const double nx = b.dx[q] * inv, ny = b.dy[q] * inv, nz = b.dz[q] * inv;
    const double delta = b.rs[q] - r;
    const double Wx = b.Wx[q], Wy = b.Wy[q], Wz = b.Wz[q];
    const double vrx = b.dvx[q] - (Wy * nz - Wz * ny);
    const double vry = b.dvy[q] - (Wz * nx - Wx * nz);
    const double vrz = b.dvz[q] - (Wx * ny - Wy * nx);
    const double vn = vrx * nx + vry * ny + vrz * nz;
    const double vtx = vrx - vn * nx, vty = vry - vn * ny, vtz = vrz - vn * nz;
    const double fn = nl.force(delta, vn);
    double hx = b.hx[q], hy = b.hy[q], hz = b.hz[q], ftx, fty, ftz;
    tl.force_3d(hx, hy, hz, nx, ny, nz, vtx, vty, vtz, h, std::abs(fn), ftx, fty, ftz);
    b.hx[q] = hx; b.hy[q] = hy; b.hz[q] = hz;
    b.Fx[q] = fn * nx + ftx; b.Fy[q] = fn * ny + fty; b.Fz[q] = fn * nz + ftz;
    b.cx[q] = ny * ftz - nz * fty;
    b.cy[q] = nz * ftx - nx * ftz;
    b.cz[q] = nx * fty - ny * ftx;
  }
}

// Gather of the n touching pairs: relative velocity, r_i w_i + r_j w_j and the
// history of each touching pair into the batch.
inline void gather_3d(Batch3& b, int n, const Motion* mot, const double* hist) {
  for (int q = 0; q < n; ++q) {
    const Motion& mi = mot[b.i[q]];
    const Motion& mj = mot[b.j[q]];
    const double ri = b.ri[q], rj = b.rj[q];
    b.dvx[q] = mi.vx - mj.vx; b.dvy[q] = mi.vy - mj.vy; b.dvz[q] = mi.vz - mj.vz;
    b.Wx[q] = ri * mi.wx + rj * mj.wx;
    b.Wy[q] = ri * mi.wy + rj * mj.wy;
    b.Wz[q] = ri * mi.wz + rj * mj.wz;
    const double* hk = hist + 3 * b.k[q];
    b.hx[q] = hk[0]; b.hy[q] = hk[1]; b.hz[q] = hk[2];
  }
}

// Scatter of the n touching pairs: histories back, F and the torques into the
// loads of i and j, pair after pair (the order of the sums is the list order).
// Written so that -r c is formed first and then added: the same roundings as
// the fused pass (pairs4_3d), so both give bit-identical loads.
inline void scatter_3d(const Batch3& b, int n, double* hist, const Sink& acc) {
  for (int q = 0; q < n; ++q) {
    const std::uint32_t i = b.i[q], j = b.j[q], k = b.k[q];
    double* hk = hist + 3 * k;
    hk[0] = b.hx[q]; hk[1] = b.hy[q]; hk[2] = b.hz[q];
    const double ri = b.ri[q], rj = b.rj[q];
    Load& li = acc.main[i];
    Load& lj = acc.at(j);
    li.fx += b.Fx[q]; li.fy += b.Fy[q]; li.fz += b.Fz[q];
    li.tx += -ri * b.cx[q]; li.ty += -ri * b.cy[q]; li.tz += -ri * b.cz[q];
    lj.fx += -b.Fx[q]; lj.fy += -b.Fy[q]; lj.fz += -b.Fz[q];
    lj.tx += -rj * b.cx[q]; lj.ty += -rj * b.cy[q]; lj.tz += -rj * b.cz[q];
  }
}

#if defined(__x86_64__)
// ---- AVX helpers of the fused passes below ----
// four columns (a, b, c, d) -> four rows (a_p, b_p, c_p, d_p)
__attribute__((target("avx"), always_inline)) inline void rows(__m256d a, __m256d bb, __m256d c, __m256d d,
                                                                __m256d* r) {
  const __m256d t0 = _mm256_unpacklo_pd(a, bb), t1 = _mm256_unpackhi_pd(a, bb);
  const __m256d t2 = _mm256_unpacklo_pd(c, d), t3 = _mm256_unpackhi_pd(c, d);
  r[0] = _mm256_permute2f128_pd(t0, t2, 0x20);
  r[1] = _mm256_permute2f128_pd(t1, t3, 0x20);
  r[2] = _mm256_permute2f128_pd(t0, t2, 0x31);
  r[3] = _mm256_permute2f128_pd(t1, t3, 0x31);
}
// two columns (y, z) -> four pairs (y_p, z_p)
__attribute__((target("avx"), always_inline)) inline void halves(__m256d y, __m256d z, __m128d* h) {
  const __m256d u0 = _mm256_unpacklo_pd(y, z), u1 = _mm256_unpackhi_pd(y, z);
  h[0] = _mm256_castpd256_pd128(u0);
  h[1] = _mm256_castpd256_pd128(u1);
  h[2] = _mm256_extractf128_pd(u0, 1);
  h[3] = _mm256_extractf128_pd(u1, 1);
}

// blend(a, b, m): b in the lanes where m is set, else a: one vblendvpd.
// (Written with _mm256_blendv_pd, GCC 12 turned some of these selects into
// a branch per lane, seen in the profile of the fused 3D pass.)
__attribute__((target("avx"), always_inline)) inline __m256d blend(__m256d a, __m256d b, __m256d m) {
  __m256d r;
  asm("vblendvpd %3, %2, %1, %0" : "=x"(r) : "x"(a), "x"(b), "x"(m));
  return r;
}

// ---- contacts, fused: four inner entries at a time in AVX registers -------
// The walk, gather, pair law and scatter of the batched pass above in one
// loop over the inner entries (in list order, across rows: irow gives each
// entry's i; the histories in inner order, NeighborList::ihist), with no
// round trip of the pair values through a batch in memory. All four lanes
// run the pair law; only the touching ones are added to the loads, and an
// open pair's history is written as zero. The arithmetic is the scalar pair
// law's, operation for operation (no fused multiply-add: sedrans_dem is
// built with -ffp-contract=off), and the touching pairs are added in list
// order, so the loads and histories are bit-identical to the batched pass
// (test vector_and_scalar_gather_scatter_agree). Peer scene, fastest of 3 x
// 15 blocks: 68.5 ns with the batched pass (FMA then allowed), 52.8 fused.
struct PairLaw4 {
  __m256d L, hL, W, hW, k, gamma, nkt, gt, mu, ik, kt, h;
};

__attribute__((target("avx"), always_inline)) inline __m256d min_image4(__m256d d, __m256d L, __m256d hL) {
  const __m256d gt = _mm256_cmp_pd(d, hL, _CMP_GT_OQ);
  const __m256d lt = _mm256_cmp_pd(d, _mm256_sub_pd(_mm256_setzero_pd(), hL), _CMP_LT_OQ);
  return _mm256_add_pd(_mm256_sub_pd(d, _mm256_and_pd(gt, L)), _mm256_and_pd(lt, L));
}

// Positions and radii of the four grains I[0..3] -> columns x, y, z, r.
__attribute__((target("avx"), always_inline)) inline void pos_columns(const PosRad* pos, const std::uint32_t* I,
                                                                       __m256d* c) {
  rows(_mm256_load_pd(&pos[I[0]].x), _mm256_load_pd(&pos[I[1]].x), _mm256_load_pd(&pos[I[2]].x),
       _mm256_load_pd(&pos[I[3]].x), c);
}
// The four grains' Motion records (into g) and their (vx, vy, vz, wx) rows -> columns.
__attribute__((target("avx"), always_inline)) inline void vel_columns(const Motion* mot, const std::uint32_t* I,
                                                                       const Motion** g, __m256d* c) {
  for (int p = 0; p < 4; ++p) g[p] = mot + I[p];
  rows(_mm256_load_pd(&g[0]->vx), _mm256_load_pd(&g[1]->vx), _mm256_load_pd(&g[2]->vx), _mm256_load_pd(&g[3]->vx), c);
}

// The four lanes' contributions to the loads of their grains, in lane
// order, for the lanes set in tm: (fx, fy, fz, tx) += fi[p], (ty, tz) += ti[p]
// for grain ii[p], fj / tj for grain jj[p]; one 256-bit and one 128-bit
// read-modify-write each.
__attribute__((target("avx"), always_inline)) inline void add_loads(const Sink& acc, const std::uint32_t* ii,
                                                                     const std::uint32_t* jj, int tm,
                                                                     const __m256d* fi, const __m128d* ti,
                                                                     const __m256d* fj, const __m128d* tj) {
  for (int p = 0; p < 4; ++p) {
    if (!((tm >> p) & 1)) continue;
    Load& li = acc.main[ii[p]];
    _mm256_store_pd(&li.fx, _mm256_add_pd(_mm256_load_pd(&li.fx), fi[p]));
    _mm_store_pd(&li.ty, _mm_add_pd(_mm_load_pd(&li.ty), ti[p]));
    Load& lj = acc.at(jj[p]);
    _mm256_store_pd(&lj.fx, _mm256_add_pd(_mm256_load_pd(&lj.fx), fj[p]));
    _mm_store_pd(&lj.ty, _mm_add_pd(_mm_load_pd(&lj.ty), tj[p]));
  }
}

// (wy, wz) of four grains -> columns wy, wz
__attribute__((target("avx"), always_inline)) inline void wyz_columns(const Motion* const* g, __m256d& wy,
                                                                       __m256d& wz) {
  const __m256d lo = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_load_pd(&g[0]->wy)), _mm_load_pd(&g[2]->wy), 1);
  const __m256d hi = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_load_pd(&g[1]->wy)), _mm_load_pd(&g[3]->wy), 1);
  wy = _mm256_unpacklo_pd(lo, hi);
  wz = _mm256_unpackhi_pd(lo, hi);
}

// The history after the step: x where sticking, -(t + gamma_t v)/k_t where sliding.
__attribute__((target("avx"), always_inline)) inline __m256d slid_history(__m256d t, __m256d v, __m256d x,
                                                                           __m256d slide, const PairLaw4& c) {
  const __m256d s = _mm256_xor_pd(_mm256_set1_pd(-0.0), _mm256_add_pd(t, _mm256_mul_pd(c.gt, v)));
  return blend(x, _mm256_mul_pd(s, c.ik), slide);
}

// Histories of four consecutive inner entries (12 doubles at h, in inner
// order) -> columns x, y, z, and back.
__attribute__((target("avx"), always_inline)) inline void hist_columns(const double* h, __m256d* c) {
  const __m256d A = _mm256_loadu_pd(h), B = _mm256_loadu_pd(h + 4), C = _mm256_loadu_pd(h + 8);
  // A = (x0 y0 z0 x1), B = (y1 z1 x2 y2), C = (z2 x3 y3 z3)
  const __m256d AC = _mm256_permute2f128_pd(A, C, 0x21);  // (z0 x1 z2 x3)
  const __m256d U = _mm256_blend_pd(A, B, 0xc);           // (x0 y0 x2 y2)
  const __m256d V = _mm256_blend_pd(B, C, 0xc);           // (y1 z1 y3 z3)
  c[0] = _mm256_shuffle_pd(U, AC, 0xa);
  c[1] = _mm256_shuffle_pd(U, V, 0x5);
  c[2] = _mm256_shuffle_pd(AC, V, 0xa);
}
__attribute__((target("avx"), always_inline)) inline void store_hist_columns(double* h, __m256d x, __m256d y,
                                                                              __m256d z) {
  const __m256d U = _mm256_shuffle_pd(x, y, 0x0);   // (x0 y0 x2 y2)
  const __m256d V = _mm256_shuffle_pd(y, z, 0xf);   // (y1 z1 y3 z3)
  const __m256d AC = _mm256_shuffle_pd(z, x, 0xa);  // (z0 x1 z2 x3)
  _mm256_storeu_pd(h, _mm256_permute2f128_pd(U, AC, 0x20));
  _mm256_storeu_pd(h + 4, _mm256_blend_pd(V, U, 0xc));
  _mm256_storeu_pd(h + 8, _mm256_permute2f128_pd(AC, V, 0x31));
}

// G groups of four entries (G = 1 or 2), e = 4 g + p: row ii[e], neighbour
// jj[e], history at hist + 3 e (in inner order). Lanes whose bit is clear in
// valid[g] are padding (indices of a valid entry, nothing written). Full:
// every lane valid, the histories read and written as one block. With G = 2
// the two groups' operations alternate statement by statement, so that the
// long dependency chain of one (sqrt, division, ...) overlaps the other's
// (60.2 -> 52.8 ns on the peer scene; G = 3 spilled registers: 53.7 against
// 46.5).
#define SEDRANS_EACH for (int g = 0; g < G; ++g)
template <int G, bool Full>
__attribute__((target("avx"), always_inline)) inline void pairs4_3d(const PosRad* pos, const Motion* mot,
                                                                     double* hist, const Sink& sink,
                                                                     const std::uint32_t* ii, const std::uint32_t* jj,
                                                                     const int* valid, const PairLaw4& c,
                                                                     double* dummy_h) {
  const Sink acc = sink;  // (a local copy: the stores to the loads cannot change it)
  const __m256d zero = _mm256_setzero_pd(), sign = _mm256_set1_pd(-0.0), one = _mm256_set1_pd(1.0);
  __m256d a[G][4], b[G][4], dx[G], dy[G], dz[G], r2[G], rs[G], touch[G];
  int tm[G], any = 0;
  double* hk[G][4];
  SEDRANS_EACH {
    pos_columns(pos, ii + 4 * g, a[g]);
    pos_columns(pos, jj + 4 * g, b[g]);
  }
  SEDRANS_EACH dx[g] = min_image4(_mm256_sub_pd(a[g][0], b[g][0]), c.L, c.hL);
  SEDRANS_EACH dy[g] = min_image4(_mm256_sub_pd(a[g][1], b[g][1]), c.W, c.hW);
  SEDRANS_EACH dz[g] = _mm256_sub_pd(a[g][2], b[g][2]);
  SEDRANS_EACH r2[g] = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx[g], dx[g]), _mm256_mul_pd(dy[g], dy[g])),
                                     _mm256_mul_pd(dz[g], dz[g]));
  SEDRANS_EACH rs[g] = _mm256_add_pd(a[g][3], b[g][3]);
  SEDRANS_EACH touch[g] = _mm256_cmp_pd(r2[g], _mm256_mul_pd(rs[g], rs[g]), _CMP_LT_OQ);
  SEDRANS_EACH {
    tm[g] = _mm256_movemask_pd(touch[g]) & valid[g];
    any |= tm[g];
    if constexpr (!Full)
      for (int p = 0; p < 4; ++p) hk[g][p] = (valid[g] >> p) & 1 ? hist + 3 * (4 * g + p) : dummy_h;
  }
  if (any == 0) {  // all open: clear their histories
    if constexpr (Full) {
      SEDRANS_EACH for (int q = 0; q < 3; ++q) _mm256_storeu_pd(hist + 12 * g + 4 * q, zero);
    } else {
      SEDRANS_EACH for (int p = 0; p < 4; ++p) { _mm_storeu_pd(hk[g][p], _mm_setzero_pd()); hk[g][p][2] = 0.0; }
    }
    return;
  }
  // velocities: rows (vx, vy, vz, wx) and (wy, wz) of each grain -> columns
  __m256d dvx[G], dvy[G], dvz[G], Wx[G], Wy[G], Wz[G], hc[G][4];
  SEDRANS_EACH {
    __m256d vi[4], vj[4], wyi, wzi, wyj, wzj;
    const Motion* mi[4];
    const Motion* mj[4];
    vel_columns(mot, ii + 4 * g, mi, vi);
    vel_columns(mot, jj + 4 * g, mj, vj);
    wyz_columns(mi, wyi, wzi);
    wyz_columns(mj, wyj, wzj);
    const __m256d ri = a[g][3], rj = b[g][3];
    dvx[g] = _mm256_sub_pd(vi[0], vj[0]);
    dvy[g] = _mm256_sub_pd(vi[1], vj[1]);
    dvz[g] = _mm256_sub_pd(vi[2], vj[2]);
    Wx[g] = _mm256_add_pd(_mm256_mul_pd(ri, vi[3]), _mm256_mul_pd(rj, vj[3]));
    Wy[g] = _mm256_add_pd(_mm256_mul_pd(ri, wyi), _mm256_mul_pd(rj, wyj));
    Wz[g] = _mm256_add_pd(_mm256_mul_pd(ri, wzi), _mm256_mul_pd(rj, wzj));
    // histories: (hx, hy, hz) of each pair -> columns
    if constexpr (Full) {
      hist_columns(hist + 12 * g, hc[g]);
    } else {
      const __m256i m3 = _mm256_set_epi64x(0, -1, -1, -1);
      rows(_mm256_maskload_pd(hk[g][0], m3), _mm256_maskload_pd(hk[g][1], m3), _mm256_maskload_pd(hk[g][2], m3),
           _mm256_maskload_pd(hk[g][3], m3), hc[g]);
    }
  }
  // the pair law (batch_kernel_3d, NormalLinear::force, TangentialSpring::force_3d)
  __m256d r[G], nx[G], ny[G], nz[G], vrx[G], vry[G], vrz[G], vn[G], vtx[G], vty[G], vtz[G], fn[G];
  __m256d xn[G], x[G], y[G], z[G], tx[G], ty[G], tz[G], f2[G], fmax[G], slide[G];
  SEDRANS_EACH r[g] = _mm256_sqrt_pd(r2[g]);
  SEDRANS_EACH r2[g] = _mm256_div_pd(one, r[g]);  // (now 1/r)
  SEDRANS_EACH nx[g] = _mm256_mul_pd(dx[g], r2[g]);
  SEDRANS_EACH ny[g] = _mm256_mul_pd(dy[g], r2[g]);
  SEDRANS_EACH nz[g] = _mm256_mul_pd(dz[g], r2[g]);
  SEDRANS_EACH vrx[g] = _mm256_sub_pd(dvx[g], _mm256_sub_pd(_mm256_mul_pd(Wy[g], nz[g]), _mm256_mul_pd(Wz[g], ny[g])));
  SEDRANS_EACH vry[g] = _mm256_sub_pd(dvy[g], _mm256_sub_pd(_mm256_mul_pd(Wz[g], nx[g]), _mm256_mul_pd(Wx[g], nz[g])));
  SEDRANS_EACH vrz[g] = _mm256_sub_pd(dvz[g], _mm256_sub_pd(_mm256_mul_pd(Wx[g], ny[g]), _mm256_mul_pd(Wy[g], nx[g])));
  SEDRANS_EACH vn[g] = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(vrx[g], nx[g]), _mm256_mul_pd(vry[g], ny[g])),
                                     _mm256_mul_pd(vrz[g], nz[g]));
  SEDRANS_EACH vtx[g] = _mm256_sub_pd(vrx[g], _mm256_mul_pd(vn[g], nx[g]));
  SEDRANS_EACH vty[g] = _mm256_sub_pd(vry[g], _mm256_mul_pd(vn[g], ny[g]));
  SEDRANS_EACH vtz[g] = _mm256_sub_pd(vrz[g], _mm256_mul_pd(vn[g], nz[g]));
  SEDRANS_EACH fn[g] = _mm256_sub_pd(_mm256_mul_pd(c.k, _mm256_sub_pd(rs[g], r[g])), _mm256_mul_pd(c.gamma, vn[g]));
  SEDRANS_EACH xn[g] = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(hc[g][0], nx[g]), _mm256_mul_pd(hc[g][1], ny[g])),
                                     _mm256_mul_pd(hc[g][2], nz[g]));
  SEDRANS_EACH x[g] = _mm256_add_pd(_mm256_sub_pd(hc[g][0], _mm256_mul_pd(xn[g], nx[g])), _mm256_mul_pd(vtx[g], c.h));
  SEDRANS_EACH y[g] = _mm256_add_pd(_mm256_sub_pd(hc[g][1], _mm256_mul_pd(xn[g], ny[g])), _mm256_mul_pd(vty[g], c.h));
  SEDRANS_EACH z[g] = _mm256_add_pd(_mm256_sub_pd(hc[g][2], _mm256_mul_pd(xn[g], nz[g])), _mm256_mul_pd(vtz[g], c.h));
  SEDRANS_EACH tx[g] = _mm256_sub_pd(_mm256_mul_pd(c.nkt, x[g]), _mm256_mul_pd(c.gt, vtx[g]));
  SEDRANS_EACH ty[g] = _mm256_sub_pd(_mm256_mul_pd(c.nkt, y[g]), _mm256_mul_pd(c.gt, vty[g]));
  SEDRANS_EACH tz[g] = _mm256_sub_pd(_mm256_mul_pd(c.nkt, z[g]), _mm256_mul_pd(c.gt, vtz[g]));
  SEDRANS_EACH f2[g] = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(tx[g], tx[g]), _mm256_mul_pd(ty[g], ty[g])),
                                     _mm256_mul_pd(tz[g], tz[g]));
  SEDRANS_EACH fmax[g] = _mm256_mul_pd(c.mu, _mm256_andnot_pd(sign, fn[g]));
  SEDRANS_EACH slide[g] = _mm256_cmp_pd(f2[g], _mm256_mul_pd(fmax[g], fmax[g]), _CMP_GT_OQ);
  // Most contacts stick (95 % on the peer scene): the sqrt and division only
  // when a touching lane slides (the other lanes are discarded).
  SEDRANS_EACH if (_mm256_movemask_pd(_mm256_and_pd(slide[g], touch[g]))) {
    const __m256d s = blend(one, _mm256_div_pd(fmax[g], _mm256_sqrt_pd(f2[g])), slide[g]);
    tx[g] = _mm256_mul_pd(tx[g], s); ty[g] = _mm256_mul_pd(ty[g], s); tz[g] = _mm256_mul_pd(tz[g], s);
    // the history after the step: (x, y, z) if sticking, -(t + gamma_t v)/k_t if sliding
    x[g] = slid_history(tx[g], vtx[g], x[g], slide[g], c);
    y[g] = slid_history(ty[g], vty[g], y[g], slide[g], c);
    z[g] = slid_history(tz[g], vtz[g], z[g], slide[g], c);
  }
  // scatter, pair after pair (scatter_3d's operations and order); open pairs
  // (valid, not touching) get history 0
  SEDRANS_EACH {
    const __m256d hx = _mm256_and_pd(x[g], touch[g]);
    const __m256d hy = _mm256_and_pd(y[g], touch[g]);
    const __m256d hz = _mm256_and_pd(z[g], touch[g]);
    const __m256d Fx = _mm256_add_pd(_mm256_mul_pd(fn[g], nx[g]), tx[g]);
    const __m256d Fy = _mm256_add_pd(_mm256_mul_pd(fn[g], ny[g]), ty[g]);
    const __m256d Fz = _mm256_add_pd(_mm256_mul_pd(fn[g], nz[g]), tz[g]);
    const __m256d cx = _mm256_sub_pd(_mm256_mul_pd(ny[g], tz[g]), _mm256_mul_pd(nz[g], ty[g]));
    const __m256d cy = _mm256_sub_pd(_mm256_mul_pd(nz[g], tx[g]), _mm256_mul_pd(nx[g], tz[g]));
    const __m256d cz = _mm256_sub_pd(_mm256_mul_pd(nx[g], ty[g]), _mm256_mul_pd(ny[g], tx[g]));
    const __m256d nri = _mm256_xor_pd(sign, a[g][3]), nrj = _mm256_xor_pd(sign, b[g][3]);
    __m256d ri4[4], rj4[4], hr[4];
    __m128d ti2[4], tj2[4];
    rows(Fx, Fy, Fz, _mm256_mul_pd(nri, cx), ri4);
    halves(_mm256_mul_pd(nri, cy), _mm256_mul_pd(nri, cz), ti2);
    rows(_mm256_xor_pd(sign, Fx), _mm256_xor_pd(sign, Fy), _mm256_xor_pd(sign, Fz), _mm256_mul_pd(nrj, cx), rj4);
    halves(_mm256_mul_pd(nrj, cy), _mm256_mul_pd(nrj, cz), tj2);
    if constexpr (Full) {
      store_hist_columns(hist + 12 * g, hx, hy, hz);
    } else {
      rows(hx, hy, hz, zero, hr);
      for (int p = 0; p < 4; ++p) {
        _mm_storeu_pd(hk[g][p], _mm256_castpd256_pd128(hr[p]));
        _mm_store_sd(hk[g][p] + 2, _mm256_extractf128_pd(hr[p], 1));
      }
    }
    add_loads(acc, ii + 4 * g, jj + 4 * g, tm[g], ri4, ti2, rj4, tj2);
  }
}
#undef SEDRANS_EACH

// ---- quasi-2D contacts, fused the same way (x-z plane, rotation about y) ----
// contact_rows_batched_2d's walk, pair law and flush, four and four inner
// entries in AVX registers; the same operations, so the same values.
#define SEDRANS_EACH for (int g = 0; g < G; ++g)
template <int G, bool Full>
__attribute__((target("avx"), always_inline)) inline void pairs4_2d(const PosRad* pos, const Motion* mot,
                                                                     double* hist, const Sink& sink,
                                                                     const std::uint32_t* ii, const std::uint32_t* jj,
                                                                     const int* valid, const PairLaw4& c,
                                                                     double* dummy_h) {
  const Sink acc = sink;  // (a local copy: the stores to the loads cannot change it)
  const __m256d zero = _mm256_setzero_pd(), sign = _mm256_set1_pd(-0.0), one = _mm256_set1_pd(1.0);
  __m256d a[G][4], b[G][4], dx[G], dz[G], r2[G], rs[G], touch[G];
  int tm[G], any = 0;
  double* hk[G][4];
  SEDRANS_EACH {
    pos_columns(pos, ii + 4 * g, a[g]);
    pos_columns(pos, jj + 4 * g, b[g]);
  }
  SEDRANS_EACH dx[g] = min_image4(_mm256_sub_pd(a[g][0], b[g][0]), c.L, c.hL);
  SEDRANS_EACH dz[g] = _mm256_sub_pd(a[g][2], b[g][2]);
  SEDRANS_EACH r2[g] = _mm256_add_pd(_mm256_mul_pd(dx[g], dx[g]), _mm256_mul_pd(dz[g], dz[g]));
  SEDRANS_EACH rs[g] = _mm256_add_pd(a[g][3], b[g][3]);
  SEDRANS_EACH touch[g] = _mm256_cmp_pd(r2[g], _mm256_mul_pd(rs[g], rs[g]), _CMP_LT_OQ);
  SEDRANS_EACH {
    tm[g] = _mm256_movemask_pd(touch[g]) & valid[g];
    any |= tm[g];
    if constexpr (!Full)
      for (int p = 0; p < 4; ++p) hk[g][p] = (valid[g] >> p) & 1 ? hist + (4 * g + p) : dummy_h;
  }
  if (any == 0) {  // all open: clear their histories
    if constexpr (Full) {
      SEDRANS_EACH _mm256_storeu_pd(hist + 4 * g, zero);
    } else {
      SEDRANS_EACH for (int p = 0; p < 4; ++p) *hk[g][p] = 0.0;
    }
    return;
  }
  __m256d dvx[G], dvz[G], Wy[G], hc[G];
  SEDRANS_EACH {
    __m256d vi[4], vj[4];
    const Motion* mi[4];
    const Motion* mj[4];
    vel_columns(mot, ii + 4 * g, mi, vi);
    vel_columns(mot, jj + 4 * g, mj, vj);
    const __m256d wyi = _mm256_setr_pd(mi[0]->wy, mi[1]->wy, mi[2]->wy, mi[3]->wy);
    const __m256d wyj = _mm256_setr_pd(mj[0]->wy, mj[1]->wy, mj[2]->wy, mj[3]->wy);
    dvx[g] = _mm256_sub_pd(vi[0], vj[0]);
    dvz[g] = _mm256_sub_pd(vi[2], vj[2]);
    Wy[g] = _mm256_add_pd(_mm256_mul_pd(a[g][3], wyi), _mm256_mul_pd(b[g][3], wyj));
    if constexpr (Full) hc[g] = _mm256_loadu_pd(hist + 4 * g);
    else hc[g] = _mm256_setr_pd(*hk[g][0], *hk[g][1], *hk[g][2], *hk[g][3]);
  }
  // the pair law (batch_kernel_2d, NormalLinear::force, TangentialSpring::force_2d)
  __m256d r[G], nx[G], nz[G], vn[G], vt[G], fn[G], x[G], ft[G], fmax[G], slide[G];
  SEDRANS_EACH r[g] = _mm256_sqrt_pd(r2[g]);
  SEDRANS_EACH r2[g] = _mm256_div_pd(one, r[g]);  // (now 1/r)
  SEDRANS_EACH nx[g] = _mm256_mul_pd(dx[g], r2[g]);
  SEDRANS_EACH nz[g] = _mm256_mul_pd(dz[g], r2[g]);
  SEDRANS_EACH vn[g] = _mm256_add_pd(_mm256_mul_pd(dvx[g], nx[g]), _mm256_mul_pd(dvz[g], nz[g]));
  SEDRANS_EACH vt[g] = _mm256_sub_pd(_mm256_sub_pd(_mm256_mul_pd(dvx[g], nz[g]), _mm256_mul_pd(dvz[g], nx[g])), Wy[g]);
  SEDRANS_EACH fn[g] = _mm256_sub_pd(_mm256_mul_pd(c.k, _mm256_sub_pd(rs[g], r[g])), _mm256_mul_pd(c.gamma, vn[g]));
  SEDRANS_EACH x[g] = _mm256_add_pd(hc[g], _mm256_mul_pd(vt[g], c.h));
  SEDRANS_EACH ft[g] = _mm256_sub_pd(_mm256_mul_pd(c.nkt, x[g]), _mm256_mul_pd(c.gt, vt[g]));
  SEDRANS_EACH fmax[g] = _mm256_mul_pd(c.mu, _mm256_andnot_pd(sign, fn[g]));
  SEDRANS_EACH slide[g] = _mm256_cmp_pd(_mm256_andnot_pd(sign, ft[g]), fmax[g], _CMP_GT_OQ);
  // sliding lanes: F_t = copysign(fmax, F_t), history -(F_t + gamma_t v_t)/k_t
  SEDRANS_EACH if (_mm256_movemask_pd(_mm256_and_pd(slide[g], touch[g]))) {
    const __m256d fc = _mm256_or_pd(_mm256_andnot_pd(sign, fmax[g]), _mm256_and_pd(sign, ft[g]));
    ft[g] = blend(ft[g], fc, slide[g]);
    const __m256d xs = _mm256_div_pd(_mm256_xor_pd(sign, _mm256_add_pd(fc, _mm256_mul_pd(c.gt, vt[g]))), c.kt);
    x[g] = blend(x[g], xs, slide[g]);
  }
  SEDRANS_EACH {
    const __m256d Fx = _mm256_add_pd(_mm256_mul_pd(fn[g], nx[g]), _mm256_mul_pd(ft[g], nz[g]));
    const __m256d Fz = _mm256_sub_pd(_mm256_mul_pd(fn[g], nz[g]), _mm256_mul_pd(ft[g], nx[g]));
    alignas(32) double h[4];
    if constexpr (Full) _mm256_storeu_pd(hist + 4 * g, _mm256_and_pd(x[g], touch[g]));  // open pairs: 0
    else _mm256_store_pd(h, _mm256_and_pd(x[g], touch[g]));
    if constexpr (!Full)
      for (int p = 0; p < 4; ++p) *hk[g][p] = h[p];
    // contact_rows_batched_2d: li.fx += Fx, li.fz += Fz, li.ty -= r_i F_t; lj.fx -= Fx, ... (a - b is
    // a + (-b), to the last bit): i adds (Fx, -0, Fz, -0), (-r_i F_t, -0); j adds (-Fx, -0, -Fz, -0), ...
    const __m256d nFx = _mm256_xor_pd(sign, Fx), nFz = _mm256_xor_pd(sign, Fz), nft = _mm256_xor_pd(sign, ft[g]);
    __m256d fi[4], fj[4];
    __m128d ti[4], tj[4];
    rows(Fx, sign, Fz, sign, fi);
    rows(nFx, sign, nFz, sign, fj);
    halves(_mm256_mul_pd(a[g][3], nft), sign, ti);
    halves(_mm256_mul_pd(b[g][3], nft), sign, tj);
    add_loads(acc, ii + 4 * g, jj + 4 * g, tm[g], fi, ti, fj, tj);
  }
}
#undef SEDRANS_EACH

// The entries of rows [i0, i1), eight (then four) at a time, in list order.
using PairsFn = void (*)(const PosRad*, const Motion*, double*, const Sink&, const std::uint32_t*,
                         const std::uint32_t*, const int*, const PairLaw4&, double*);
template <PairsFn Pairs8, PairsFn Pairs2, PairsFn Pairs1>
__attribute__((target("avx"))) void contact_rows_fused(const Particles& p, const Domain& dom, const ContactModel& m,
                                                      NeighborList& nl, double h, std::size_t i0, std::size_t i1,
                                                      const Sink& acc) {
  const std::uint32_t e0 = nl.istart[i0], e1 = nl.istart[i1];
  if (e0 == e1) return;
  const PairLaw4 c{_mm256_set1_pd(dom.length_x), _mm256_set1_pd(0.5 * dom.length_x),
                   _mm256_set1_pd(dom.width_y), _mm256_set1_pd(0.5 * dom.width_y),
                   _mm256_set1_pd(m.normal.k), _mm256_set1_pd(m.normal.gamma),
                   _mm256_set1_pd(-m.tangential.k_t), _mm256_set1_pd(m.tangential.gamma_t),
                   _mm256_set1_pd(m.tangential.mu), _mm256_set1_pd(1.0 / m.tangential.k_t),
                   _mm256_set1_pd(m.tangential.k_t), _mm256_set1_pd(h)};
  const PosRad* pos = p.pos.data();
  const Motion* mot = p.mot.data();
  const std::uint32_t* ir = nl.irow.data();
  const std::uint32_t* nb = nl.inbr.data();
  double* hist = nl.ihist.data();  // (in inner order: entry e at hd e)
  const std::size_t hd = static_cast<std::size_t>(nl.hist_dim);
  alignas(32) double dummy_h[4] = {0, 0, 0, 0};
  const int all[2] = {0xf, 0xf};
  std::uint32_t e = e0;
  for (; e + 8 <= e1; e += 8) Pairs8(pos, mot, hist + hd * e, acc, ir + e, nb + e, all, c, dummy_h);
  if (e < e1) {  // the last 1-7 entries, padded with copies of the last one
    std::uint32_t ti[8], tj[8];
    int valid[2] = {0, 0};
    for (int q = 0; q < 8; ++q) {
      const std::uint32_t f = std::min(e + q, e1 - 1);
      ti[q] = ir[f]; tj[q] = nb[f];
      if (e + q < e1) valid[q / 4] |= 1 << (q % 4);
    }
    if (valid[1]) Pairs2(pos, mot, hist + hd * e, acc, ti, tj, valid, c, dummy_h);
    else Pairs1(pos, mot, hist + hd * e, acc, ti, tj, valid, c, dummy_h);
  }
}

const bool cpu_has_avx = __builtin_cpu_supports("avx");
const bool cpu_has_avx2 = __builtin_cpu_supports("avx2");
bool avx_paths = cpu_has_avx;     // set_vector_gather_scatter
bool avx2_paths = cpu_has_avx2;   // (the kick-drift pass)
#endif

void flush_batch_3d(Batch3& b, int n, int no, const ContactModel& m, double h, const Motion* mot, double* hist,
                    const Sink& acc) {
  for (int q = 0; q < no; ++q) {
    double* hk = hist + 3 * b.open[q];
    hk[0] = 0.0; hk[1] = 0.0; hk[2] = 0.0;
  }
  // velocities and histories of the touching pairs only
  gather_3d(b, n, mot, hist);
  batch_kernel_3d(b, n, m.normal, m.tangential, h);
  scatter_3d(b, n, hist, acc);
}

void contact_rows_batched_3d(const Particles& p, const Domain& dom, const ContactModel& m, NeighborList& nl,
                             double h, std::size_t i0, std::size_t i1, const Sink& acc) {
#if defined(__x86_64__)
  if (avx_paths) { contact_rows_fused<pairs4_3d<2, true>, pairs4_3d<2, false>, pairs4_3d<1, false>>(p, dom, m, nl, h, i0, i1, acc); return; }
#endif
  const double L = dom.length_x, hL = 0.5 * L, W = dom.width_y, hW = 0.5 * W;
  const PosRad* __restrict pos = p.pos.data();
  const Motion* __restrict mot = p.mot.data();
  const std::uint32_t* __restrict st = nl.istart.data();  // the inner list (neighbor_list.hpp)
  const std::uint32_t* __restrict nb = nl.inbr.data();
  double* __restrict hist = nl.ihist.data();  // (in inner order, neighbor_list.hpp)
  Batch3 b;
  int n = 0, no = 0;
  for (std::size_t i = i0; i < i1; ++i) {
    const std::uint32_t k0 = st[i], k1 = st[i + 1];
    if (k0 == k1) continue;
    const PosRad pi = pos[i];
    for (std::uint32_t e = k0; e < k1; ++e) {
      const std::uint32_t j = nb[e], k = e;  // (k: the history slot)
      const PosRad& pj = pos[j];
      const double dx = min_image(pi.x - pj.x, L, hL);
      const double dy = min_image(pi.y - pj.y, W, hW);
      const double dz = pi.z - pj.z;
      const double r2 = dx * dx + dy * dy + dz * dz;
      const double rs = pi.r + pj.r;
      // Branch-free: every listed pair fills slot n, which only touching pairs
      // keep (n advances by `touch`); an open pair's history is cleared.
      const bool touch = r2 < rs * rs;
      b.dx[n] = dx; b.dy[n] = dy; b.dz[n] = dz; b.r2[n] = r2; b.rs[n] = rs; b.ri[n] = pi.r; b.rj[n] = pj.r;
      b.i[n] = static_cast<std::uint32_t>(i); b.j[n] = j; b.k[n] = k;
      b.open[no] = k;  // open pairs: history cleared at the flush
      n += touch ? 1 : 0;
      no += touch ? 0 : 1;
      if (n == batch_size || no == batch_size) {
        flush_batch_3d(b, n, no, m, h, mot, hist, acc);
        n = 0;
        no = 0;
      }
    }
  }
  if (n || no) flush_batch_3d(b, n, no, m, h, mot, hist, acc);
}

// ---- quasi-2D contacts, batched the same way (x-z plane, rotation about y) ----
// Here the velocities are gathered in the walk itself: moving them to the
// flush, as in 3D, gave no gain (coupled water bench, 4 interleaved pairs:
// 1.01, 1.21, 1.09, 0.85 x the time of this form); the 2D pair carries fewer
// fields.
struct alignas(64) Batch2 {
  double dx[batch_size], dz[batch_size], r2[batch_size], rs[batch_size];
  double dvx[batch_size], dvz[batch_size], Wy[batch_size], h[batch_size];
  double Fx[batch_size], Fz[batch_size], ft[batch_size];
  std::uint32_t i[batch_size], j[batch_size], k[batch_size];
};

__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
void batch_kernel_2d(Batch2& b, int n, const NormalLinear nl, const TangentialSpring tl, double h) {
  for (int q = 0; q < n; ++q) {
    const double r = std::sqrt(b.r2[q]), inv = 1.0 / r;
    const double nx = b.dx[q] * inv, nz = b.dz[q] * inv;
    const double delta = b.rs[q] - r;
    const double vn = b.dvx[q] * nx + b.dvz[q] * nz;
    const double vt = b.dvx[q] * nz - b.dvz[q] * nx - b.Wy[q];  // along t = (n_z, -n_x)
    const double fn = nl.force(delta, vn);
    double xi = b.h[q];
    const double ft = tl.force_2d(xi, vt, h, std::abs(fn));
    b.h[q] = xi;
    b.ft[q] = ft;
    b.Fx[q] = fn * nx + ft * nz;
    b.Fz[q] = fn * nz - ft * nx;
  }
}

void contact_rows_batched_2d(const Particles& p, const Domain& dom, const ContactModel& m, NeighborList& nl,
                             double h, std::size_t i0, std::size_t i1, const Sink& acc) {
#if defined(__x86_64__)
  if (avx_paths) { contact_rows_fused<pairs4_2d<2, true>, pairs4_2d<2, false>, pairs4_2d<1, false>>(p, dom, m, nl, h, i0, i1, acc); return; }
#endif
  const double L = dom.length_x, hL = 0.5 * L;
  const PosRad* __restrict pos = p.pos.data();
  const Motion* __restrict mot = p.mot.data();
  const std::uint32_t* __restrict st = nl.istart.data();  // the inner list (neighbor_list.hpp)
  const std::uint32_t* __restrict nb = nl.inbr.data();
  double* __restrict hist = nl.ihist.data();  // (in inner order, neighbor_list.hpp)
  Batch2 b;
  int n = 0;
  auto flush = [&] {
    batch_kernel_2d(b, n, m.normal, m.tangential, h);
    for (int q = 0; q < n; ++q) {
      const std::uint32_t i = b.i[q], j = b.j[q];
      hist[b.k[q]] = b.h[q];
      Load& li = acc.main[i];
      Load& lj = acc.at(j);
      li.fx += b.Fx[q]; li.fz += b.Fz[q]; li.ty -= pos[i].r * b.ft[q];
      lj.fx -= b.Fx[q]; lj.fz -= b.Fz[q]; lj.ty -= pos[j].r * b.ft[q];
    }
    n = 0;
  };
  for (std::size_t i = i0; i < i1; ++i) {
    const std::uint32_t k0 = st[i], k1 = st[i + 1];
    if (k0 == k1) continue;
    const PosRad pi = pos[i];
    const Motion& mi = mot[i];
    for (std::uint32_t e = k0; e < k1; ++e) {
      const std::uint32_t j = nb[e], k = e;  // (k: the history slot)
      const PosRad& pj = pos[j];
      const double dx = min_image(pi.x - pj.x, L, hL);
      const double dz = pi.z - pj.z;
      const double r2 = dx * dx + dz * dz;
      const double rs = pi.r + pj.r;
      const bool touch = r2 < rs * rs;  // branch-free fill, as in the 3D loop
      hist[k] = keep_or_zero(hist[k], touch);
      const Motion& mj = mot[j];
      b.dx[n] = dx; b.dz[n] = dz; b.r2[n] = r2; b.rs[n] = rs;
      b.dvx[n] = mi.vx - mj.vx; b.dvz[n] = mi.vz - mj.vz;
      b.Wy[n] = pi.r * mi.wy + pj.r * mj.wy;
      b.h[n] = hist[k];
      b.i[n] = static_cast<std::uint32_t>(i); b.j[n] = j; b.k[n] = k;
      n += touch ? 1 : 0;
      if (n == batch_size) flush();
    }
  }
  if (n) flush();
}

// ---- body forces (gravity) and the flat frictional floor, grain i ---------
// Floor contact: n = +z, contact point at -r z; v_rel = v + w x (-r z).
template <bool Is3D>
inline void body_and_floor(Particles& p, const Domain& dom, const ContactModel& m, double* fh,
                           double h, std::size_t i) {
  const Vec3 g = dom.gravity;
  const Motion& mo = p.mot[i];
  const double mi = mo.inv_mass > 0.0 ? p.mass[i] : 0.0;
  double fx = mi * g.x, fy = Is3D ? mi * g.y : 0.0, fz = mi * g.z, tx = 0, ty = 0;
  if (dom.floor_z && mi > 0.0) {
    const double r = p.pos[i].r, delta = r - (p.pos[i].z - *dom.floor_z);
    double* xi = fh + 2 * i;
    if (delta > 0.0) {
      const double fn = m.normal.force(delta, mo.vz);
      if constexpr (Is3D) {
        const double vtx = mo.vx - r * mo.wy, vty = mo.vy + r * mo.wx;
        double hz = 0.0, ftx, fty, ftz;
        m.tangential.force_3d(xi[0], xi[1], hz, 0.0, 0.0, 1.0, vtx, vty, 0.0, h, std::abs(fn), ftx, fty, ftz);
        fx += ftx; fy += fty; fz += fn;
        tx += r * fty; ty -= r * ftx;
      } else {
        const double vtx = mo.vx - r * mo.wy;
        const double ftx = m.tangential.force_2d(xi[0], vtx, h, std::abs(fn));
        fx += ftx; fz += fn; ty -= r * ftx;
      }
    } else if (xi[0] != 0.0 || xi[1] != 0.0) {
      xi[0] = 0.0; xi[1] = 0.0;
    }
  }
  p.load[i] = Load{fx, fy, fz, tx, ty, 0.0, 0.0, 0.0};
}

}  // namespace

// Row ranges of the threads (equal numbers of walked pairs) and their spill
// windows (grains past the range end that its pairs reach), for one list:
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
  off.assign(threads + 1, 0);
  auto row_at = [&](int q) -> std::size_t {
    const std::uint32_t target = static_cast<std::uint32_t>(pairs * q / threads);
    return static_cast<std::size_t>(std::lower_bound(nl.istart.begin(), nl.istart.end() - 1, target) -
                                    nl.istart.begin());
  };
  for (int t = 0; t < threads; ++t) {
    lo[t] = t == 0 ? 0 : row_at(t);
    hi[t] = t == threads - 1 ? n : row_at(t + 1);
  }
  for (int t = 0; t < threads; ++t) {
    std::size_t jmax = hi[t];
    for (std::size_t i = lo[t]; i < hi[t]; ++i)
      if (nl.istart[i + 1] > nl.istart[i]) jmax = std::max<std::size_t>(jmax, nl.inbr[nl.istart[i + 1] - 1] + 1);
    off[t + 1] = off[t] + (jmax - hi[t]);
  }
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
    const Sink all{p.load.data(), n, nullptr};
    if constexpr (Is3D) contact_rows_batched_3d(p, dom, m, nl, h, 0, n, all);
    else contact_rows_batched_2d(p, dom, m, nl, h, 0, n, all);
    return;
  }
  // contiguous row ranges holding equal numbers of pairs, and the spill
  // window of each (grains past the range end that its pairs reach)
  split.update(nl, n, threads);
  const auto& lo = split.lo;
  const auto& hi = split.hi;
  const auto& off = split.off;
  buf.assign(off[threads], Load{0, 0, 0, 0, 0, 0, 0, 0});
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    if (!body_done) {
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) body_and_floor<Is3D>(p, dom, m, fh.data(), h, i);
    }
    const Sink sink{p.load.data(), hi[t], buf.data() + off[t]};
    if constexpr (Is3D) contact_rows_batched_3d(p, dom, m, nl, h, lo[t], hi[t], sink);
    else contact_rows_batched_2d(p, dom, m, nl, h, lo[t], hi[t], sink);
  }
  // spill windows, in thread order (deterministic)
  for (int t = 0; t < threads; ++t)
    for (std::size_t k = 0; k < off[t + 1] - off[t]; ++k) {
      Load& l = p.load[hi[t] + k];
      const Load& b = buf[off[t] + k];
      l.fx += b.fx; l.fy += b.fy; l.fz += b.fz;
      l.tx += b.tx; l.ty += b.ty; l.tz += b.tz;
    }
}

inline double wrap(double v, double L) {
  if (v >= L) v -= L; else if (v < 0.0) v += L;
  if (v >= L || v < 0.0) v -= L * std::floor(v / L);  // far outside: rare
  return v;
}

}  // namespace

bool set_vector_gather_scatter(bool on) {
#if defined(__x86_64__)
  avx_paths = on && cpu_has_avx;
  avx2_paths = on && cpu_has_avx2;
  return avx_paths;
#else
  (void)on;
  return false;
#endif
}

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

// Half-kick of one mobile grain: v += dt/2 f/m, w += dt/2 T/I.
template <bool Is3D>
inline void kick_grain(Motion& mo, const Load& f, double hdt, double im, double iI) {
  mo.vx += hdt * f.fx * im;
  mo.vz += hdt * f.fz * im;
  mo.wy += hdt * f.ty * iI;
  if constexpr (Is3D) {
    mo.vy += hdt * f.fy * im;
    mo.wx += hdt * f.tx * iI;
    mo.wz += hdt * f.tz * iI;
  }
}

// Squared displacements since the last list builds, in units of the grain's
// own skin: outer list (s_i) and inner list (q_i). > 1: that list is stale.
struct Moved {
  double outer = 0.0, inner = 0.0;
};

// First half-kick + drift of grain i; returns its displacements since the
// last list builds (NaN-safe), and starts the next force evaluation
// (gravity + floor) while the grain is in cache.
// Pending: the last step's second half-kick (the same forces) comes first,
// as kick_one() would have done it.
template <bool Is3D, bool Pending>
inline Moved kick_drift_one(Particles& p, const Domain& dom, const ContactModel& model, const NeighborList& nl,
                            double* fh, double dt, std::size_t i) {
  Motion& mo = p.mot[i];
  const double im = mo.inv_mass;
  if (im == 0.0) { p.load[i] = Load{0, 0, 0, 0, 0, 0, 0, 0}; return {}; }
  const double hdt = 0.5 * dt, L = dom.length_x, W = dom.width_y, hL = 0.5 * L, hW = 0.5 * W;
  const double iI = mo.inv_inertia;
  // By reference: GCC spilled a local copy to the stack and read it back
  // misaligned, a store-forwarding stall that held 25 % of this pass's perf
  // samples (3D bench). The share of the pass fell only from 17.5 to 16.9 %.
  const Load& f = p.load[i];
  PosRad& q = p.pos[i];
  if constexpr (Pending) kick_grain<Is3D>(mo, f, hdt, im, iI);
  kick_grain<Is3D>(mo, f, hdt, im, iI);
  double xn = q.x + dt * mo.vx;
  if (xn >= L) xn -= L; else if (xn < 0.0) xn += L;
  q.x = xn;
  q.z += dt * mo.vz;
  const double dx = min_image(xn - nl.x0[i], L, hL), ex = min_image(xn - nl.xi0[i], L, hL);
  const double dz = q.z - nl.z0[i], ez = q.z - nl.zi0[i];
  double d2 = dx * dx + dz * dz, e2 = ex * ex + ez * ez;
  if constexpr (Is3D) {
    double yn = q.y + dt * mo.vy;
    if (yn >= W) yn -= W; else if (yn < 0.0) yn += W;
    q.y = yn;
    const double dy = min_image(yn - nl.y0[i], W, hW), ey = min_image(yn - nl.yi0[i], W, hW);
    d2 += dy * dy;
    e2 += ey * ey;
  }
  body_and_floor<Is3D>(p, dom, model, fh, dt, i);
  const double r = d2 * nl.inv_s2[i], ri = e2 * nl.inv_q2[i];
  return {std::isnan(r) ? HUGE_VAL : r, ri};
}

#if defined(__x86_64__)
// kick_drift_one for four mobile grains at a time, with AVX2: each grain's
// Motion, Load and PosRad rows are updated as rows (v += (dt/2 f) (1/m,
// 1/m, 1/m, 1/I), ...; in quasi-2D only the lanes of x, z, v_x, v_z and w_y
// change), and only the positions are transposed for the displacement
// checks and the floor test. The same operations as the scalar form, so the
// same values (test vector_and_scalar_gather_scatter_agree). A group with a
// fixed grain, and grains touching the floor or with a floor history to
// clear, go through the scalar form (body_and_floor).
template <bool Is3D, bool Pending>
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
  // lanes that change: (x, y, z, r) / (vx, vy, vz, wx) and (wy, wz, 1/m, 1/I)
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
  const __m256d huge = _mm256_set1_pd(HUGE_VAL);
  __m256d amax = zero, bmax = zero;
  Moved tail;
  std::size_t i = i0;
  for (; i + 4 <= i1; i += 4) {
    if (mot[i].inv_mass == 0.0 || mot[i + 1].inv_mass == 0.0 || mot[i + 2].inv_mass == 0.0 ||
        mot[i + 3].inv_mass == 0.0) {
      for (std::size_t u = i; u < i + 4; ++u) {
        const Moved m = kick_drift_one<Is3D, Pending>(p, dom, model, nl, fh, dt, u);
        tail.outer = std::max(tail.outer, m.outer);
        tail.inner = std::max(tail.inner, m.inner);
      }
      continue;
    }
    __m256d P[4];
    for (int q = 0; q < 4; ++q) {
      Motion& mo = mot[i + q];
      const Load& f = load[i + q];
      __m256d m0 = _mm256_load_pd(&mo.vx), m1 = _mm256_load_pd(&mo.wy);  // (vx, vy, vz, wx), (wy, wz, 1/m, 1/I)
      const __m256d c0 = _mm256_permute4x64_pd(m1, 0xea);                 // (1/m, 1/m, 1/m, 1/I)
      const __m256d c1 = _mm256_blend_pd(_mm256_permute4x64_pd(m1, 0xff), zero, 0xc);  // (1/I, 1/I, 0, 0)
      const __m256d k0 = _mm256_mul_pd(_mm256_mul_pd(hdt, _mm256_load_pd(&f.fx)), c0);
      const __m256d k1 = _mm256_mul_pd(_mm256_mul_pd(hdt, _mm256_load_pd(&f.ty)), c1);  // (pads are 0)
      if constexpr (Pending) {
        m0 = _mm256_blend_pd(m0, _mm256_add_pd(m0, k0), moving0);
        m1 = _mm256_blend_pd(m1, _mm256_add_pd(m1, k1), moving1);
      }
      m0 = _mm256_blend_pd(m0, _mm256_add_pd(m0, k0), moving0);
      m1 = _mm256_blend_pd(m1, _mm256_add_pd(m1, k1), moving1);
      _mm256_store_pd(&mo.vx, m0);
      _mm256_store_pd(&mo.wy, m1);
      __m256d x = _mm256_load_pd(&pos[i + q].x);
      x = _mm256_blend_pd(x, _mm256_add_pd(x, _mm256_mul_pd(dtv, m0)), moving0 & 0x7);  // (r + 0 = r in 3D)
      x = blend(x, _mm256_sub_pd(x, Lrow), _mm256_cmp_pd(x, Lcap, _CMP_GE_OQ));
      x = blend(x, _mm256_add_pd(x, Lrow), _mm256_and_pd(_mm256_cmp_pd(x, zero, _CMP_LT_OQ), wrap_lanes));
      _mm256_store_pd(&pos[i + q].x, x);
      _mm256_store_pd(&load[i + q].fx, _mm256_mul_pd(_mm256_set1_pd(mass[i + q]), grow));
      _mm256_store_pd(&load[i + q].ty, zero);
      P[q] = x;
    }
    __m256d c[4];  // x, y, z, r of the four grains
    rows(P[0], P[1], P[2], P[3], c);
    const __m256d dx = min_image4(_mm256_sub_pd(c[0], _mm256_loadu_pd(x0 + i)), Lc, hLc);
    const __m256d dz = _mm256_sub_pd(c[2], _mm256_loadu_pd(z0 + i));
    const __m256d ex = min_image4(_mm256_sub_pd(c[0], _mm256_loadu_pd(xi0 + i)), Lc, hLc);
    const __m256d ez = _mm256_sub_pd(c[2], _mm256_loadu_pd(zi0 + i));
    __m256d d2 = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dz, dz));
    __m256d e2 = _mm256_add_pd(_mm256_mul_pd(ex, ex), _mm256_mul_pd(ez, ez));
    if constexpr (Is3D) {
      const __m256d dy = min_image4(_mm256_sub_pd(c[1], _mm256_loadu_pd(y0 + i)), Wc, hWc);
      const __m256d ey = min_image4(_mm256_sub_pd(c[1], _mm256_loadu_pd(yi0 + i)), Wc, hWc);
      d2 = _mm256_add_pd(d2, _mm256_mul_pd(dy, dy));
      e2 = _mm256_add_pd(e2, _mm256_mul_pd(ey, ey));
    }
    __m256d r = _mm256_mul_pd(d2, _mm256_loadu_pd(is2 + i));
    r = blend(r, huge, _mm256_cmp_pd(r, r, _CMP_UNORD_Q));
    amax = _mm256_max_pd(r, amax);
    bmax = _mm256_max_pd(_mm256_mul_pd(e2, _mm256_loadu_pd(iq2 + i)), bmax);  // (a NaN lane is dropped, as by std::max)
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
  for (; i < i1; ++i) {
    const Moved m = kick_drift_one<Is3D, Pending>(p, dom, model, nl, fh, dt, i);
    tail.outer = std::max(tail.outer, m.outer);
    tail.inner = std::max(tail.inner, m.inner);
  }
  alignas(32) double a[4], b[4];
  _mm256_store_pd(a, amax);
  _mm256_store_pd(b, bmax);
  for (int q = 0; q < 4; ++q) {
    tail.outer = std::max(tail.outer, a[q]);
    tail.inner = std::max(tail.inner, b[q]);
  }
  return tail;
}
#endif

template <bool Is3D, bool Pending>
Moved kick_drift_all(Particles& p, const Domain& dom, const ContactModel& model, const NeighborList& nl,
                     double* fh, double dt, int threads) {
  const std::size_t n = p.size();
  double a = 0.0, b = 0.0;
#if defined(__x86_64__)
  if (avx2_paths) {
    if (threads <= 1) return kick_drift_range<Is3D, Pending>(p, dom, model, nl, fh, dt, 0, n);
#pragma omp parallel num_threads(threads) reduction(max : a, b)
    {
      const std::size_t t = omp_get_thread_num(), T = omp_get_num_threads(), n4 = n / 4;
      const std::size_t lo = n4 * t / T * 4, hi = t + 1 == T ? n : n4 * (t + 1) / T * 4;
      const Moved m = kick_drift_range<Is3D, Pending>(p, dom, model, nl, fh, dt, lo, hi);
      a = std::max(a, m.outer);
      b = std::max(b, m.inner);
    }
    return {a, b};
  }
#endif
  if (threads <= 1) {
    for (std::size_t i = 0; i < n; ++i) {
      const Moved m = kick_drift_one<Is3D, Pending>(p, dom, model, nl, fh, dt, i);
      a = std::max(a, m.outer);
      b = std::max(b, m.inner);
    }
    return {a, b};
  }
#pragma omp parallel for num_threads(threads) reduction(max : a, b) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Moved m = kick_drift_one<Is3D, Pending>(p, dom, model, nl, fh, dt, i);
    a = std::max(a, m.outer);
    b = std::max(b, m.inner);
  }
  return {a, b};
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
  const Moved moved =
      is3d ? (pending ? kick_drift_all<true, true>(p_, dom_, model_, nl_, fh, dt_, threads_)
                      : kick_drift_all<true, false>(p_, dom_, model_, nl_, fh, dt_, threads_))
           : (pending ? kick_drift_all<false, true>(p_, dom_, model_, nl_, fh, dt_, threads_)
                      : kick_drift_all<false, false>(p_, dom_, model_, nl_, fh, dt_, threads_));
  kick_pending_ = false;
  const double maxd2 = moved.outer;
  if (maxd2 <= 1.0 && moved.inner > 1.0) {  // (an outer build rebuilds both)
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
  if (maxd2 > 1.0) {  // (maxd2: the largest squared displacement in units of the grain's skin)
    const double s_big = std::max(nl_.max_skin, 0.5 * nl_.skin);
    if (!std::isfinite(maxd2) || maxd2 * s_big * s_big > 1e6) {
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
  kick_grain<Is3D>(mo, p.load[i], hdt, im, mo.inv_inertia);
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
  nl_.build_inner(p_, dom_);  // (the inner level refers to the old indices)
  ++sorts_;
}

double System::kinetic_energy() const {
  finish_kick();
  double e = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (p_.mot[i].inv_mass == 0.0) continue;
    e += 0.5 * p_.mass[i] * (p_.mot[i].vx * p_.mot[i].vx + p_.mot[i].vy * p_.mot[i].vy + p_.mot[i].vz * p_.mot[i].vz);
    if (p_.mot[i].inv_inertia > 0.0)
      e += 0.5 / p_.mot[i].inv_inertia * (p_.mot[i].wx * p_.mot[i].wx + p_.mot[i].wy * p_.mot[i].wy + p_.mot[i].wz * p_.mot[i].wz);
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
