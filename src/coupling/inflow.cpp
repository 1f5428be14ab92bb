#include "coupling/inflow.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "core/errors.hpp"
#include "coupling/dem_access.hpp"

namespace sedrans::coupling {

void InflowSpec::validate(double length_x) const {
  std::ostringstream e;
  if (!(width > 0.0 && width < 0.5 * length_x)) e << "width = " << width << " (allowed (0, L/2) d); ";
  if (!(x0 >= 0.0 && x0 < length_x)) e << "x0 = " << x0 << " (allowed [0, L) d); ";
  if (!(catch_length >= 0.0 && catch_length < 0.25 * length_x))
    e << "catch_length = " << catch_length << " (allowed [0, L/4) d); ";
  if (!(cut > -1.0 && cut < 3.0)) e << "cut = " << cut << " (allowed (-1, 3) d); ";
  if (!(v_catch > 0.0)) e << "v_catch = " << v_catch << " (allowed > 0 sqrt(g d)); ";
  if (!(fixed_depth >= 0.0)) e << "fixed_depth = " << fixed_depth << " (allowed >= 0 d); ";
  if (!e.str().empty()) throw InputError("inflow strip: " + e.str());
}

InflowStrip::InflowStrip(CoupledSolver& solver, const InflowSpec& spec)
    : spec_(spec), domain_(solver.system().domain()) {
  spec_.validate(domain_.length_x);
  z_cut_ = solver.z_surface() + spec_.cut;
  z_park_ = solver.feedback().grid().top() + 10.0;
  spacing_ = 1.5 * 2.0 * std::max(0.5, solver.system().particles().max_radius());
  per_row_ = std::max(1L, static_cast<long>(std::floor(domain_.length_x / spacing_)));
  solver.set_still_band(spec_.x0, spec_.width);
  auto& p = solver.system().mutable_particles();
  const double z_fix = solver.z_surface() - spec_.fixed_depth;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto g = dem_access::grain(p, i);
    if (g.mobile && g.z < z_fix && (in_strip(g.x) || in_catch_zone(g.x))) {
      dem_access::park(p, i, g.x, g.z);  // fixed where it is
      ++stats_.fixed;
    }
  }
}

bool InflowStrip::in_strip(double x) const { return domain_.offset_x(x, spec_.x0) < spec_.width; }

bool InflowStrip::in_catch_zone(double x) const {
  return domain_.offset_x(x, spec_.x0 - spec_.catch_length) < spec_.catch_length + 0.5 * spec_.width;
}

double InflowStrip::downstream(double x) const { return domain_.offset_x(x, spec_.x0 + spec_.width); }

void InflowStrip::apply(dem::System& sys) {
  const auto& p = sys.particles();
  out_.clear();
  const double v2 = spec_.v_catch * spec_.v_catch;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto g = dem_access::grain(p, i);
    if (!g.mobile || !in_catch_zone(g.x)) continue;
    if (g.z > z_cut_ || g.vx * g.vx + g.vy * g.vy + g.vz * g.vz > v2) out_.push_back(i);
  }
  if (out_.empty()) return;
  auto& pm = sys.mutable_particles();
  for (std::size_t i : out_) {
    const long k = stats_.caught;
    const double x = spacing_ * (0.5 + static_cast<double>(k % per_row_));
    const double z = z_park_ + spacing_ * static_cast<double>(k / per_row_);
    dem_access::park(pm, i, x, z);
    const double r = pm.pos[i].r;
    stats_.caught_volume += 4.0 / 3.0 * M_PI * r * r * r;
    ++stats_.caught;
  }
}

void FeederSpec::validate(double length_x) const {
  std::ostringstream e;
  if (!(segment >= 1.0 && segment <= 0.25 * length_x)) e << "segment = " << segment << " (allowed [1, L/4] d); ";
  if (!(interval > 0.0)) e << "interval = " << interval << " (allowed > 0 sqrt(d/g)); ";
  if (!(max_rate > 0.0)) e << "max_rate = " << max_rate << " (allowed > 0 d/sqrt(d/g)); ";
  if (!e.str().empty()) throw InputError("bed feeder: " + e.str());
}

BedFeeder::BedFeeder(dem::System& sys, const InflowStrip& strip, double z_surface, double phi_b, const FeederSpec& spec)
    : spec_(spec), z_surface_(z_surface), phi_b_(phi_b), length_(sys.domain().length_x),
      width_(sys.domain().is_3d() ? sys.domain().width_y : 1.0) {
  spec_.validate(length_);
  if (!(phi_b > 0.0 && phi_b < 1.0)) throw InputError("bed feeder: phi_b must be in (0, 1)");
  nseg_ = static_cast<std::size_t>(std::max(1.0, std::floor(length_ / spec_.segment)));
  every_ = std::max(1L, std::lround(spec_.interval / sys.dt()));
  const auto& p = sys.particles();
  v0_ = volumes(p);
  lift_.assign(nseg_, 0.0);
  fed_.assign(nseg_, 0);
  for (std::size_t k = 0; k < nseg_; ++k) {
    const double xc = (static_cast<double>(k) + 0.5) * length_ / static_cast<double>(nseg_);
    fed_[k] = strip.in_strip(xc) || strip.in_catch_zone(xc) ? 0 : 1;
  }
  z0_.assign(p.size(), std::nan(""));
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.fixed[i] && p.pos[i].z < z_surface_) z0_.at(p.tag[i]) = p.pos[i].z;
}

std::vector<double> BedFeeder::volumes(const dem::Particles& p) const {
  std::vector<double> v(nseg_, 0.0);
  const double seg = length_ / static_cast<double>(nseg_);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto g = dem_access::grain(p, i);
    if (!g.mobile) continue;
    const auto k = std::min(nseg_ - 1, static_cast<std::size_t>(std::max(0.0, g.x) / seg));
    v[k] += 4.0 / 3.0 * M_PI * g.r * g.r * g.r;
  }
  return v;
}

void BedFeeder::apply(dem::System& sys) {
  if (++steps_ % every_ != 0) return;
  const double seg = length_ / static_cast<double>(nseg_);
  const auto v = volumes(sys.particles());
  const double step_max = spec_.max_rate * sys.dt() * static_cast<double>(every_);
  for (std::size_t k = 0; k < nseg_; ++k) {
    if (!fed_[k]) continue;
    const double target = std::max(0.0, (v0_[k] - v[k]) / (phi_b_ * seg * width_));
    lift_[k] = std::clamp(target, lift_[k] - step_max, lift_[k] + step_max);
  }
  ++updates_;
  // base grains: those recorded at construction (a grain added since has a
  // tag past the record and is not one)
  auto z0_of = [&](std::uint32_t tag) { return tag < z0_.size() ? z0_[tag] : std::nan(""); };
  const auto& p = sys.particles();
  bool moved = false;
  for (std::size_t i = 0; i < p.size() && !moved; ++i) {
    const double z0 = z0_of(p.tag[i]);
    if (std::isfinite(z0) && std::fabs(z0 + lift_at(p.pos[i].x) - p.pos[i].z) > 1e-4) moved = true;
  }
  if (!moved) return;
  auto& pm = sys.mutable_particles();
  for (std::size_t i = 0; i < pm.size(); ++i) {
    const double z0 = z0_of(pm.tag[i]);
    if (std::isfinite(z0)) pm.pos[i].z = z0 + lift_at(pm.pos[i].x);
  }
}

double BedFeeder::lift_at(double x) const {
  // linear between segment centres (periodic)
  const double t = x / (length_ / static_cast<double>(nseg_)) - 0.5;
  const double f = std::floor(t);
  const double w = t - f;
  const auto n = static_cast<long>(nseg_);
  const long k0 = ((static_cast<long>(f) % n) + n) % n, k1 = (k0 + 1) % n;
  return (1.0 - w) * lift_[static_cast<std::size_t>(k0)] + w * lift_[static_cast<std::size_t>(k1)];
}

double BedFeeder::max_lift() const { return *std::max_element(lift_.begin(), lift_.end()); }

double BedFeeder::mean_lift() const {
  return std::accumulate(lift_.begin(), lift_.end(), 0.0) / static_cast<double>(lift_.size());
}

}  // namespace sedrans::coupling
