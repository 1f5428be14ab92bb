#include "coupling/feedback.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace sedrans::coupling {

FeedbackBins::FeedbackBins(BinGrid grid, double to_col, double u_star)
    : g_(grid), to_col_(to_col), u_star_(u_star) {
  if (g_.n < 2 || !(g_.dz > 0.0) || !(g_.area > 0.0))
    throw InputError("feedback bins: need n >= 2 layers, dz > 0 and area > 0");
  for (auto* v : {&vol_, &fx_, &gx_, &bd_, &bg_, &bphi_}) v->assign(g_.n, 0.0);
}

namespace {
// The volume part of FeedbackBins::add: the for_each_slice weights times the
// grain volume, added into vol[k0..k1]. Each layer's slice is computed from
// its own two faces, clamped to the sphere (no running boundary as in
// for_each_slice), so the loop over the ~2r/dz + 1 layers has no carried
// dependency and vectorises (AVX-512 / AVX2 / SSE2 clones chosen at run
// time). Called for every mobile grain of every sample, so its cost shows in
// a coupled run.
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
void add_slices(double* __restrict vol, long k0, long k1, double base, double dz, double r, double c) {
  const double r2 = r * r, third = 1.0 / 3.0;
  for (long k = k0; k <= k1; ++k) {
    const double h1 = std::clamp(base + static_cast<double>(k) * dz, -r, r);
    const double h2 = std::clamp(base + static_cast<double>(k + 1) * dz, -r, r);
    vol[k] += c * (r2 * (h2 - h1) - (h2 * h2 * h2 - h1 * h1 * h1) * third);
  }
}
}  // namespace

void FeedbackBins::add(double zc, double r, double volume, double fx, double dfx_du) {
  const double inv_dz = 1.0 / g_.dz;
  const double lo = (zc - r - g_.z0) * inv_dz, hi = (zc + r - g_.z0) * inv_dz;
  if (hi >= 0.0 && lo < static_cast<double>(g_.n)) {
    const long k0 = lo < 0.0 ? 0 : static_cast<long>(lo);
    const long k1 = std::min(static_cast<long>(g_.n) - 1, static_cast<long>(hi));
    // slice volume / pi between heights h1 < h2 from the centre, times
    // volume / ((4/3) r^3) (pi cancels): the slice's share of the volume
    add_slices(vol_.data(), k0, k1, g_.z0 - zc, g_.dz, r, volume * 0.75 / (r * r * r));
  }
  // cloud-in-cell on the layer centres
  const double t = (zc - g_.z0) * inv_dz - 0.5;
  const double last = static_cast<double>(g_.n) - 1.0;
  if (t < 0.0 || t > last) {
    if (t > -0.5 && t < last + 0.5) {
      const std::size_t k = t < 0.0 ? 0 : g_.n - 1;
      fx_[k] += fx; gx_[k] += dfx_du;
    }
    return;
  }
  auto k = static_cast<std::size_t>(t);
  if (k >= g_.n - 1) k = g_.n - 2;
  const double w1 = t - static_cast<double>(k), w0 = 1.0 - w1;
  fx_[k] += w0 * fx; gx_[k] += w0 * dfx_du;
  fx_[k + 1] += w1 * fx; gx_[k + 1] += w1 * dfx_du;
}

bool FeedbackBins::close_block() {
  if (samples_ == 0) return false;
  const double norm = 1.0 / (static_cast<double>(samples_) * g_.area * g_.dz);
  for (std::size_t k = 0; k < g_.n; ++k) {
    bphi_[k] = vol_[k] * norm;
    bd_[k] = fx_[k] * norm * to_col_;
    bg_[k] = gx_[k] * norm * to_col_ * u_star_;  // per u_* of fluid velocity
    vol_[k] = fx_[k] = gx_[k] = 0.0;
  }
  samples_ = 0;
  return true;
}

double FeedbackBins::at(const std::vector<double>& v, double z) const {
  const double t = (z - g_.z0) / g_.dz - 0.5;
  const double last = static_cast<double>(g_.n) - 0.5;
  if (t >= last) return 0.0;
  if (t <= 0.0) return v[0];
  const auto k = static_cast<std::size_t>(t);
  const std::size_t k1 = std::min(k + 1, g_.n - 1);
  const double w = t - static_cast<double>(k);
  return v[k] + w * (v[k1] - v[k]);
}

}  // namespace sedrans::coupling
