#pragma once
// Grain feedback on the fluid, binned per horizontal layer and time-averaged
// (paper eq:F, eq:ff, eq:taup).
//
// Each sample adds, for every mobile grain, its volume to the layers it
// overlaps (exact sphere-slice volumes: a bed of spheres gives a smooth
// phi(z)), and its drag (x), its drag sensitivity dfx/du and fx - (dfx/du) u_p
// (u_p: fluid velocity at the grain centre, where the drag was evaluated) to
// the two layers nearest its centre (cloud-in-cell weights). A layer is the
// slab [z_k, z_k + dz] of the horizontal area A = L x W (W = 1 d in quasi-2D).
// Why two weightings: the drag is evaluated with u at the grain centre, and in
// the bed u varies on lambda_b ~ 0.2 d < d/2, so spreading the drag over the
// sphere would pair it with a fluid velocity up to ~10x off, and the column's
// linearised drag (below) would no longer reproduce the measured one (a source
// term that the in-bed growing mode amplifies; see tests/coupling).
// At the end of a block (one fluid interval) the block means are
//   phi_k = sum V_p w_pk / (n A dz)                         (volume fraction)
//   D_k   = sum f_drag,x c_pk / (n A dz)                    (eq:F without Archimedes)
//   G_k   = sum dfx/du c_pk / (n A dz),  B_k = sum (fx - dfx/du u_p) c_pk / (n A dz)
// in column units (flow.hpp), and are folded into exponential moving averages
// with weight a = fluid_interval/averaging_time ("averaging window"):
//   X <- (1 - a) X + a X_block.
// The averaged feedback used by the column is the linearised drag density
//   D(z, u) = A0(z) + A1(z) u,  A0 = <B_k>,  A1 = <G_k>:
// at a steady state D(z_k, u) equals the measured mean drag density up to the
// cloud-in-cell interpolation error O((dz/lambda_b)^2/8).
// The grain-borne stress (eq:taup, Archimedes included through 1/(1-phi),
// eq:dtauf2) is tau_p(z) = int_z^inf <D>/(1 - phi) dz'.
#include <cstddef>
#include <vector>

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
  // [m g], dfx/du [m g/sqrt(g d)], fluid velocity at the centre u_p [sqrt(g d)].
  void add(double zc, double r, double volume, double fx, double dfx_du, double u_p);
  void end_sample() { ++samples_; }
  long block_samples() const { return samples_; }
  // Close the block; a = EMA weight in (0, 1] (1 replaces the averages).
  void close_block(double a);

  // averaged, column units
  const std::vector<double>& phi() const { return phi_; }
  const std::vector<double>& a0() const { return a0_; }
  const std::vector<double>& a1() const { return a1_; }
  const std::vector<double>& drag() const { return d_; }  // <D_k>
  // Last block means (for diagnostics), column units.
  const std::vector<double>& block_drag() const { return bd_; }
  const std::vector<double>& block_phi() const { return bphi_; }
  bool has_average() const { return blocks_ > 0; }
  // Highest layer holding grains in the averages (index + 1; 0 if none).
  std::size_t occupied_top() const;

 private:
  BinGrid g_;
  double to_col_ = 1.0, u_star_ = 1.0;
  std::vector<double> vol_, fx_, gx_, bx_;   // raw sums of the open block
  std::vector<double> phi_, a0_, a1_, d_;    // EMAs
  std::vector<double> bd_, bphi_;            // last block means
  long samples_ = 0;
  long blocks_ = 0;
};

}  // namespace sedrans::coupling
