#pragma once
// Grain feedback on the fluid, binned per horizontal layer and time-averaged
// (paper eq:F, eq:ff, eq:taup).
//
// Each sample adds, for every mobile grain, its volume to the layers it
// overlaps (exact sphere-slice volumes: a bed of spheres gives a smooth
// phi(z)), and its drag (x) and drag sensitivity dfx/du to the two layers
// nearest its centre (cloud-in-cell weights). A layer is the slab
// [z_k, z_k + dz] of the horizontal area A = L x W (W = 1 d in quasi-2D).
// Why two weightings: the drag is evaluated with u at the grain centre, and in
// the bed u varies on lambda_b ~ 0.2 d < d/2; spreading the drag over the
// whole sphere would pair a grain's drag with fluid velocities up to ~10x
// off the one it was computed with, and the column's linearised drag
// (column.hpp) becomes a poor Jacobian: the first coupled water runs built
// that way diverged in the start-up iterations.
// At the end of a block (one fluid interval) the block means are
//   phi_k = sum V_p w_pk / (n A dz)                         (volume fraction)
//   D_k   = sum f_drag,x c_pk / (n A dz)                    (eq:F without Archimedes)
//   G_k   = sum dfx/du c_pk / (n A dz)
// in column units (flow.hpp). The time averaging and the linearisation live
// on the column's evaluation points (column.hpp, ColumnFeedback).
#include <algorithm>
#include <cstddef>
#include <vector>

namespace sedrans::core {
class CheckpointWriter;
class CheckpointReader;
}  // namespace sedrans::core

namespace sedrans::coupling {

struct BinGrid {
  double z0 = 0.0;    // bottom of the first layer [d] (DEM coordinates)
  double dz = 0.1;    // layer thickness [d]
  std::size_t n = 0;  // number of layers
  double area = 100;  // A = L W [d^2]
  double centre(std::size_t k) const { return z0 + (static_cast<double>(k) + 0.5) * dz; }
  double top() const { return z0 + static_cast<double>(n) * dz; }
};

// Sphere-slice weights: calls add(k, w) for each layer k the sphere (centre
// zc, radius r) overlaps, w = slice volume / sphere volume (sum = 1 inside
// the grid). Layers outside the grid are skipped.
template <class Add>
inline void for_each_slice(const BinGrid& g, double zc, double r, Add&& add) {
  const double lo = (zc - r - g.z0) / g.dz, hi = (zc + r - g.z0) / g.dz;
  if (hi < 0.0 || lo >= static_cast<double>(g.n)) return;
  const long k0 = lo < 0.0 ? 0 : static_cast<long>(lo);
  const long k1 = std::min(static_cast<long>(g.n) - 1, static_cast<long>(hi));
  const double inv = 0.75 / (r * r * r);  // 1/((4/3) r^3), pi cancels
  double prev = -r;
  for (long k = k0; k <= k1; ++k) {
    double h2 = g.z0 + static_cast<double>(k + 1) * g.dz - zc;
    if (h2 > r) h2 = r;
    const double h1 = k == k0 ? std::max(-r, g.z0 + static_cast<double>(k) * g.dz - zc) : prev;
    // volume of the slice between heights h1 < h2 (from the centre), / pi
    const double v = r * r * (h2 - h1) - (h2 * h2 * h2 - h1 * h1 * h1) / 3.0;
    add(static_cast<std::size_t>(k), v * inv);
    prev = h2;
  }
}

class FeedbackBins {
 public:
  FeedbackBins() = default;
  FeedbackBins(BinGrid grid, double force_density_to_column, double u_star);

  const BinGrid& grid() const { return g_; }
  // One grain of one sample: centre zc, radius r, volume V [d^3], drag fx
  // [m g], dfx/du [m g/sqrt(g d)].
  void add(double zc, double r, double volume, double fx, double dfx_du);
  void end_sample() { ++samples_; }
  long block_samples() const { return samples_; }
  // Close the block: the block means (column units) replace the previous
  // ones and the raw sums restart. Returns false if the block was empty.
  bool close_block();

  // Means of the last closed block, column units, per layer.
  const std::vector<double>& phi() const { return bphi_; }
  const std::vector<double>& drag() const { return bd_; }
  const std::vector<double>& sensitivity() const { return bg_; }  // dD/du per u_*
  // Linear interpolation between layer centres (0 above the grid, the first
  // layer's value below it: the bed continues downward).
  double at(const std::vector<double>& v, double z) const;

  // Checkpoint (coupling/solver_io.cpp): the open block's raw sums, the last
  // block means and the sample count; load() checks the grid matches.
  void save(core::CheckpointWriter& w) const;
  void load(core::CheckpointReader& r);

 private:
  BinGrid g_;
  double to_col_ = 1.0, u_star_ = 1.0;
  std::vector<double> vol_, fx_, gx_;    // raw sums of the open block
  std::vector<double> bd_, bg_, bphi_;   // last block means
  long samples_ = 0;
};

}  // namespace sedrans::coupling
