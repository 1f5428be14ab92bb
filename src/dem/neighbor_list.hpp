#pragma once
// Cell grid (2D grid in the quasi-2D layout) + Verlet half list with skin,
// carrying the per-pair contact history (tangential displacement) across
// rebuilds. Rows are sorted by j so the history is matched by a merge walk.
#include <cstdint>
#include <vector>

#include "dem/domain.hpp"
#include "dem/particles.hpp"

namespace sedrans::dem {

struct NeighborList {
  int hist_dim = 3;                  // 1 in quasi-2D (scalar along the tangent), 3 in 3D
  double skin = 0.2;                 // [d]
  std::vector<std::uint32_t> start;  // CSR row starts, size N+1
  std::vector<std::uint32_t> nbr;    // j > i
  std::vector<double> hist;          // hist_dim per entry
  std::vector<double> x0, y0, z0;    // positions at the last build
  long builds = 0;
  // scratch reused by build() (no allocation or page faults per rebuild)
  struct Scratch {
    std::vector<std::uint32_t> cell_of, cstart, cell_items, fill, start, nbr, row;
    std::vector<std::int32_t> cxyz;  // cell coordinates per grain
    std::vector<PosRad> cpos;        // positions in cell order
    std::vector<double> hist;
  } scratch;

  std::size_t pair_count() const { return nbr.size(); }
  // Rebuild from the current positions; history of pairs still listed is kept.
  void build(const Particles& p, const Domain& dom);
};

}  // namespace sedrans::dem
