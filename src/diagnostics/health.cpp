#include "diagnostics/health.hpp"

#include <cmath>
#include <sstream>

#include "coupling/dem_access.hpp"
#include "core/errors.hpp"

namespace sedrans::diagnostics {

namespace {
[[noreturn]] void fail(const dem::System& sys, std::size_t i, const std::string& what, const std::string& cause) {
  std::ostringstream os;
  const auto& p = sys.particles();
  os << "run stopped at t = " << sys.time() << " sqrt(d/g) (step " << sys.step_count() << "): grain " << p.tag[i] << " "
     << what << "; likely cause: " << cause;
  throw NumericalError(os.str());
}
}  // namespace

void check_health(const dem::System& sys, const HealthLimits& lim) {
  const auto& p = sys.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto g = coupling::dem_access::grain(p, i);
    if (!std::isfinite(g.x) || !std::isfinite(g.z) || !std::isfinite(g.vx) || !std::isfinite(g.vz))
      fail(sys, i, "has a non-finite position or velocity",
           "time step above the stability limit of the contact law (dt > t_c / a few) or a fluid force blow-up");
    if (g.z < lim.z_min)
      fail(sys, i, "fell below the base (z = " + std::to_string(g.z) + " d)",
           "contacts too soft for the load (k_n), or a time step so large that grains pass through each other");
    if (g.z > lim.z_max)
      fail(sys, i, "left the top of the fluid column (z = " + std::to_string(g.z) + " d)",
           "Theta far above the range of the scene, or a domain too low (raise coupling.layer_height and coupling.z_top)");
    if (std::hypot(g.vx, g.vz) > lim.max_speed)
      fail(sys, i, "moves at " + std::to_string(std::hypot(g.vx, g.vz)) + " sqrt(g d)",
           "an instability: check the time step (contact.steps_per_contact) and the coupling schedule");
  }
  // Deepest overlap over the neighbour pairs (same periodic images as the contact code).
  const auto& nl = sys.neighbor_list();
  const double L = sys.domain().length_x, W = sys.domain().width_y;
  const bool y_periodic = sys.domain().is_3d();
  for (std::size_t i = 0; i + 1 < nl.start.size(); ++i) {
    const auto a = coupling::dem_access::grain(p, i);
    for (std::uint32_t k = nl.start[i]; k < nl.start[i + 1]; ++k) {
      const auto b = coupling::dem_access::grain(p, nl.nbr[k]);
      double dx = a.x - b.x, dy = a.y - b.y;
      dx -= L * std::round(dx / L);
      if (y_periodic) dy -= W * std::round(dy / W);
      const double dz = a.z - b.z;
      const double overlap = a.r + b.r - std::sqrt(dx * dx + dy * dy + dz * dz);
      if (overlap > lim.max_overlap)
        fail(sys, i, "overlaps grain " + std::to_string(p.tag[nl.nbr[k]]) + " by " + std::to_string(overlap) + " d",
             "contact stiffness too low for the load or an impact too fast for the time step");
    }
  }
}

}  // namespace sedrans::diagnostics
