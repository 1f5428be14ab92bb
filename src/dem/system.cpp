#include "dem/system.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "core/errors.hpp"

namespace sedrans::dem {
namespace {

// ---- grain-grain contacts over rows [i0, i1) of the half list -------------
// Pair kernel (n from j to i, v_rel of i relative to j at the contact point):
//   v_rel = v_i - v_j - (r_i w_i + r_j w_j) x n,  v_n = v_rel.n,  v_t = v_rel - v_n n
//   F_i = F_n n + F_t = -F_j,   T_i = -r_i n x F_t,   T_j = -r_j n x F_t
// `acc` receives the forces (the particles' own load array, or a per-thread buffer).
template <bool Is3D>
void contact_rows(const Particles& p, const Domain& dom, const ContactModel& m, NeighborList& nl,
                  double h, std::size_t i0, std::size_t i1, Load* __restrict acc) {
  const double L = dom.length_x, hL = 0.5 * L, W = dom.width_y, hW = 0.5 * W;
  const NormalLinear nlaw = m.normal;
  const TangentialSpring tlaw = m.tangential;
  const PosRad* __restrict pos = p.pos.data();
  const Motion* __restrict mot = p.mot.data();
  const std::uint32_t* __restrict st = nl.start.data();
  const std::uint32_t* __restrict nb = nl.nbr.data();
  double* __restrict hist = nl.hist.data();
  for (std::size_t i = i0; i < i1; ++i) {
    const std::uint32_t k0 = st[i], k1 = st[i + 1];
    if (k0 == k1) continue;
    const PosRad pi = pos[i];
    const Motion mi = mot[i];
    double fxi = 0, fyi = 0, fzi = 0, txi = 0, tyi = 0, tzi = 0;
    for (std::uint32_t k = k0; k < k1; ++k) {
      const std::uint32_t j = nb[k];
      const PosRad& pj = pos[j];
      double dx = pi.x - pj.x;
      if (dx > hL) dx -= L; else if (dx < -hL) dx += L;
      const double dz = pi.z - pj.z;
      double dy = 0.0;
      if constexpr (Is3D) { dy = pi.y - pj.y; if (dy > hW) dy -= W; else if (dy < -hW) dy += W; }
      const double r2 = dx * dx + dy * dy + dz * dz;
      const double rj = pj.r, rs = pi.r + rj;
      if (r2 >= rs * rs) {
        // contact open: forget the history (stores only when there is one)
        if constexpr (Is3D) {
          double* hk = hist + 3 * k;
          if (hk[0] != 0.0 || hk[1] != 0.0 || hk[2] != 0.0) { hk[0] = 0.0; hk[1] = 0.0; hk[2] = 0.0; }
        } else {
          if (hist[k] != 0.0) hist[k] = 0.0;
        }
        continue;
      }
      const Motion& mj = mot[j];
      Load& lj = acc[j];
      const double r = std::sqrt(r2), inv = 1.0 / r;
      const double delta = rs - r;
      if constexpr (Is3D) {
        const double n[3] = {dx * inv, dy * inv, dz * inv};
        const double Wx = pi.r * mi.wx + rj * mj.wx, Wy = pi.r * mi.wy + rj * mj.wy,
                     Wz = pi.r * mi.wz + rj * mj.wz;
        const double vrx = mi.vx - mj.vx - (Wy * n[2] - Wz * n[1]);
        const double vry = mi.vy - mj.vy - (Wz * n[0] - Wx * n[2]);
        const double vrz = mi.vz - mj.vz - (Wx * n[1] - Wy * n[0]);
        const double vn = vrx * n[0] + vry * n[1] + vrz * n[2];
        const double vt[3] = {vrx - vn * n[0], vry - vn * n[1], vrz - vn * n[2]};
        const double fn = nlaw.force(delta, vn);
        double ft[3];
        tlaw.force_3d(hist + 3 * k, n, vt, h, std::abs(fn), ft);
        const double Fx = fn * n[0] + ft[0], Fy = fn * n[1] + ft[1], Fz = fn * n[2] + ft[2];
        const double cx = n[1] * ft[2] - n[2] * ft[1];
        const double cy = n[2] * ft[0] - n[0] * ft[2];
        const double cz = n[0] * ft[1] - n[1] * ft[0];
        fxi += Fx; fyi += Fy; fzi += Fz;
        txi -= pi.r * cx; tyi -= pi.r * cy; tzi -= pi.r * cz;
        lj.fx -= Fx; lj.fy -= Fy; lj.fz -= Fz;
        lj.tx -= rj * cx; lj.ty -= rj * cy; lj.tz -= rj * cz;
      } else {
        // x-z plane, rotation about y; tangent t = (n_z, -n_x), (n x t)_y = 1
        const double nx = dx * inv, nz = dz * inv;
        const double Wy = pi.r * mi.wy + rj * mj.wy;
        const double dvx = mi.vx - mj.vx, dvz = mi.vz - mj.vz;
        const double vn = dvx * nx + dvz * nz;
        const double vt = dvx * nz - dvz * nx - Wy;
        const double fn = nlaw.force(delta, vn);
        const double ft = tlaw.force_2d(hist[k], vt, h, std::abs(fn));
        const double Fx = fn * nx + ft * nz, Fz = fn * nz - ft * nx;
        fxi += Fx; fzi += Fz; tyi -= pi.r * ft;
        lj.fx -= Fx; lj.fz -= Fz; lj.ty -= rj * ft;
      }
    }
    Load& li = acc[i];
    li.fx += fxi; li.fz += fzi; li.ty += tyi;
    if constexpr (Is3D) { li.fy += fyi; li.tx += txi; li.tz += tzi; }
  }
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
      const double fmax = m.tangential.mu * std::abs(fn);
      const double kt = m.tangential.k_t, gt = m.tangential.gamma_t;
      if constexpr (Is3D) {
        const double vtx = mo.vx - r * mo.wy, vty = mo.vy + r * mo.wx;
        xi[0] += vtx * h; xi[1] += vty * h;
        double ftx = -kt * xi[0] - gt * vtx, fty = -kt * xi[1] - gt * vty;
        const double f2 = ftx * ftx + fty * fty;
        if (f2 > fmax * fmax) {
          const double s = fmax / std::sqrt(f2);
          ftx *= s; fty *= s;
          xi[0] = -(ftx + gt * vtx) / kt; xi[1] = -(fty + gt * vty) / kt;
        }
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

template <bool Is3D>
void compute_impl(Particles& p, const Domain& dom, const ContactModel& m, NeighborList& nl,
                  std::vector<double>& fh, std::vector<Load>& buf, double h, int threads, bool body_done) {
  const std::size_t n = p.size();
  if (threads <= 1) {
    if (!body_done)
      for (std::size_t i = 0; i < n; ++i) body_and_floor<Is3D>(p, dom, m, fh.data(), h, i);
    contact_rows<Is3D>(p, dom, m, nl, h, 0, n, p.load.data());
    return;
  }
  buf.resize(static_cast<std::size_t>(threads - 1) * n);
  const std::size_t pairs = nl.nbr.size();
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    Load* acc = p.load.data();
    if (t > 0) {
      acc = buf.data() + static_cast<std::size_t>(t - 1) * n;
      std::fill(acc, acc + n, Load{0, 0, 0, 0, 0, 0, 0, 0});
    }
    if (!body_done) {
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) body_and_floor<Is3D>(p, dom, m, fh.data(), h, i);
    } else {
#pragma omp barrier
    }
    // contiguous row ranges holding equal numbers of pairs
    auto row_at = [&](int q) -> std::size_t {
      const std::uint32_t target = static_cast<std::uint32_t>(pairs * q / nt);
      return static_cast<std::size_t>(std::lower_bound(nl.start.begin(), nl.start.end() - 1, target) -
                                      nl.start.begin());
    };
    const std::size_t i0 = t == 0 ? 0 : row_at(t), i1 = t == nt - 1 ? n : row_at(t + 1);
    contact_rows<Is3D>(p, dom, m, nl, h, i0, i1, acc);
#pragma omp barrier
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      Load& l = p.load[i];
      for (int q = 1; q < nt; ++q) {
        const Load& b = buf[static_cast<std::size_t>(q - 1) * n + i];
        l.fx += b.fx; l.fy += b.fy; l.fz += b.fz;
        l.tx += b.tx; l.ty += b.ty; l.tz += b.tz;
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
}

void System::prepare() {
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
    compute_impl<true>(p_, dom_, model_, nl_, floor_hist_, buf_, h, threads_, advance);
  else
    compute_impl<false>(p_, dom_, model_, nl_, floor_hist_, buf_, h, threads_, advance);
}

void System::kick_drift() {
  const std::size_t n = p_.size();
  const double hdt = 0.5 * dt_, dt = dt_;
  const double L = dom_.length_x, W = dom_.width_y, hL = 0.5 * L, hW = 0.5 * W;
  const bool is3d = dom_.is_3d();
  double maxd2 = 0.0;
  PosRad* __restrict pos = p_.pos.data();
  Motion* __restrict mot = p_.mot.data();
  const Load* load = p_.load.data();  // rewritten in the loop (fused body forces)
  double* fh = floor_hist_.data();
  const double* __restrict x0 = nl_.x0.data();
  const double* __restrict y0 = nl_.y0.data();
  const double* __restrict z0 = nl_.z0.data();
#pragma omp parallel for num_threads(threads_) reduction(max : maxd2) schedule(static) if (threads_ > 1)
  for (std::size_t i = 0; i < n; ++i) {
    Motion& mo = mot[i];
    const double im = mo.inv_mass;
    if (im == 0.0) { p_.load[i] = Load{0, 0, 0, 0, 0, 0, 0, 0}; continue; }
    const double iI = mo.inv_inertia;
    const Load f = load[i];
    PosRad& q = pos[i];
    mo.vx += hdt * f.fx * im;
    mo.vz += hdt * f.fz * im;
    mo.wy += hdt * f.ty * iI;
    double xn = q.x + dt * mo.vx;
    if (xn >= L) xn -= L; else if (xn < 0.0) xn += L;
    q.x = xn;
    q.z += dt * mo.vz;
    double dx = xn - x0[i];
    if (dx > hL) dx -= L; else if (dx < -hL) dx += L;
    const double dz = q.z - z0[i];
    double d2 = dx * dx + dz * dz;
    if (is3d) {
      mo.vy += hdt * f.fy * im;
      mo.wx += hdt * f.tx * iI;
      mo.wz += hdt * f.tz * iI;
      double yn = q.y + dt * mo.vy;
      if (yn >= W) yn -= W; else if (yn < 0.0) yn += W;
      q.y = yn;
      double dy = yn - y0[i];
      if (dy > hW) dy -= W; else if (dy < -hW) dy += W;
      d2 += dy * dy;
    }
    if (!(d2 <= maxd2)) maxd2 = std::isnan(d2) ? HUGE_VAL : d2;
    // fused: start the next force evaluation (gravity + floor) while the
    // grain is in cache; compute_forces(true) then adds only the contacts
    if (is3d) body_and_floor<true>(p_, dom_, model_, fh, dt, i);
    else body_and_floor<false>(p_, dom_, model_, fh, dt, i);
  }
  const double half_skin = 0.5 * nl_.skin;
  if (maxd2 > half_skin * half_skin) {
    if (!std::isfinite(maxd2) || maxd2 > 1e6) {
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
    nl_.build(p_, dom_);
  }
}

void System::kick() {
  const std::size_t n = p_.size();
  const double hdt = 0.5 * dt_;
  const bool is3d = dom_.is_3d();
  Motion* __restrict mot = p_.mot.data();
  const Load* __restrict load = p_.load.data();
#pragma omp parallel for num_threads(threads_) schedule(static) if (threads_ > 1)
  for (std::size_t i = 0; i < n; ++i) {
    Motion& mo = mot[i];
    const double im = mo.inv_mass;
    if (im == 0.0) continue;
    const double iI = mo.inv_inertia;
    const Load& f = load[i];
    mo.vx += hdt * f.fx * im;
    mo.vz += hdt * f.fz * im;
    mo.wy += hdt * f.ty * iI;
    if (is3d) {
      mo.vy += hdt * f.fy * im;
      mo.wx += hdt * f.tx * iI;
      mo.wz += hdt * f.tz * iI;
    }
  }
}

void System::sort_spatially() {
  // Order by (z-slab, y, x) cell of size ~ 1 d: neighbours end up close in
  // memory. Contact history is dropped (call before contacts form, or on a
  // configuration read from file, as the peers do).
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
  nl_ = NeighborList{3, nl_.skin, {}, {}, {}, {}, {}, {}, nl_.builds};
  floor_hist_.assign(2 * n, 0.0);
  ready_ = false;
}

double System::kinetic_energy() const {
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
      for (int c = 0; c < hd; ++c) xi2 += nl_.hist[q * hd + c] * nl_.hist[q * hd + c];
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
