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

}  // namespace

void NeighborList::build(const Particles& p, const Domain& dom) {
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
  // counting sort of particles into cells
  auto& cell_of = scratch.cell_of;
  auto& cstart = scratch.cstart;
  cell_of.resize(n);
  cstart.assign(static_cast<std::size_t>(ncell) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    int ix = static_cast<int>(std::floor(p.pos[i].x / cx));
    ix = ((ix % nx) + nx) % nx;
    int iy = 0;
    if (is3d) { iy = static_cast<int>(std::floor(p.pos[i].y / cy)); iy = ((iy % ny) + ny) % ny; }
    int iz = std::clamp(static_cast<int>(std::floor((p.pos[i].z - zmin) / cut)), 0, nz - 1);
    cell_of[i] = static_cast<std::uint32_t>((static_cast<long>(iz) * ny + iy) * nx + ix);
    ++cstart[cell_of[i] + 1];
  }
  for (long c = 0; c < ncell; ++c) cstart[c + 1] += cstart[c];
  auto& cell_items = scratch.cell_items;
  cell_items.resize(n);
  {
    auto& fill = scratch.fill;
    fill.assign(cstart.begin(), cstart.end() - 1);
    for (std::size_t i = 0; i < n; ++i) cell_items[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }
  const auto ox = axis_offsets(nx, true), oy = is3d ? axis_offsets(ny, true) : std::vector<int>{0};
  const double hL = 0.5 * L, hW = 0.5 * W;

  auto& new_start = scratch.start;
  auto& new_nbr = scratch.nbr;
  auto& row = scratch.row;
  new_start.assign(n + 1, 0);
  new_nbr.clear();
  new_nbr.reserve(nbr.size() + n);
  for (std::size_t i = 0; i < n; ++i) {
    row.clear();
    const std::uint32_t c = cell_of[i];
    const int ix = static_cast<int>(c % nx), iy = static_cast<int>((c / nx) % ny),
              iz = static_cast<int>(c / (static_cast<long>(nx) * ny));
    for (int dz = -1; dz <= 1; ++dz) {
      const int jz = iz + dz;
      if (jz < 0 || jz >= nz) continue;
      for (int dy : oy) {
        const int jy = ((iy + dy) % ny + ny) % ny;
        for (int dx : ox) {
          const int jx = ((ix + dx) % nx + nx) % nx;
          const long cc = (static_cast<long>(jz) * ny + jy) * nx + jx;
          for (std::uint32_t k = cstart[cc]; k < cstart[cc + 1]; ++k) {
            const std::uint32_t j = cell_items[k];
            if (j <= i || (p.fixed[i] && p.fixed[j])) continue;
            double ddx = p.pos[i].x - p.pos[j].x;
            if (ddx > hL) ddx -= L; else if (ddx < -hL) ddx += L;
            double ddy = 0;
            if (is3d) { ddy = p.pos[i].y - p.pos[j].y; if (ddy > hW) ddy -= W; else if (ddy < -hW) ddy += W; }
            const double ddz = p.pos[i].z - p.pos[j].z;
            const double rc = p.pos[i].r + p.pos[j].r + skin;
            if (ddx * ddx + ddy * ddy + ddz * ddz < rc * rc) row.push_back(j);
          }
        }
      }
    }
    std::sort(row.begin(), row.end());
    new_nbr.insert(new_nbr.end(), row.begin(), row.end());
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
  x0.resize(n); y0.resize(n); z0.resize(n);
  for (std::size_t i = 0; i < n; ++i) { x0[i] = p.pos[i].x; y0[i] = p.pos[i].y; z0[i] = p.pos[i].z; }
  ++builds;
}

}  // namespace sedrans::dem
