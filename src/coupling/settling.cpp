#include "coupling/settling.hpp"

#include <cmath>

#include "coupling/dem_access.hpp"
#include "coupling/fluid_force.hpp"
#include "dem/system.hpp"
#include "models/settling.hpp"

namespace sedrans::coupling {

SettlingResult run_settling(const SettlingCase& c) {
  c.flow.validate();
  if (!(c.diameter > 0.0)) throw InputError("settling: diameter must be > 0 d");
  SettlingResult r;
  // Model: W in sqrt((s-1) g d) for the grain's own diameter (Re scales as d^{3/2}).
  FlowParams fd = c.flow;
  fd.re = c.flow.re * std::pow(c.diameter, 1.5);
  r.w_model = models::settling_velocity(fd.s, fd.re, fd.drag).w * std::sqrt(c.diameter);
  r.relaxation_time = r.w_model / (1.0 - 1.0 / c.flow.s);
  r.duration = c.duration > 0.0 ? c.duration : 12.0 * r.relaxation_time;

  dem::Domain dom;
  dom.length_x = 10.0;
  dem::System sys(dom, dem::ContactModel::paper(), c.dt);
  sys.add({5.0, 0.5, 0.0}, c.diameter);
  const FluidForceLaw law = FluidForceLaw::from(c.flow);
  auto ext = [&law](const dem::Particles& p, double, dem::ForceView v) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto g = dem_access::grain(p, i);
      const auto f = fluid_force(law, 2.0 * g.r, g.vx, g.vy, g.vz, 0.0, 0.0);
      dem_access::add_force(v, i, f.drag_x + f.arch_x, f.drag_y, f.drag_z + f.arch_z);
    }
  };
  r.steps = std::lround(r.duration / sys.dt());
  for (long s = 0; s < r.steps; ++s) {
    sys.step(ext);
    if (s % c.record_every == 0) {
      r.t.push_back(sys.time());
      r.w.push_back(-dem_access::grain(sys.particles(), 0).vz);
    }
  }
  r.w_terminal = -dem_access::grain(sys.particles(), 0).vz;
  r.rel_error = r.w_terminal / r.w_model - 1.0;
  return r;
}

}  // namespace sedrans::coupling
