#include "dem/particles.hpp"

#include <algorithm>
#include <sstream>

#include "core/errors.hpp"

namespace sedrans::dem {

std::size_t Particles::add(Vec3 p, double diameter, Vec3 vel, Vec3 om, bool is_fixed) {
  if (!(diameter > 0.0)) {
    std::ostringstream s;
    s << "particle " << size() << ": diameter " << diameter
      << " is not positive (allowed: > 0, in units of the mean diameter d)";
    throw InputError(s.str());
  }
  if (size() >= max_grains) {
    std::ostringstream s;
    s << "particle " << size() << ": too many grains (allowed: at most " << max_grains
      << "; the neighbour lists hold 8 times a grain's index in 32 bits)";
    throw InputError(s.str());
  }
  const double r = 0.5 * diameter;
  const double m = diameter * diameter * diameter;        // (d_i/d)^3 m
  const double inertia = m * diameter * diameter / 10.0;  // I = m d^2/10
  pos.push_back({p.x, p.y, p.z, r});
  if (is_fixed) mot.push_back({0, 0, 0, 0, 0, 0, 0, 0});
  else mot.push_back({vel.x, vel.y, vel.z, r * om.x, r * om.y, r * om.z, 1.0 / m, r * r * (1.0 / inertia)});
  load.push_back({0, 0, 0, 0, 0, 0, 0, 0});
  mass.push_back(m);
  fixed.push_back(is_fixed ? 1 : 0);
  tag.push_back(static_cast<std::uint32_t>(tag.size()));
  return size() - 1;
}

std::vector<double> Particles::diameters() const {
  std::vector<double> d(size());
  for (std::size_t i = 0; i < size(); ++i) d[i] = 2.0 * pos[i].r;
  return d;
}

std::size_t Particles::mobile_count() const {
  return static_cast<std::size_t>(std::count(fixed.begin(), fixed.end(), 0));
}

double Particles::max_radius() const {
  double r = 0;
  for (const auto& q : pos) r = std::max(r, q.r);
  return r;
}

}  // namespace sedrans::dem
