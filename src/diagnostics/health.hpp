#pragma once
// Blow-up detection during a run: a non-finite position or velocity, an
// overlap deeper than a stated fraction of d, or a grain leaving the domain
// (below the base or above the top of the fluid column) stops the run with a
// NumericalError naming the time, the grain (tag) and the likely cause.
#include <string>

#include "dem/system.hpp"

namespace sedrans::diagnostics {

struct HealthLimits {
  // [d] deepest allowed grain-grain overlap. Not a physics tolerance: with the
  // paper's k = 5000 m g/d an impact at v overlaps v sqrt(m_eff/k) ~ 0.01 v d,
  // i.e. 0.2-0.5 d for saltation impacts at 20-50 sqrt(g d) (a fact of the
  // soft-sphere model); 0.9 d means grains are passing through each other.
  double max_overlap = 0.9;
  double z_min = -1e300;       // [d] a grain below this has fallen through the base
  double z_max = 1e300;        // [d] a grain above this has left the fluid column
  double max_speed = 1e4;      // [sqrt(g d)] faster than any physical grain in these scenes
};

// Throws NumericalError on the first problem found; cheap (one pass, O(N)),
// except the overlap check, which uses the neighbour list.
void check_health(const dem::System& sys, const HealthLimits& lim);

}  // namespace sedrans::diagnostics
