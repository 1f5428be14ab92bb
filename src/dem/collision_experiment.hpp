#pragma once
// A binary collision experiment: grain 0 hits grain 1 (or a fixed grain, or
// the floor) with no gravity, and the measured restitution and contact
// duration are returned. Used by the verification tests (tests/dem) and by
// the collision validation driver (work-precision in dt/t_c), so both run the
// same experiment.
#include "dem/system.hpp"

namespace sedrans::dem {

inline Domain collision_box_3d(double L = 20.0, double W = 20.0) {
  Domain d;
  d.layout = Layout::periodic_3d;
  d.length_x = L;
  d.width_y = W;
  d.gravity = {0, 0, 0};
  return d;
}

struct Collision {
  double restitution;   // -v_n(after)/v_n(before)
  double contact_time;  // interpolated zero crossings of the gap
  Vec3 v_after;         // velocity of grain 0 after the contact
  Vec3 w_after;         // its angular velocity
};

// Reduced mass m_eff [m] of grain 0 (diameter d0) against grain 1 (d1), or
// against a fixed grain or the floor (fixed1, or d1 <= 0: m_eff = m_0).
inline double collision_reduced_mass(double d0, double d1, bool fixed1) {
  const double m0 = d0 * d0 * d0, m1 = d1 <= 0.0 || fixed1 ? 0.0 : d1 * d1 * d1;
  return m1 > 0 ? m0 * m1 / (m0 + m1) : m0;
}

// Grain 0 (diameter d0) hits grain 1 (diameter d1, or a fixed grain, or the
// floor when d1 <= 0) head-on or obliquely, with no gravity. The normal is z.
inline Collision collide(const ContactModel& m, double d0, double d1, bool fixed1, double vn0, double vt0,
                         int steps_per_tc, Layout layout = Layout::periodic_3d) {
  Domain dom = collision_box_3d();
  dom.layout = layout;
  const bool floor = d1 <= 0.0;
  if (floor) dom.floor_z = 0.0;
  // the contact time of this collision, for the step size only
  const double R = floor ? 0.5 * d0 : 0.25 * d0 * d1 / (0.5 * (d0 + d1));  // r_0 r_1/(r_0 + r_1)
  const double tc = m.contact_time(collision_reduced_mass(d0, d1, fixed1), R, vn0);
  System sys(dom, m, tc / steps_per_tc);
  const double gap0 = 0.01;
  const double zc = floor ? 0.5 * d0 + gap0 : 5.0 + 0.5 * (d0 + d1) + gap0;
  sys.add({10.0, 10.0, zc}, d0, {vt0, 0.0, -vn0});
  if (!floor) sys.add({10.0, 10.0, 5.0}, d1, {}, {}, fixed1);
  auto gap = [&] {
    const auto& p = sys.particles();
    return floor ? p.pos[0].z - p.pos[0].r : p.pos[0].z - p.pos[1].z - p.pos[0].r - p.pos[1].r;
  };
  auto vrel = [&] {
    const auto& p = sys.particles();
    return floor ? p.mot[0].vz : p.mot[0].vz - p.mot[1].vz;
  };
  double g_prev = gap(), t_start = -1, t_end = -1;
  while (true) {
    sys.step();
    const double g = gap();
    if (t_start < 0 && g <= 0) t_start = sys.time() - sys.dt() * g / (g - g_prev) ;
    if (t_start >= 0 && g > 0 && g_prev <= 0) { t_end = sys.time() - sys.dt() * g / (g - g_prev); break; }
    g_prev = g;
    if (sys.time() > 1e3 * tc) break;
  }
  sys.run(5);
  const auto& p = sys.particles();
  return {vrel() / vn0, t_end - t_start, p.velocity(0), p.omega(0)};
}

}  // namespace sedrans::dem
