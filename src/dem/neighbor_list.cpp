#include "dem/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"

namespace sedrans::dem {
namespace {

// Offsets of the distinct neighbouring cells along one axis.
std::vector<int> axis_offsets(int n, bool periodic) {
  if (!periodic || n >= 3) return {-1, 0, 1};
  if (n == 2) return {0, 1};
  return {0};
}

// Whether grains a and b (positions, radii, skins s_a, s_b) are within
// r_a + r_b + s_a + s_b, minimum image in x (and y in 3D).
inline bool within_skins(const PosRad& a, double s_a, const PosRad& b, double s_b, bool is3d, double L, double W) {
  const double hL = 0.5 * L, hW = 0.5 * W;
  double dx = a.x - b.x;
  dx = dx > hL ? dx - L : (dx < -hL ? dx + L : dx);
  double dy = 0;
  if (is3d) { dy = a.y - b.y; dy = dy > hW ? dy - W : (dy < -hW ? dy + W : dy); }
  const double dz = a.z - b.z;
  const double rc = a.r + s_a + b.r + s_b;
  return dx * dx + dy * dy + dz * dz < rc * rc;
}

}  // namespace

void NeighborList::build(const Particles& p, const Domain& dom, int threads) {
  sync_hist();  // (the passes keep the history in inner order)
  const std::size_t n = p.size();
  const bool is3d = dom.is_3d();
  hist_dim = is3d ? 3 : 1;
  const double rmax = p.max_radius();
  const double cut = 2.0 * rmax + skin;
  const double L = dom.length_x, W = dom.width_y;
  if (L < 2.0 * cut || (is3d && W < 2.0 * cut)) {
    std::ostringstream s;
    s << "domain: periodic length_x = " << L;
    if (is3d) s << " / width_y = " << W;
    s << " is shorter than twice the neighbour cutoff " << cut << " (d_max + skin); enlarge the box";
    throw InputError(s.str());
  }
  // per-grain skins from the velocities at the build
  const double s_slow = 0.5 * skin;
  auto& sk = scratch.sk;
  sk.assign(n, s_slow);
  double s_top = s_slow;
  std::size_t fast = 0;
  // a pair's cutoff 2 r_max + s_i + s_j stays below half the periodic box
  const double half_box = 0.5 * (is3d ? std::min(L, W) : L);
  const double s_cap = std::max(s_slow, std::min(max_skin, 0.5 * (half_box - 2.0 * rmax) - 1e-9));
  if (fast_time > 0.0) {
    for (std::size_t i = 0; i < n; ++i) {
      if (p.mot[i].inv_mass == 0.0) continue;
      const auto& m = p.mot[i];
      const double v = std::sqrt(m.vx * m.vx + m.vy * m.vy + m.vz * m.vz) * fast_time;
      if (v > s_slow) {
        sk[i] = std::min(v, s_cap);
        s_top = std::max(s_top, sk[i]);
        ++fast;
      }
    }
  }
  const int nx = std::max(1, static_cast<int>(std::floor(L / cut)));
  const int ny = is3d ? std::max(1, static_cast<int>(std::floor(W / cut))) : 1;
  double zmin = 0, zmax = 0;
  if (n) {
    zmin = zmax = p.pos[0].z;
    for (const auto& q : p.pos) { zmin = std::min(zmin, q.z); zmax = std::max(zmax, q.z); }
  }
  const int nz = static_cast<int>(std::floor((zmax - zmin) / cut)) + 1;
  const double cx = L / nx, cy = is3d ? W / ny : 1.0;
  const long ncell = static_cast<long>(nx) * ny * nz;
  if (ncell > 200'000'000L) {
    std::ostringstream s;
    s << "neighbour grid: " << ncell << " cells (grains spread over z = " << zmin << " .. " << zmax
      << "); a grain has escaped far from the bed";
    throw NumericalError(s.str());
  }
  // Counting sort of the grains into cells; each grain's cell coordinates are
  // kept (no integer division in the pair search), and the candidates are
  // copied in cell order so that the search streams through memory.
  auto& cell_of = scratch.cell_of;
  auto& cstart = scratch.cstart;
  auto& cxyz = scratch.cxyz;
  cell_of.resize(n);
  cxyz.resize(3 * n);
  cstart.assign(static_cast<std::size_t>(ncell) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    int ix = static_cast<int>(std::floor(p.pos[i].x / cx));
    ix = ((ix % nx) + nx) % nx;
    int iy = 0;
    if (is3d) { iy = static_cast<int>(std::floor(p.pos[i].y / cy)); iy = ((iy % ny) + ny) % ny; }
    const int iz = std::clamp(static_cast<int>(std::floor((p.pos[i].z - zmin) / cut)), 0, nz - 1);
    cxyz[3 * i] = ix; cxyz[3 * i + 1] = iy; cxyz[3 * i + 2] = iz;
    cell_of[i] = static_cast<std::uint32_t>((static_cast<long>(iz) * ny + iy) * nx + ix);
    ++cstart[cell_of[i] + 1];
  }
  for (long c = 0; c < ncell; ++c) cstart[c + 1] += cstart[c];
  auto& cell_items = scratch.cell_items;
  auto& cpos = scratch.cpos;
  cell_items.resize(n);
  cpos.resize(n);
  scratch.skc.resize(n);
  {
    auto& fill = scratch.fill;
    fill.assign(cstart.begin(), cstart.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t k = fill[cell_of[i]]++;
      cell_items[k] = static_cast<std::uint32_t>(i);  // increasing within a cell
      cpos[k] = p.pos[i];
      scratch.skc[k] = sk[i];
    }
  }
  const auto ox = axis_offsets(nx, true), oy = is3d ? axis_offsets(ny, true) : std::vector<int>{0};
  const bool x_run = nx >= 3;  // the three x-cells of a stencil row are adjacent unless they wrap

  // Wide stencil of the fast grains: the pairs beyond the +-1 cells (those
  // within are found by the main loop), each once (from the lower index when
  // both grains are fast: both stencils reach the pair), as (min, max).
  auto& extra = scratch.extra;
  extra.clear();
  if (fast > 0) {
    const double cmin = is3d ? std::min({cx, cy, cut}) : std::min(cx, cut);
    auto wrapped = [](int a, int b, int m) { const int d = std::abs(a - b); return std::min(d, m - d); };
    std::vector<int> xs, ys;
    for (std::size_t f = 0; f < n; ++f) {
      if (!(sk[f] > s_slow)) continue;
      const int R = static_cast<int>(std::ceil((2.0 * rmax + sk[f] + s_top) / cmin));
      if (R <= 1) continue;
      const int ix = cxyz[3 * f], iy = cxyz[3 * f + 1], iz = cxyz[3 * f + 2];
      auto axis = [&](std::vector<int>& out, int c, int m) {
        out.clear();
        if (2 * R + 1 >= m) { for (int a = 0; a < m; ++a) out.push_back(a); return; }
        for (int d = -R; d <= R; ++d) out.push_back(((c + d) % m + m) % m);
      };
      axis(xs, ix, nx);
      if (is3d) axis(ys, iy, ny); else ys.assign(1, 0);
      const PosRad pf = p.pos[f];
      for (int jz = std::max(0, iz - R); jz <= std::min(nz - 1, iz + R); ++jz)
        for (int jy : ys)
          for (int jx : xs) {
            // covered by the main loop's +-1 stencil (axis_offsets: every cell when the axis has < 3)
            const bool cov_x = nx < 3 || wrapped(jx, ix, nx) <= 1;
            const bool cov_y = !is3d || ny < 3 || wrapped(jy, iy, ny) <= 1;
            if (cov_x && cov_y && std::abs(jz - iz) <= 1) continue;
            const long cc = (static_cast<long>(jz) * ny + jy) * nx + jx;
            for (std::uint32_t k = cstart[cc]; k < cstart[cc + 1]; ++k) {
              const std::uint32_t j = cell_items[k];
              if (j == f || (sk[j] > s_slow && j < f) || (p.fixed[f] && p.fixed[j])) continue;
              if (within_skins(pf, sk[f], cpos[k], sk[j], is3d, L, W)) {
                const std::uint64_t a = std::min<std::uint64_t>(f, j), b = std::max<std::uint64_t>(f, j);
                extra.push_back(a << 32 | b);
              }
            }
          }
    }
    std::sort(extra.begin(), extra.end());
  }
  std::size_t next_extra = 0;

  auto& new_start = scratch.start;
  auto& new_nbr = scratch.nbr;
  auto& row = scratch.row;
  new_start.assign(n + 1, 0);
  new_nbr.clear();
  new_nbr.reserve(nbr.size() + n);
  const std::uint32_t* items = cell_items.data();
  const PosRad* cp = cpos.data();
  const double* skc = scratch.skc.data();
  for (std::size_t i = 0; i < n; ++i) {
    const int ix = cxyz[3 * i], iy = cxyz[3 * i + 1], iz = cxyz[3 * i + 2];
    const PosRad pi = p.pos[i];
    const bool fixed_i = p.fixed[i] != 0;
    const double si = sk[i];
    // candidates in item range [a, b), appended branch-free (the tests are
    // unpredictable: about half the candidates have j < i, most are too far)
    std::size_t m = 0;
    auto scan = [&](std::uint32_t a, std::uint32_t b) {
      if (row.size() < m + (b - a)) row.resize(m + (b - a) + 32);
      std::uint32_t* out = row.data();
      for (std::uint32_t k = a; k < b; ++k) {
        const std::uint32_t j = items[k];
        const bool keep = (j > i) & within_skins(pi, si, cp[k], skc[k], is3d, L, W);
        out[m] = j;
        m += keep ? 1 : 0;
      }
    };
    for (int dz = -1; dz <= 1; ++dz) {
      const int jz = iz + dz;
      if (jz < 0 || jz >= nz) continue;
      for (int dy : oy) {
        int jy = iy + dy;
        if (jy < 0) jy += ny; else if (jy >= ny) jy -= ny;
        const long base = (static_cast<long>(jz) * ny + jy) * nx;
        if (x_run && ix >= 1 && ix + 1 < nx) {
          scan(cstart[base + ix - 1], cstart[base + ix + 2]);
        } else {
          for (int dx : ox) {
            int jx = ix + dx;
            if (jx < 0) jx += nx; else if (jx >= nx) jx -= nx;
            scan(cstart[base + jx], cstart[base + jx + 1]);
          }
        }
      }
    }
    for (; next_extra < extra.size() && (extra[next_extra] >> 32) == i; ++next_extra) {
      if (row.size() < m + 1) row.resize(m + 33);
      row[m++] = static_cast<std::uint32_t>(extra[next_extra] & 0xffffffffu);
    }
    if (fixed_i) {  // no pairs between two base grains
      std::size_t w = 0;
      for (std::size_t a = 0; a < m; ++a)
        if (!p.fixed[row[a]]) row[w++] = row[a];
      m = w;
    }
    // rows are short (a few entries): insertion sort
    for (std::size_t a = 1; a < m; ++a) {
      const std::uint32_t v = row[a];
      std::size_t b = a;
      for (; b > 0 && row[b - 1] > v; --b) row[b] = row[b - 1];
      row[b] = v;
    }
    new_nbr.insert(new_nbr.end(), row.begin(), row.begin() + static_cast<std::ptrdiff_t>(m));
    new_start[i + 1] = static_cast<std::uint32_t>(new_nbr.size());
  }
  // carry the history over (merge walk on sorted rows)
  auto& new_hist = scratch.hist;
  new_hist.assign(new_nbr.size() * hist_dim, 0.0);
  // (grains appended since the last build keep the history of the old rows)
  const std::size_t old_rows = start.empty() ? 0 : start.size() - 1;
  if (old_rows <= n && hist.size() == nbr.size() * hist_dim) {
    for (std::size_t i = 0; i < old_rows; ++i) {
      std::uint32_t a = start[i], ae = start[i + 1], b = new_start[i], be = new_start[i + 1];
      while (a < ae && b < be) {
        if (nbr[a] < new_nbr[b]) ++a;
        else if (new_nbr[b] < nbr[a]) ++b;
        else {
          for (int h = 0; h < hist_dim; ++h) new_hist[b * hist_dim + h] = hist[a * hist_dim + h];
          ++a; ++b;
        }
      }
    }
  }
  start.swap(new_start);
  nbr.swap(new_nbr);
  hist.swap(new_hist);
  x0.resize(n); y0.resize(n); z0.resize(n); inv_s2.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    x0[i] = p.pos[i].x; y0[i] = p.pos[i].y; z0[i] = p.pos[i].z;
    inv_s2[i] = 1.0 / (sk[i] * sk[i]);
  }
  s_out.assign(sk.begin(), sk.end());
  ++builds;
  build_inner(p, dom, threads);
}

// The inner entries' histories written into h (hist or a copy of it).
void NeighborList::write_inner_hist(std::vector<double>& h) const {
  const std::size_t hd = static_cast<std::size_t>(hist_dim);
  const std::size_t entries = ik.size();
  if (ihist.size() != hist_size(entries)) return;  // (no inner level yet)
  for (std::size_t e = 0; e < entries; ++e)
    if ((ik[e] + 1) * hd <= h.size())
      for (std::size_t c = 0; c < hd; ++c) h[ik[e] * hd + c] = ihist[hist_at(e) + hist_lane * c];
}

void NeighborList::synced_hist(std::vector<double>& out) const {
  out = hist;
  write_inner_hist(out);
}

void NeighborList::sync_hist() { write_inner_hist(hist); }

double NeighborList::next_inner_skin(const Motion& m, double s) const {
  if (!(inner_skin > 0.0 && inner_active)) return s;
  const double q_slow = 0.5 * inner_skin;
  const double v2 = m.vx * m.vx + m.vy * m.vy + m.vz * m.vz;
  const bool fast = m.inv_mass != 0.0 && v2 * inner_time * inner_time > q_slow * q_slow;
  return std::min(s, fast ? std::sqrt(v2) * inner_time : q_slow);
}

void NeighborList::build_inner(const Particles& p, const Domain& dom, int threads) {
  const std::size_t n = p.size();
  const bool is3d = dom.is_3d();
  const double L = dom.length_x, W = dom.width_y;
  istart.assign(n + 1, 0);
  inbr.clear();
  ik.clear();
  irow.clear();
  ihist.clear();
  xi0.resize(n); yi0.resize(n); zi0.resize(n); inv_q2.resize(n);
  if (start.size() != n + 1) return;  // no outer list yet
  if (s_out.size() != n) {  // (a list read from a checkpoint: s_i from 1/s_i^2)
    s_out.resize(n);
    for (std::size_t i = 0; i < n; ++i) s_out[i] = 1.0 / std::sqrt(inv_s2[i]);
  }
  auto& q = scratch.sk;  // q_i of this inner build (the outer build's own s_i are in s_out)
  q.resize(n);
  auto& keep = scratch.keep;  // per outer entry: whether it goes to the inner list
  keep.resize(nbr.size());
  const bool tight = inner_skin > 0.0 && inner_active;
  const int T = threads < 1 ? 1 : threads;
  // Two passes over the rows, each split between the threads: the entries
  // kept and their count per row, then (after the running sum of the counts)
  // the inner list filled at those offsets: the same list whatever T.
#pragma omp parallel num_threads(T) if (T > 1)
  {
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) q[i] = next_inner_skin(p.mot[i], s_out[i]);
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const PosRad a = p.pos[i];
      std::uint32_t c = 0;
      for (std::uint32_t k = start[i]; k < start[i + 1]; ++k) {
        const bool in = !tight || within_skins(a, q[i], p.pos[nbr[k]], q[nbr[k]], is3d, L, W);
        keep[k] = in;
        c += in;
      }
      istart[i + 1] = c;
    }
#pragma omp single
    {
      for (std::size_t i = 0; i < n; ++i) istart[i + 1] += istart[i];
      const std::size_t m = istart[n];
      inbr.resize(m); ik.resize(m); irow.resize(m); inbr8.resize(m); irow8.resize(m);
      ihist.assign(hist_size(m), 0.0);  // (3D: blocks of eight entries, the last one padded with zeros)
    }
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      std::uint32_t e = istart[i];
      for (std::uint32_t k = start[i]; k < start[i + 1]; ++k) {
        double* h = &hist[static_cast<std::size_t>(k) * hist_dim];
        if (!keep[k]) {  // (dropped: its pair is apart by more than both skins, no history)
          for (int c = 0; c < hist_dim; ++c) h[c] = 0.0;
          continue;
        }
        const std::uint32_t j = nbr[k];
        inbr[e] = j; ik[e] = k; irow[e] = static_cast<std::uint32_t>(i);
        inbr8[e] = 8 * j; irow8[e] = 8 * static_cast<std::uint32_t>(i);
        for (int c = 0; c < hist_dim; ++c) ihist[hist_at(e) + hist_lane * c] = h[c];
        ++e;
      }
    }
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      xi0[i] = p.pos[i].x; yi0[i] = p.pos[i].y; zi0[i] = p.pos[i].z;
      inv_q2[i] = 1.0 / (q[i] * q[i]);
    }
  }
  ++inner_builds;
  inner_stale = false;
}

bool NeighborList::restore_inner(const std::vector<std::uint32_t>& kept, std::vector<double> xi, std::vector<double> yi,
                                 std::vector<double> zi, std::vector<double> iq2, std::vector<double> s) {
  const std::size_t n = start.empty() ? 0 : start.size() - 1;
  if (start.empty() || xi.size() != n || yi.size() != n || zi.size() != n || iq2.size() != n || s.size() != n)
    return false;
  for (std::size_t e = 0; e < kept.size(); ++e)
    if (kept[e] >= nbr.size() || (e > 0 && kept[e] <= kept[e - 1])) return false;
  for (std::size_t i = 0; i < n; ++i)
    if (!(iq2[i] > 0.0) || !(s[i] > 0.0) || !std::isfinite(s[i])) return false;
  const std::size_t m = kept.size();
  istart.assign(n + 1, 0);
  inbr.resize(m); ik.resize(m); irow.resize(m); inbr8.resize(m); irow8.resize(m);
  ihist.assign(hist_size(m), 0.0);
  std::size_t e = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t k = start[i]; k < start[i + 1] && e < m; ++k) {
      if (kept[e] != k) continue;
      const std::uint32_t j = nbr[k];
      inbr[e] = j; ik[e] = k; irow[e] = static_cast<std::uint32_t>(i);
      inbr8[e] = 8 * j; irow8[e] = 8 * static_cast<std::uint32_t>(i);
      for (int c = 0; c < hist_dim; ++c) ihist[hist_at(e) + hist_lane * c] = hist[static_cast<std::size_t>(k) * hist_dim + c];
      ++e;
    }
    istart[i + 1] = static_cast<std::uint32_t>(e);
  }
  xi0 = std::move(xi); yi0 = std::move(yi); zi0 = std::move(zi); inv_q2 = std::move(iq2); s_out = std::move(s);
  return true;
}

bool NeighborList::inner_fits(const Particles& p, const Domain& dom) const {
  const std::size_t n = p.size();
  if (x0.size() != n || inv_s2.size() != n) return false;  // (no list yet)
  const double L = dom.length_x, hL = 0.5 * L, W = dom.width_y, hW = 0.5 * W;
  const bool is3d = dom.is_3d();
  for (std::size_t i = 0; i < n; ++i) {
    if (p.mot[i].inv_mass == 0.0) continue;
    const double s = s_out.size() == n ? s_out[i] : 1.0 / std::sqrt(inv_s2[i]);
    const PosRad& a = p.pos[i];
    double dx = a.x - x0[i], dy = is3d ? a.y - y0[i] : 0.0;
    if (dx > hL) dx -= L; else if (dx < -hL) dx += L;
    if (dy > hW) dy -= W; else if (dy < -hW) dy += W;
    const double dz = a.z - z0[i], q = next_inner_skin(p.mot[i], s);
    if (!(std::sqrt(dx * dx + dy * dy + dz * dz) + q <= s)) return false;  // (NaN: false)
  }
  return true;
}

}  // namespace sedrans::dem
