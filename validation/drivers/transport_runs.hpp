#pragma once
// Helpers shared by the coupled-transport validation drivers
// (validate_saturation, validate_density_sweep): the scene files of
// validation/scenes loaded through the scene layer (same conversion as
// `sedrans run`), the bulk moments of the grains with the definitions of
// src/diagnostics/transport.hpp (defqsatnum, defnumn, defnumup, flux-weighted
// <w^2>), and small statistics.
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "coupling/dem_access.hpp"
#include "coupling/solver.hpp"
#include "scene/schema.hpp"
#include "scene/transport_case.hpp"

namespace sedrans::validation {

inline scene::TransportCase load_transport(const std::string& scene_name, const std::vector<std::string>& overrides) {
  const std::string path = std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/" + scene_name;
  return scene::transport_case(scene::load_scene(path, overrides));
}

struct Moments {
  double q = 0, n = 0, u_bar = 0, w2 = 0;
};

// q = (pi/6) sum v u/(A phi_b), n = (sum v u)^2/(A sum v u^2),
// u_bar = sum v u^2/sum v u, <w^2> = sum v u w^2/sum v u (v = (d_p/d)^3).
inline Moments bulk_moments(const coupling::CoupledSolver& s, double phi_b) {
  const auto& p = s.system().particles();
  double su = 0, su2 = 0, sw2 = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto g = coupling::dem_access::grain(p, i);
    if (!g.mobile) continue;
    const double v = 8.0 * g.r * g.r * g.r;
    su += v * g.vx;
    su2 += v * g.vx * g.vx;
    sw2 += v * g.vx * g.vz * g.vz;
  }
  Moments m;
  const double a = s.area();
  m.q = M_PI / 6.0 * su / (a * phi_b);
  m.n = su2 > 0 ? su * su / (a * su2) : 0.0;
  m.u_bar = su != 0 ? su2 / su : 0.0;
  m.w2 = su != 0 ? sw2 / su : 0.0;
  return m;
}

struct MeanErr {
  double mean = 0, err = 0;
};
// Mean and standard error of independent values (err NaN below 2 values).
inline MeanErr mean_err(const std::vector<double>& v) {
  MeanErr r;
  if (v.empty()) return r;
  for (double x : v) r.mean += x;
  r.mean /= static_cast<double>(v.size());
  if (v.size() < 2) { r.err = std::nan(""); return r; }
  double ss = 0;
  for (double x : v) ss += (x - r.mean) * (x - r.mean);
  r.err = std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
  return r;
}
// Jackknife standard error of an estimator from its leave-one-out values.
inline double jackknife_err(const std::vector<double>& loo) {
  const double n = static_cast<double>(loo.size());
  if (loo.size() < 2) return std::nan("");
  double m = 0;
  for (double x : loo) m += x;
  m /= n;
  double ss = 0;
  for (double x : loo) ss += (x - m) * (x - m);
  return std::sqrt((n - 1.0) / n * ss);
}

// The paper's dynamic threshold at the two ends of its sweep (figUthS,
// "Saturated flux": 0.12 at s = 2, 0.004 at s = 2000), interpolated as a
// power of s: only a first guess to place the Shields numbers of a run.
inline double theta_d_guess(double s) {
  const double a = std::log(0.004 / 0.12) / std::log(2000.0 / 2.0);
  return 0.12 * std::pow(s / 2.0, a);
}

// Three significant digits, for captions and notes.
inline std::string num3(double v) {
  std::ostringstream o;
  o.precision(3);
  o << v;
  return o.str();
}

// |ln(a/b)|/ln 2: <= 1 means a and b agree within a factor 2.
inline double factor2_metric(double a, double b) { return std::fabs(std::log(a / b)) / std::log(2.0); }

}  // namespace sedrans::validation
