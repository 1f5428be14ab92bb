#pragma once
// Simulation domain: periodic in x (length L); quasi-2D (paper layout: box
// L x 1d x H, motion in x-z, rotation about y) or 3D periodic in y (width W).
// Bottom: a rough base of fixed grains (particles with fixed = 1) and/or a
// flat frictional floor at z = floor_z (peer scene). Top: open.
#include <cmath>
#include <optional>
#include <sstream>

#include "core/errors.hpp"
#include "dem/vec3.hpp"

namespace sedrans::dem {

enum class Layout { quasi_2d, periodic_3d };

struct Domain {
  Layout layout = Layout::quasi_2d;
  double length_x = 100.0;  // L [d], periodic
  double width_y = 1.0;     // W [d]: periodic width in 3D; box thickness (1 d) in quasi-2D
  Vec3 gravity{0.0, 0.0, -1.0};  // [g]; tilt it for an inclined bed
  std::optional<double> floor_z;  // flat frictional floor (same contact law as grains)

  bool is_3d() const { return layout == Layout::periodic_3d; }
  // Periodic distance downstream from `from` to x, in [0, L): where x lies in
  // a window [from, from + w) of the periodic box is offset_x(x, from) < w.
  double offset_x(double x, double from) const { return periodic_offset(x, from, length_x); }
  static double periodic_offset(double x, double from, double L) {
    double u = std::fmod(x - from, L);
    if (u < 0.0) u += L;
    return u < L ? u : 0.0;  // (-tiny + L rounds to L)
  }
  void validate() const {
    if (!(length_x > 0) || !(width_y > 0)) {
      std::ostringstream s;
      s << "domain: length_x = " << length_x << ", width_y = " << width_y
        << " (allowed > 0, in units of d)";
      throw InputError(s.str());
    }
  }
};

}  // namespace sedrans::dem
