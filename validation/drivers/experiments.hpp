#pragma once
// sedrans against published experiments (validate_experiments): the pieces
// that read what the transport drivers wrote and turn it into rows, kept
// here so that tests can feed them synthetic or perturbed inputs.
//
// Inputs (written by validate_transport_water / validate_transport_air in
// the same report folder):
//   <R>/transport_water/sweep.dat, <R>/transport_air/sweep.dat
//     one row per Theta; the header line "# [1]Theta [-] [2]sqrt(Theta) ..."
//     names the columns, "# Theta_d (this sweep) = X +- Y" the threshold;
//   <R>/transport_air/runs/*/transport_profile.dat
//     the steady profiles phi(z), vartheta(z), u_p(z) of each run, z = 0
//     where phi = phi_b/2 (the paper's convention).
// Experimental claims: data/external/transport_experiments/claims.tsv (see
// its README for the citations and what could not be confirmed).
//
// Units: the paper's (d, sqrt(g d)); SI only through models/conversions.hpp.
#include <cmath>
#include <filesystem>
#include <cctype>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/table.hpp"
#include "driver.hpp"
#include "models/conversions.hpp"
#include "models/fits.hpp"

namespace sedrans::validation::experiments {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A whitespace table read by core::parse_named_table, with the header forms
// of header_names below; `error` instead of an exception, so that a missing
// or unreadable input is a row of the report, not a crash.
struct NamedTable : core::NamedTable {
  std::string error;  // empty: read
  const std::vector<double>& col(const std::string& name) const { return column(name); }
};

// Column names from a header comment: every token "[k]name" in order (the
// stored full tier's form), or the tokens "name[unit]" of a "# columns:" line
// (docs/output.md), with the names this file uses for the renamed columns.
inline std::vector<std::string> header_names(const std::string& line) {
  std::vector<std::string> names;
  const std::string tag = "columns:";
  if (const std::size_t c = line.find(tag); c != std::string::npos) {
    std::istringstream ts(line.substr(c + tag.size()));
    std::string tok;
    while (ts >> tok) {
      std::string name = tok.substr(0, tok.find('['));
      if (name == "u_star") name = "u*";
      else if (name == "vartheta") name = "theta";
      else if (name == "sqrt_Theta") name = "sqrt(Theta)";
      names.push_back(name);
    }
    return names;
  }
  std::size_t i = 0;
  while ((i = line.find('[', i)) != std::string::npos) {
    const std::size_t close = line.find(']', i);
    if (close == std::string::npos) break;
    const std::string inside = line.substr(i + 1, close - i - 1);
    bool digits = !inside.empty();
    for (char c : inside) digits = digits && std::isdigit(static_cast<unsigned char>(c));
    i = close + 1;
    if (!digits) continue;  // a unit such as [-] or [sqrt(g d)]
    std::size_t end = line.find(' ', i);
    if (end == std::string::npos) end = line.size();
    names.push_back(line.substr(i, end - i));
  }
  return names;
}

// header_names as a core::ColumnHeader: the first comment line naming two
// columns or more (units are kept for the "# columns:" form only).
inline bool experiments_header(const std::string& comment, std::vector<std::string>& names, std::vector<std::string>& units) {
  auto n = header_names(comment);
  if (n.size() < 2) return false;
  units.clear();
  if (comment.rfind("columns:", 0) == 0) {
    std::vector<std::string> raw;
    core::columns_header(comment, raw, units);
  }
  names = std::move(n);
  return true;
}

inline NamedTable parse_named_table(std::istream& in, const std::string& file = "table") {
  NamedTable t;
  try {
    static_cast<core::NamedTable&>(t) = core::parse_named_table(in, file, experiments_header);
  } catch (const InputError& e) {
    t = NamedTable{};
    t.error = e.what();
  }
  return t;
}

inline NamedTable read_named_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) {
    NamedTable t;
    t.error = "not found";
    return t;
  }
  return parse_named_table(in, file.string());
}

// "key = X +- Y" (or "key = X") in the comments; NaN when absent.
inline std::pair<double, double> comment_value(const NamedTable& t, const std::string& key) {
  for (const auto& c : t.comments) {
    const auto k = c.find(key);
    if (k == std::string::npos) continue;
    const auto eq = c.find('=', k + key.size());
    if (eq == std::string::npos) continue;
    std::istringstream ls(c.substr(eq + 1));
    double x = kNaN, e = kNaN;
    std::string pm;
    if (!(ls >> x)) continue;
    if (ls >> pm && pm == "+-") ls >> e;
    return {x, e};
  }
  return {kNaN, kNaN};
}

// ---- experimental claims (data/external/transport_experiments/claims.tsv) --

struct Claim {
  std::string key;       // "saltation_decay_height", ...
  std::string source;    // short citation
  std::string quantity;  // what is measured
  std::string claim;     // the experiment's statement
  double classical_exponent = kNaN;  // exponent of u* in the classical scaling the claim contradicts
  double d_m = kNaN, rho_p = kNaN, rho_f = kNaN, nu_m2s = kNaN;  // the experiment's grains and fluid (SI; NaN: not known)
  double value = kNaN, value_err = kNaN;  // a published number with its stated uncertainty (NaN: none confirmed)
  std::string unit;      // of value
  std::string status;    // "confirmed" or why not
};

// Tab-separated, header line first; '#' lines are comments.
inline std::vector<Claim> parse_claims(std::istream& in, std::string& error) {
  std::vector<Claim> out;
  std::string line;
  bool header = true;
  auto num = [](const std::string& s) {
    if (s.empty() || s == "NaN" || s == "nan" || s == "-") return kNaN;
    return std::stod(s);
  };
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, '\t')) f.push_back(c);
    if (f.size() != 13) {
      error = "a line with " + std::to_string(f.size()) + " fields (13 expected): " + line.substr(0, 60);
      return {};
    }
    try {
      out.push_back({f[0], f[1], f[2], f[3], num(f[4]), num(f[5]), num(f[6]), num(f[7]), num(f[8]), num(f[9]), num(f[10]),
                     f[11], f[12]});
    } catch (const std::exception&) {
      error = "a number that does not parse in: " + line.substr(0, 60);
      return {};
    }
  }
  return out;
}

inline std::optional<Claim> find_claim(const std::vector<Claim>& cs, const std::string& key) {
  for (const auto& c : cs)
    if (c.key == key) return c;
  return std::nullopt;
}

// ---- fits ------------------------------------------------------------------

// Exponential decay height of a profile c(z) ~ exp(-z/l): a line through
// ln c over the contiguous heights from z_lo on where c stays above
// floor_fraction c(z_lo) (above it only a few grains are sampled).
struct DecayFit {
  bool ok = false;
  std::string failure;
  double length = kNaN, length_err = kNaN;  // [d]
  double z_lo = kNaN, z_hi = kNaN;          // fitted range [d]
  int points = 0;
};

inline DecayFit fit_decay_height(const std::vector<double>& z, const std::vector<double>& c, double z_lo,
                                 double floor_fraction = 1e-2) {
  DecayFit f;
  f.z_lo = z_lo;
  std::vector<double> x, y;
  double c_lo = kNaN;
  for (std::size_t i = 0; i < z.size(); ++i) {
    if (z[i] < z_lo) continue;
    if (!std::isfinite(c_lo)) c_lo = c[i];
    if (!(c[i] > floor_fraction * c_lo) || !(c[i] > 0)) break;
    x.push_back(z[i]);
    y.push_back(std::log(c[i]));
  }
  f.points = static_cast<int>(x.size());
  if (x.size() < 5) {
    f.failure = "fewer than 5 heights with c > " + core::format_double(floor_fraction) + " c(z_lo) above z_lo = " +
                core::format_double(z_lo) + " d";
    return f;
  }
  const auto line = models::fit_linear(x, y);
  if (!(line.slope < 0)) {
    f.failure = "the profile does not decay above z_lo";
    return f;
  }
  f.ok = true;
  f.length = -1.0 / line.slope;
  f.length_err = line.slope_err / (line.slope * line.slope);
  f.z_hi = x.back();
  return f;
}

// Power-law exponent b of y = A x^b by a weighted line through (ln x, ln y)
// with sigma_ln y = sigma_y / y. Its error bar is scaled up by
// sqrt(chi2/dof) when the points scatter more than their own error bars
// (run-to-run spread between the sweep's runs counts).
struct PowerLaw {
  double exponent = kNaN, exponent_err = kNaN, chi2_dof = kNaN;
  int points = 0;
};

inline PowerLaw fit_power_law(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& sigma_y) {
  std::vector<double> lx, ly, ls;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0 && y[i] > 0 && sigma_y[i] > 0)) continue;
    lx.push_back(std::log(x[i]));
    ly.push_back(std::log(y[i]));
    ls.push_back(sigma_y[i] / y[i]);
  }
  PowerLaw p;
  p.points = static_cast<int>(lx.size());
  if (lx.size() < 3) return p;
  const auto line = models::fit_linear(lx, ly, ls);
  p.exponent = line.slope;
  p.chi2_dof = line.chi2_dof;
  p.exponent_err = line.slope_err * std::sqrt(std::max(1.0, line.chi2_dof));
  return p;
}

// Slope a of u_bar/sqrt((s-1) g d) against sqrt(Theta), i.e. of u_bar
// against u_* (u_* = sqrt(Theta (s-1) g d)): the form u_p = a (u_* - u_*c)
// of the bed-load experiments and eq:upbedload. Weighted by u_bar_err,
// error bar scaled as in fit_power_law.
struct VelocitySlope {
  double a = kNaN, a_err = kNaN, theta_zero = kNaN, theta_zero_err = kNaN, chi2_dof = kNaN;
  int points = 0;
};

inline VelocitySlope fit_velocity_slope(const NamedTable& sweep, double s) {
  VelocitySlope v;
  const auto& th = sweep.col("Theta");
  const auto& ub = sweep.col("u_bar");
  const auto& ue = sweep.col("u_bar_err");
  std::vector<double> x, y, e;
  const double scale = std::sqrt(s - 1.0);
  for (std::size_t i = 0; i < th.size(); ++i) {
    if (!(th[i] > 0 && ue[i] > 0 && std::isfinite(ub[i]))) continue;
    x.push_back(std::sqrt(th[i]));
    y.push_back(ub[i] / scale);
    e.push_back(ue[i] / scale);
  }
  v.points = static_cast<int>(x.size());
  if (x.size() < 3) return v;
  const auto line = models::fit_linear(x, y, e);
  const double k = std::sqrt(std::max(1.0, line.chi2_dof));
  v.a = line.slope;
  v.a_err = line.slope_err * k;
  v.chi2_dof = line.chi2_dof;
  // sqrt(Theta) where the line reaches u_bar = 0, squared
  const double r = -line.intercept / line.slope;
  const double dr_di = -1.0 / line.slope, dr_ds = line.intercept / (line.slope * line.slope);
  const double var_r = k * k *
                       (dr_di * dr_di * line.intercept_err * line.intercept_err + dr_ds * dr_ds * line.slope_err * line.slope_err +
                        2.0 * dr_di * dr_ds * line.cov_intercept_slope);
  v.theta_zero = r * std::abs(r);
  v.theta_zero_err = 2.0 * std::abs(r) * std::sqrt(std::max(0.0, var_r));
  return v;
}

// One run's air profile: its Theta and the decay heights of the volume
// fraction (Creyssels et al. measured the concentration) and of the flux density.
struct AirProfile {
  double theta = kNaN;
  DecayFit concentration, flux;
  double u_p_bed = kNaN;  // mean grain velocity over 0 <= z <= 2 d [sqrt(g d)]
};

// Heights from which the decay is fitted: the saltation layer above the
// paper's z ~ 10 d, where the fluid stress reaches tau_d (figTauZ(b)); below
// it the flux is carried by the impacts of the saltating grains.
inline constexpr double kSaltationZLo = 10.0;

inline AirProfile analyse_air_profile(const NamedTable& prof, double theta) {
  AirProfile a;
  a.theta = theta;
  const auto& z = prof.col("z");
  a.concentration = fit_decay_height(z, prof.col("phi"), kSaltationZLo);
  a.flux = fit_decay_height(z, prof.col("theta"), kSaltationZLo);
  const auto& up = prof.col("u_p");
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < z.size(); ++i)
    if (z[i] >= 0 && z[i] <= 2.0 && std::isfinite(up[i])) sum += up[i], ++n;
  if (n > 0) a.u_p_bed = sum / n;
  return a;
}

// Theta of a run from its profile's second comment line ("s = 2000, Theta = 0.02, ...").
inline double profile_theta(const NamedTable& prof) { return comment_value(prof, "Theta").first; }

// ---- rows --------------------------------------------------------------------

struct Inputs {
  std::optional<NamedTable> water, air;  // sweep.dat of each driver (nullopt: missing)
  std::vector<AirProfile> air_profiles;  // matched to the air sweep's Theta values
  std::vector<Claim> claims;
  double s_water = 2.0, s_air = 2000.0, re = 10.0;  // the runs' control parameters
};

// Grain Reynolds number Re = (d/nu) sqrt((s-1) g d) of an experiment, from
// its SI grains and fluid (NaN where they are not known).
inline double experiment_reynolds(const Claim& c) {
  if (!(c.d_m > 0 && c.rho_p > c.rho_f && c.rho_f > 0 && c.nu_m2s > 0)) return kNaN;
  return models::reynolds_from_nu_si(c.nu_m2s, c.rho_p / c.rho_f, 9.81, c.d_m);
}

// The independence of u_* that an experiment states, as a verdict: the
// fitted exponent b of X ~ u_*^b must lie nearer to 0 (the experiment) than
// to the classical scaling's exponent b_c: |b| <= b_c / 2. The row is an
// error-metric row (value |b|, tolerance b_c/2) with the exponent's error
// bar, so its margin says how many error bars separate it from the midpoint.
inline Row independence_row(const std::string& claim, const std::string& metric, const PowerLaw& p, const Claim& c,
                            const std::string& extra_note) {
  Row r;
  r.claim = claim;
  r.metric = metric;
  r.value = std::abs(p.exponent);
  r.error_bar = p.exponent_err;
  r.reference = 0.0;
  r.reference_source = c.source;
  r.paper_value = kNaN;
  r.tolerance = 0.5 * c.classical_exponent;
  r.is_error_metric = true;
  r.note = "exponent b = " + fmt(p.exponent) + " +- " + fmt(p.exponent_err, 2) + " over " + std::to_string(p.points) +
           " runs (chi2/dof " + fmt(p.chi2_dof, 2) + "); experiment: " + c.claim + "; tolerance: half the exponent " +
           fmt(c.classical_exponent, 2) + " of the classical scaling it contradicts" + extra_note;
  return r;
}

inline std::vector<Row> experiment_rows(const Inputs& in) {
  std::vector<Row> rows;
  const auto conditions = [&](const Claim& c, double s_run) {
    const double re_exp = experiment_reynolds(c);
    return std::string("; runs: s = ") + fmt(s_run, 4) + ", Re = " + fmt(in.re, 3) + "; experiment: s = " +
           fmt(c.rho_p / c.rho_f, 4) + ", Re = " + fmt(re_exp, 3) + " (d = " + fmt(c.d_m * 1e6, 3) + " um)";
  };

  if (in.water && in.water->has("u_bar")) {
    const auto& w = *in.water;
    const auto v = fit_velocity_slope(w, in.s_water);
    const auto lmc = find_claim(in.claims, "bedload_grain_velocity");
    // No verdict without a confirmed published slope and its uncertainty.
    const std::string why = std::string("no verdict: ") +
                            (lmc ? lmc->source + ": " + lmc->status : std::string("no bed-load velocity claim in claims.tsv"));
    rows.push_back({"bed-load grain velocity slope du_bar/du_* (u_bar/sqrt((s-1)gd) against sqrt(Theta))", "a",
                    v.a, v.a_err, lmc && std::isfinite(lmc->value) ? lmc->value : kNaN,
                    lmc ? lmc->source : "", kNaN, kNaN, 0,
                    why + "; " + std::to_string(v.points) + " Theta points, chi2/dof " + fmt(v.chi2_dof, 2) +
                        "; the form u_p = a (u_* - u_*c) of the experiments; eq:upbedload gives a = u_d / (sqrt(Theta_d) sqrt((s-1)gd))"});
    const auto th_d = comment_value(w, "Theta_d (this sweep)");
    rows.push_back({"bed-load grain velocity extrapolated to zero: Theta where u_bar = 0", "Theta(u_bar = 0)", v.theta_zero,
                    v.theta_zero_err, th_d.first, "this sweep's Theta_d (from q_sat)", kNaN, kNaN, 0,
                    "a grain velocity that vanishes at the flux threshold is the experiments' u_*c in u_p = a (u_* - u_*c); "
                    "eq:upbedload instead gives u_bar > 0 at Theta_d when mu_d < mu_s"});
  }

  if (in.air && in.air->has("u_bar")) {
    const auto& a = *in.air;
    const auto& th = a.col("Theta");
    const auto& us = a.col("u*");
    auto u_star_of = [&](double theta) {
      for (std::size_t i = 0; i < th.size(); ++i)
        if (std::abs(th[i] - theta) <= 1e-9 * std::abs(theta)) return us[i];
      return kNaN;
    };
    // decay height of the concentration (Creyssels et al.) and of the flux density
    std::vector<double> x, lc, lc_e, lq, lq_e, up0;
    std::string failures;
    for (const auto& p : in.air_profiles) {
      const double u = u_star_of(p.theta);
      if (!std::isfinite(u)) continue;
      if (!p.concentration.ok || !p.flux.ok) {
        failures += " Theta = " + fmt(p.theta) + ": " + (p.concentration.ok ? p.flux.failure : p.concentration.failure) + ";";
        continue;
      }
      x.push_back(u);
      lc.push_back(p.concentration.length);
      lc_e.push_back(p.concentration.length_err);
      lq.push_back(p.flux.length);
      lq_e.push_back(p.flux.length_err);
      up0.push_back(p.u_p_bed);
    }
    const auto cc = find_claim(in.claims, "saltation_concentration_height");
    const auto cq = find_claim(in.claims, "saltation_flux_height");
    const auto ho = find_claim(in.claims, "saltation_grain_velocity");
    if (cc && x.size() >= 3) {
      const auto pc = fit_power_law(x, lc, lc_e);
      rows.push_back(independence_row("saltation: concentration decay height l_c independent of u_*", "|b| of l_c ~ u_*^b", pc,
                                      *cc, "; l_c from ln phi(z) over z >= 10 d" + conditions(*cc, in.s_air) + failures));
    }
    if (cq && x.size() >= 3) {
      const auto pq = fit_power_law(x, lq, lq_e);
      rows.push_back(independence_row("saltation: flux decay height l_q independent of u_*", "|b| of l_q ~ u_*^b", pq, *cq,
                                      "; l_q from ln vartheta(z) over z >= 10 d" + conditions(*cq, in.s_air) + failures));
      // The decay height itself, in d: the mean over the runs with the
      // standard error of their spread (the height does not vary with u_*).
      double mean = 0, var = 0;
      for (double l : lq) mean += l;
      mean /= static_cast<double>(lq.size());
      for (double l : lq) var += (l - mean) * (l - mean);
      const double se = std::sqrt(var / static_cast<double>(lq.size() - 1) / static_cast<double>(lq.size()));
      const double re_exp = experiment_reynolds(*cq);
      rows.push_back({"saltation: flux decay height l_q in grain diameters (mean over the runs)", "l_q [d]", mean, se,
                      cq->value, cq->source, kNaN, kNaN, 0,
                      "experiment: " + fmt(cq->value, 3) + " +- " + fmt(cq->value_err, 2) + " d (" +
                          fmt(cq->value * cq->d_m * 1e3, 3) + " mm for d = " + fmt(cq->d_m * 1e6, 3) + " um); sedrans for those grains: " +
                          fmt(mean * cq->d_m * 1e3, 3) + " mm; no verdict: the layer height scales with the grain Reynolds number "
                          "(issue 29, item 6: in air lambda is 20.6 d at Re = 5 and 40.5 d at Re = 20) and the experiment's Re = " + fmt(re_exp, 3) +
                          " is " + fmt(re_exp / in.re, 2) + " times the runs'" + conditions(*cq, in.s_air)});
    }
    if (ho) {
      const auto& ub = a.col("u_bar");
      const auto& ue = a.col("u_bar_err");
      const auto pu = fit_power_law(us, ub, ue);
      rows.push_back(independence_row("saltation: mean grain velocity independent of u_* (Ho et al. 2011, Creyssels et al. 2009)",
                                      "|b| of u_bar ~ u_*^b", pu, *ho, "; u_bar = q/n of the transported grains" +
                                      conditions(*ho, in.s_air)));
      if (up0.size() >= 3) {
        std::vector<double> e(up0.size(), 1.0);
        std::vector<double> lx, ly;
        for (std::size_t i = 0; i < up0.size(); ++i) lx.push_back(std::log(x[i])), ly.push_back(std::log(up0[i]));
        const auto line = models::fit_linear(lx, ly);
        rows.push_back({"saltation: grain velocity near the bed (0 <= z <= 2 d) against u_*", "b of u_p(bed) ~ u_*^b",
                        line.slope, line.slope_err, 0.0, ho->source, kNaN, kNaN, 0,
                        "informative: the near-bed mean mixes reptating and impacting grains; unweighted fit (the "
                        "profiles carry no error bars)"});
      }
    }
    if (a.has("lambda")) {
      const auto pl = fit_power_law(us, a.col("lambda"), a.col("lambda_err"));
      rows.push_back({"saltation: transport-layer thickness lambda against u_*", "b of lambda ~ u_*^b", pl.exponent,
                      pl.exponent_err, 0.0, "paper: lambda ~ 50 d roughly independent of u_*", kNaN, kNaN, 0,
                      "lambda: the flux-weighted standard deviation of z (the paper's definition), from sweep.dat"});
    }
  }
  return rows;
}

}  // namespace sedrans::validation::experiments
