// The table of scene sections and keys: the single place where a scene key is
// declared (type, unit, default, range, meaning). Adding a component costs a
// section here, a runner and a test.
#include <filesystem>

#include "scene/schema.hpp"

namespace sedrans::scene {

namespace {
KeySpec real(std::string name, std::string unit, std::string def, double lo, double hi, std::string doc,
             bool lo_open = false, bool hi_open = false) {
  KeySpec k;
  k.name = std::move(name);
  k.type = KeyType::Real;
  k.unit = std::move(unit);
  k.default_value = std::move(def);
  k.min = lo;
  k.max = hi;
  k.min_open = lo_open;
  k.max_open = hi_open;
  k.doc = std::move(doc);
  return k;
}
KeySpec choice(std::string name, std::string def, std::vector<std::string> choices, std::string doc) {
  KeySpec k;
  k.name = std::move(name);
  k.type = KeyType::String;
  k.unit = "-";
  k.default_value = "\"" + def + "\"";
  k.choices = std::move(choices);
  k.doc = std::move(doc);
  return k;
}
KeySpec text(std::string name, std::string def, std::string doc) {
  KeySpec k;
  k.name = std::move(name);
  k.type = KeyType::String;
  k.unit = "-";
  k.default_value = "\"" + def + "\"";
  k.doc = std::move(doc);
  return k;
}
constexpr double kInf = 1e308;

// Closure constants shared by every fluid section (paper eq:l, eq:l2).
std::vector<KeySpec> closure_keys() {
  return {
      real("kappa", "-", "0.4", 0.0, 1.0, "von Karman constant (paper: kappa ~ 0.4)", true, true),
      real("R_c", "-", "7.0", 0.0, kInf, "critical Reynolds number of the differential mixing length eq:l (paper: 7)", true),
  };
}
}  // namespace

const std::vector<SectionSpec>& section_specs() {
  static const std::vector<SectionSpec> specs = [] {
    std::vector<SectionSpec> v;

    SectionSpec smooth{"smooth_wall",
                       "Turbulent flow over a smooth wall in wall units (paper section 'Smooth surface', figure figUwall). "
                       "Builds no grains and no coupling.",
                       true, {}};
    smooth.keys = {
        choice("closure", "differential", {"differential", "van_driest"},
               "mixing-length closure: the paper's differential eq:l or van Driest's eq:l2"),
        real("R_vD", "-", "26.0", 0.0, kInf, "van Driest damping constant of eq:l2 (paper: 26)", true),
        real("z_plus_max", "nu/u*", "1e5", 100.0, 1e9, "top of the column in wall units; the log-law intercept is read from its far field"),
    };
    for (auto& k : closure_keys()) smooth.keys.push_back(k);
    smooth.uses = {"solver", "output"};
    v.push_back(smooth);

    SectionSpec bed{"static_bed",
                    "Turbulent flow over and through a static granular bed (paper section 'Static bed', figure fig_z0). "
                    "The bed enters only through its volume-fraction profile phi(z). Builds no grains.",
                    true, {}};
    bed.keys = {
        real("Re_star", "-", "10.0", 0.0, 1e6, "shear Reynolds number Re* = d u*/nu", true),
        real("phi_b", "-", "0.6", 0.0, 0.74, "bed volume fraction (random close packing ~0.64; 0.74 is the densest packing of spheres)", true),
        choice("profile", "erfc", {"erfc", "file"}, "phi(z): (phi_b/2) erfc(z/w) or a measured table (z [d], phi) from profile_file"),
        real("profile_width", "d", "0.5", 0.0, 10.0, "width w of the analytic erfc profile", true),
        text("profile_file", "", "two-column table (z [d], phi) used when profile = \"file\"; z = 0 where phi = phi_b/2"),
        real("z_start", "d", "-5.0", -50.0, 0.0, "start of the integration inside the bed (paper: 4-5 grains deep)", false, true),
        real("cd_inf", "-", "0.5", 0.0, kInf, "turbulent-limit drag coefficient of CdofR", true),
        real("R_u_c", "-", "24.0", 0.0, kInf, "transitional particle Reynolds number of CdofR", true),
    };
    for (auto& k : closure_keys()) bed.keys.push_back(k);
    bed.uses = {"solver", "output"};
    v.push_back(bed);

    SectionSpec solver{"solver", "ODE integration of the fluid column (GSL gsl_odeiv2).", false, {}};
    solver.keys = {
        choice("stepper", "rk8pd", {"rk8pd", "rkf45", "rkck", "rk4imp", "rk2imp", "bsimp", "msbdf"},
               "GSL stepper: explicit adaptive (rk8pd, rkf45, rkck) or implicit with Jacobian (rk4imp, rk2imp, bsimp, msbdf)"),
        real("rel_tol", "-", "1e-8", 1e-14, 0.1, "relative error tolerance per step"),
        real("abs_tol", "-", "1e-12", 0.0, 0.1, "absolute error tolerance per step", true),
        real("dz_fraction", "-", "0.05", 1e-4, 0.5,
             "mesh step as a fraction of min(lambda_b, nu/u*); above 0.5 the grid cannot resolve the penetration or viscous length"),
    };
    v.push_back(solver);

    SectionSpec out{"output", "What a run writes beside summary.json.", false, {}};
    out.keys = {
        real("profile_points", "-", "400", 10, 1e6, "number of rows in the profile table (log-spaced where the column is)"),
    };
    v.push_back(out);
    return v;
  }();
  return specs;
}

std::vector<Problem> cross_checks(const Scene& s) {
  std::vector<Problem> p;
  if (s.has("static_bed")) {
    const auto& sec = s.sections.at("static_bed");
    if (sec.at("profile").str == "file") {
      const auto& f = sec.at("profile_file");
      if (f.str.empty())
        p.push_back({f.origin, "static_bed.profile_file", "\"\"", "profile = \"file\" needs a profile_file (two columns z [d], phi)"});
      else if (!std::filesystem::exists(f.str))
        p.push_back({f.origin, "static_bed.profile_file", f.literal(), "file not found; give a path relative to where sedrans runs"});
    }
  }
  return p;
}

}  // namespace sedrans::scene
