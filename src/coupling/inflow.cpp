#include "coupling/inflow.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"
#include "coupling/dem_access.hpp"

namespace sedrans::coupling {

void InflowSpec::validate(double length_x) const {
  std::ostringstream e;
  if (!(width > 0.0 && width < 0.5 * length_x)) e << "width = " << width << " (allowed (0, L/2) d); ";
  if (!(x0 >= 0.0 && x0 < length_x)) e << "x0 = " << x0 << " (allowed [0, L) d); ";
  if (!(cut > -1.0 && cut < 3.0)) e << "cut = " << cut << " (allowed (-1, 3) d); ";
  if (!(recycle_interval > 0.0)) e << "recycle_interval = " << recycle_interval << " (allowed > 0 sqrt(d/g)); ";
  if (!(bin >= 1.0 && bin < 0.25 * length_x)) e << "bin = " << bin << " (allowed [1, L/4) d); ";
  if (!e.str().empty()) throw InputError("inflow strip: " + e.str());
}

InflowStrip::InflowStrip(dem::System& sys, const InflowSpec& spec, double z_surface)
    : p_(&sys.mutable_particles()), spec_(spec), z_surface_(z_surface), z_cut_(z_surface + spec.cut),
      length_(sys.domain().length_x) {
  spec_.validate(length_);
  recycle_every_ = std::max(1L, std::lround(spec_.recycle_interval / sys.dt()));
}

bool InflowStrip::in_strip(double x) const {
  double u = std::fmod(x - spec_.x0, length_);
  if (u < 0.0) u += length_;
  return u < spec_.width;
}

double InflowStrip::downstream(double x) const {
  double u = std::fmod(x - spec_.x0 - spec_.width, length_);
  if (u < 0.0) u += length_;
  return u;
}

void InflowStrip::apply(dem::System& sys) {
  auto& p = *p_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto g = dem_access::grain(p, i);
    if (!g.mobile || !in_strip(g.x)) continue;
    dem_access::hold(p, i);
    ++stats_.held;
  }
  if (spec_.refill && ++steps_ % recycle_every_ == 0) recycle(sys);
}

void InflowStrip::recycle(dem::System& sys) {
  auto& p = *p_;
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto g = dem_access::grain(p, i);
    if (g.mobile && in_strip(g.x) && g.z > z_cut_) out.push_back(i);
  }
  if (out.empty()) return;
  // bed volume below z_cut per x-bin downstream of the strip
  const double span = length_ - spec_.width;
  const auto nb = static_cast<std::size_t>(std::floor(span / spec_.bin));
  const double bw = span / static_cast<double>(nb);
  std::vector<double> vol(nb, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto g = dem_access::grain(p, i);
    if (!g.mobile || g.z > z_cut_ || in_strip(g.x)) continue;
    const auto k = std::min(nb - 1, static_cast<std::size_t>(downstream(g.x) / bw));
    vol[k] += g.r * g.r * g.r;
  }
  auto& pm = sys.mutable_particles();  // positions change: rebuild before the next step
  for (std::size_t i : out) {
    const std::size_t k = static_cast<std::size_t>(std::min_element(vol.begin(), vol.end()) - vol.begin());
    rng_ ^= rng_ << 13; rng_ ^= rng_ >> 7; rng_ ^= rng_ << 17;  // xorshift64
    const double u01 = static_cast<double>(rng_ >> 11) * 0x1.0p-53;
    double x = spec_.x0 + spec_.width + (static_cast<double>(k) + u01) * bw;
    x = std::fmod(x, length_);
    const double r = pm.pos[i].r;
    // on top of every grain whose sphere overlaps the vertical line through x
    double z = z_surface_ - 2.0;
    for (std::size_t j = 0; j < pm.size(); ++j) {
      if (j == i) continue;
      double dx = std::fabs(pm.pos[j].x - x);
      dx = std::min(dx, length_ - dx);
      const double rr = pm.pos[j].r + r;
      if (dx >= rr) continue;
      double dy = 0.0;
      if (sys.domain().is_3d()) {
        dy = std::fabs(pm.pos[j].y - pm.pos[i].y);
        dy = std::min(dy, sys.domain().width_y - dy);
        if (dx * dx + dy * dy >= rr * rr) continue;
      }
      z = std::max(z, pm.pos[j].z + std::sqrt(rr * rr - dx * dx - dy * dy) + 0.01);
    }
    dem_access::move_to(pm, i, x, pm.pos[i].y, z);
    dem_access::hold(pm, i);
    vol[k] += r * r * r;
    ++stats_.recycled;
  }
}

}  // namespace sedrans::coupling
