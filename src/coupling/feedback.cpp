#include "coupling/feedback.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace sedrans::coupling {

FeedbackBins::FeedbackBins(BinGrid grid, double to_col, double u_star)
    : g_(grid), to_col_(to_col), u_star_(u_star) {
  if (g_.n == 0 || !(g_.dz > 0.0) || !(g_.area > 0.0))
    throw InputError("feedback bins: need n > 0 layers, dz > 0 and area > 0");
  for (auto* v : {&vol_, &fx_, &gx_, &bx_, &phi_, &a0_, &a1_, &d_, &bd_, &bphi_}) v->assign(g_.n, 0.0);
}

void FeedbackBins::add(double zc, double r, double volume, double fx, double dfx_du, double u_p) {
  for_each_slice(g_, zc, r, [&](std::size_t k, double w) { vol_[k] += volume * w; });
  // cloud-in-cell on the layer centres
  const double t = (zc - g_.z0) / g_.dz - 0.5;
  const double last = static_cast<double>(g_.n) - 1.0;
  if (t < 0.0 || t > last) {
    if (t > -0.5 && t < last + 0.5) {
      const std::size_t k = t < 0.0 ? 0 : g_.n - 1;
      fx_[k] += fx; gx_[k] += dfx_du; bx_[k] += fx - dfx_du * u_p;
    }
    return;
  }
  auto k = static_cast<std::size_t>(t);
  if (k >= g_.n - 1) k = g_.n - 2;
  const double w1 = t - static_cast<double>(k), w0 = 1.0 - w1;
  const double b = fx - dfx_du * u_p;
  fx_[k] += w0 * fx; gx_[k] += w0 * dfx_du; bx_[k] += w0 * b;
  fx_[k + 1] += w1 * fx; gx_[k + 1] += w1 * dfx_du; bx_[k + 1] += w1 * b;
}

void FeedbackBins::close_block(double a) {
  if (samples_ == 0) return;
  if (blocks_ == 0) a = 1.0;
  const double norm = 1.0 / (static_cast<double>(samples_) * g_.area * g_.dz);
  for (std::size_t k = 0; k < g_.n; ++k) {
    const double phi = vol_[k] * norm;
    const double D = fx_[k] * norm * to_col_;
    const double G = gx_[k] * norm * to_col_ * u_star_;  // per u_* of fluid velocity
    const double B = bx_[k] * norm * to_col_;
    bd_[k] = D;
    bphi_[k] = phi;
    phi_[k] += a * (phi - phi_[k]);
    d_[k] += a * (D - d_[k]);
    a0_[k] += a * (B - a0_[k]);
    a1_[k] += a * (G - a1_[k]);
    vol_[k] = fx_[k] = gx_[k] = bx_[k] = 0.0;
  }
  samples_ = 0;
  ++blocks_;
}

std::size_t FeedbackBins::occupied_top() const {
  for (std::size_t k = g_.n; k > 0; --k)
    if (phi_[k - 1] > 0.0) return k;
  return 0;
}

}  // namespace sedrans::coupling
