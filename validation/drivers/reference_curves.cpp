#include "reference_curves.hpp"

#include <cmath>
#include <sstream>

#include "core/output.hpp"
#include "fluid/smooth_wall.hpp"
#include "fluid/static_bed.hpp"

namespace sedrans::validation {

std::vector<ReferenceCurve> compute_reference_curves(bool fast) {
  std::vector<ReferenceCurve> out;
  // Regression tolerance: the solves run at rel_tol 1e-10, so a fresh
  // computation on another machine or compiler agrees to ~1e-9; 1e-7 leaves
  // room for libm differences while catching any change of physics or numerics.
  const double rtol = 1e-7, atol = 1e-12;
  const std::string why = "solver rel_tol 1e-10; 1e-7 absorbs libm/compiler differences, catches any model change";

  const auto zs = fluid::log_spaced(0.1, 1e5, fast ? 25 : 61);
  for (auto kind : {fluid::ClosureKind::van_driest, fluid::ClosureKind::differential}) {
    fluid::SmoothWallCase c;
    c.closure.kind = kind;
    const auto r = fluid::solve_smooth_wall(c);
    ReferenceCurve rc;
    rc.name = kind == fluid::ClosureKind::van_driest ? "smooth_wall_van_driest" : "smooth_wall_differential";
    rc.title = "smooth wall u+(z+), closure " + std::string(fluid::closure_name(kind)) + " (kappa 0.4, R_vD 26, R_c 7)";
    rc.x_label = "z_plus[-]";
    rc.y_label = "u_plus[-]";
    rc.rtol = rtol;
    rc.atol = atol;
    rc.tolerance_reason = why;
    for (double z : zs) {
      rc.x.push_back(z);
      rc.y.push_back(fluid::interpolate(r.profile.z, r.profile.u, z, fluid::Interpolation::log_z));
    }
    out.push_back(std::move(rc));
  }

  ReferenceCurve z0;
  z0.name = "z0_vs_re_star";
  z0.title = "static bed z0/d against Re* (erfc phi, phi_b 0.6, w 0.5 d, z_s -5 d)";
  z0.x_label = "Re_star[-]";
  z0.y_label = "z0_over_d[-]";
  z0.rtol = 1e-6;  // shooting tolerance 1e-10 on ln tau; z0 is read from a log fit
  z0.atol = 1e-12;
  z0.tolerance_reason = "shooting to 1e-10 on ln tau_top; 1e-6 absorbs libm differences";
  std::vector<double> res = fast ? std::vector<double>{0.1, 10.0, 1000.0} : std::vector<double>{0.1, 0.3, 1, 3, 10, 30, 100, 300, 1000, 3000, 10000};
  fluid::StaticBedCase base;
  for (const auto& p : fluid::sweep_z0(base, res)) {
    z0.x.push_back(p.re_star);
    z0.y.push_back(p.z0_over_d);
  }
  out.push_back(std::move(z0));
  return out;
}

std::string reference_curve_file(const ReferenceCurve& c, const std::string& provenance) {
  core::Table t;
  t.title = c.title;
  t.comments = {provenance, "regression tolerance: |a - b| <= " + core::format_double(c.rtol) + " |b| + " + core::format_double(c.atol) +
                                " (" + c.tolerance_reason + ")"};
  t.columns = {c.x_label, c.y_label};
  for (std::size_t i = 0; i < c.x.size(); ++i) t.rows.push_back({c.x[i], c.y[i]});
  return t.to_string();
}

}  // namespace sedrans::validation
