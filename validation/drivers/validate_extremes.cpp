// Stiff and extreme cases: each case is run through the `sedrans`
// executable of this build and its outcome recorded as the program gave it:
// the converged value, or the exit status and the exact message (2: refused
// input, nothing run; 3: numerical failure, e.g. the health guard of
// src/diagnostics/health.* stopping a blow-up). Cases:
//   static bed at Re* up to 1e4 (and the largest accepted 1e6), the densest
//   accepted phi_b = 0.74 and a refused 0.75;
//   transport at s = 1.1 and s = 1e4, Theta just above threshold (1.1
//   Theta_d, water) and Theta = 1, k_n = 1e6 m g/d (dt follows t_c/50),
//   restitution e = 0.1 and e = 0.99, the smallest accepted
//   steps_per_contact (5) and a refused 4 (dt above the stability limit),
//   a very dilute bed (10 grains on 200 d: refused, thinner than the fluid
//   column's start depth) and a dense initial packing
//   (no scene key places grains: the refusal of the key is the outcome).
// Claims (PASS/FAIL): every refusal exits 2 naming the key; every run ends
// with a result (exit 0) or a stated numerical failure (exit 3), never a
// crash or a silent NaN; no non-finite number is found in any output file.
// Everything else is informative: the table is the evidence.
//
// Tiers: quick: L = 40 d (600 grains), 150 sqrt(d/g) per transport case
// (k = 1e6: L = 20 d, 30 sqrt(d/g), its dt is 14x smaller); full: L = 100 d,
// 300 sqrt(d/g).
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "dem/contact/normal_linear.hpp"
#include "driver.hpp"

using namespace sedrans;
namespace cli = sedrans::validation::cli;

namespace {

enum class Expect { result, refusal };
constexpr Expect kRun = Expect::result;

struct Case {
  std::string name;     // folder under runs/
  std::string label;    // what the case is
  std::string scene;    // file in validation/scenes
  std::vector<std::string> sets;
  Expect expect = Expect::result;
  std::string refused_key;  // for a refusal: the key the message must name
};

// gamma [m sqrt(g/d)] giving restitution e for a pair of mean grains (m_eff
// = m/2) at stiffness k: omega^2 (1 + (ln e/pi)^2) = k/m_eff, gamma = 2 m_eff
// omega (-ln e/pi) (the inverse of NormalLinear::restitution).
double gamma_for(double k, double e) {
  const double m_eff = 0.5, a = -std::log(e) / M_PI;
  const double w = std::sqrt(k / m_eff / (1.0 + a * a));
  return 2.0 * m_eff * w * a;
}

std::string cell(double v, int digits = 4) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream o;
  o.precision(digits);
  o << v;
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  validation::Driver drv("extremes", argc, argv);
  const double nan = std::nan("");
  const bool full = drv.full();
  const std::string scenes = std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/";
  const std::string L = full ? "100" : "40", N = full ? "1500" : "600", T = full ? "300" : "150";
  const std::vector<std::string> small = {"grains.length=" + L, "grains.count=" + N, "transport.duration=" + T};
  auto with = [&](std::vector<std::string> base, const std::vector<std::string>& more) {
    base.insert(base.end(), more.begin(), more.end());
    return base;
  };
  const double k_stiff = 1e6;
  const double g_stiff = gamma_for(k_stiff, dem::NormalLinear{}.restitution());  // same e as the paper's pair
  const double g_e01 = gamma_for(5000.0, 0.1), g_e099 = gamma_for(5000.0, 0.99);
  const std::string f = core::format_double(0.12 * 1.1);

  std::vector<Case> cases = {
      {"static_re1e4", "static bed Re* = 1e4, phi_b = 0.6", "static_bed.toml", {"static_bed.Re_star=1e4"}, kRun, ""},
      {"static_re1e4_phi064", "static bed Re* = 1e4, phi_b = 0.64 (stiff)", "static_bed.toml",
       {"static_bed.Re_star=1e4", "static_bed.phi_b=0.64"}, kRun, ""},
      {"static_re1e6", "static bed Re* = 1e6 (largest accepted)", "static_bed.toml", {"static_bed.Re_star=1e6"}, kRun, ""},
      {"static_phi074", "static bed phi_b = 0.74 (densest sphere packing, largest accepted)", "static_bed.toml",
       {"static_bed.phi_b=0.74"}, kRun, ""},
      {"static_phi075", "static bed phi_b = 0.75 (denser than any sphere packing)", "static_bed.toml",
       {"static_bed.phi_b=0.75"}, Expect::refusal, "static_bed.phi_b"},
      {"water_reference", "water s = 2, Theta = 0.3 (reference for the rows below)", "transport_water.toml", small, kRun, ""},
      {"s_1.1", "s = 1.1, Theta = 0.3", "transport_water.toml", with(small, {"transport.s=1.1"}), kRun, ""},
      {"s_1e4", "s = 1e4, Theta = 0.02, kicked (saltation; air-scene column)", "transport_air.toml",
       with(small, {"transport.s=1e4", "transport.theta=0.02"}), kRun, ""},
      {"theta_1.1_theta_d", "water Theta = 1.1 Theta_d = " + f + " (paper Theta_d = 0.12)", "transport_water.toml",
       with(small, {"transport.theta=" + f}), kRun, ""},
      {"theta_1.5_theta_d", "water Theta = 1.5 Theta_d = 0.18", "transport_water.toml", with(small, {"transport.theta=0.18"}), kRun, ""},
      {"theta_1", "water Theta = 1", "transport_water.toml", with(small, {"transport.theta=1"}), kRun, ""},
      {"k_1e6", "water k_n = 1e6 m g/d, gamma = " + cell(g_stiff) + " (same e), dt = t_c/50", "transport_water.toml",
       {"grains.length=20", "grains.count=300", std::string("transport.duration=") + (full ? "100" : "30"),
        "grains.relax_time=" + std::string(full ? "400" : "100"), "contact.k=1e6", "contact.gamma=" + core::format_double(g_stiff)}, kRun, ""},
      {"e_0.1", "water e = 0.1 (gamma = " + cell(g_e01) + ")", "transport_water.toml",
       with(small, {"contact.gamma=" + core::format_double(g_e01)}), kRun, ""},
      {"e_0.99", "water e = 0.99 (gamma = " + cell(g_e099) + ")", "transport_water.toml",
       with(small, {"contact.gamma=" + core::format_double(g_e099)}), kRun, ""},
      {"spc_5", "water steps_per_contact = 5 (dt = t_c/5, the largest accepted dt)", "transport_water.toml",
       with(small, {"contact.steps_per_contact=5"}), kRun, ""},
      {"spc_4", "water steps_per_contact = 4 (dt above the accepted limit)", "transport_water.toml",
       with(small, {"contact.steps_per_contact=4"}), Expect::refusal, "contact.steps_per_contact"},
      {"dilute", "very dilute: 10 grains on L = 200 d (water, Theta = 0.3)", "transport_water.toml",
       {"grains.length=200", "grains.count=10", "transport.duration=" + T}, Expect::refusal, "grains.count"},
      {"thin_bed", "dilute: a bed ~1.5 d thick, 160 grains on L = 100 d, fluid column from 1 d below the surface", "transport_water.toml",
       {"grains.length=100", "grains.count=160", "transport.duration=" + T, "coupling.start_depth=1"}, kRun, ""},
      {"dense_packing", "dense initial packing phi_b = 0.7 requested (no such key)", "transport_water.toml",
       with(small, {"grains.phi_b=0.7"}), Expect::refusal, "phi_b"},
  };

  std::vector<std::vector<std::string>> table;
  long long nonfinite = 0, files = 0;
  std::string nonfinite_where;
  int bad_refusals = 0, bad_runs = 0;
  std::string bad_list;
  double cpu_total = 0;
  for (const auto& c : cases) {
    const auto r = cli::run(scenes + c.scene, drv.dir() / "runs" / c.name, c.sets);
    cpu_total += r.cpu_s;
    const auto nf = cli::scan_non_finite(r.dir);
    nonfinite += nf.tokens;
    files += nf.files;
    if (nf.tokens && nonfinite_where.empty()) nonfinite_where = c.name + "/" + nf.first;
    const bool transport = c.scene.rfind("transport", 0) == 0;
    std::string outcome;
    bool acceptable = false;
    if (c.expect == Expect::refusal) {
      acceptable = r.exit_status == 2 && r.output.find(c.refused_key) != std::string::npos;
      outcome = r.exit_status == 2 ? "refused (exit 2)" : "NOT refused (exit " + std::to_string(r.exit_status) + ")";
      if (!acceptable) ++bad_refusals, bad_list += c.name + " ";
    } else {
      acceptable = (r.exit_status == 0 && r.has_summary) || r.exit_status == 3;
      // q_sat within 3 error bars of 0: the bed is below the threshold of this box.
      const bool died = transport && r.exit_status == 0 && std::fabs(r.get("q_sat")) <= 3.0 * r.get("q_sat_err");
      outcome = died ? "ran; transport died out (q_sat = 0 within 3 sigma)"
                : r.exit_status == 0 ? (transport ? (r.get("steady") > 0.5 ? "converged, steady" : "ran, no steady state detected")
                                                : (r.get("z0_converged") > 0.5 ? "converged" : "ran, z0 not converged"))
                : r.exit_status == 3 ? "stopped: numerical failure (exit 3)"
                                     : "FAILED (exit " + std::to_string(r.exit_status) + ")";
      if (!acceptable) ++bad_runs, bad_list += c.name + " ";
    }
    // The message: for a failure the program's own error line; for a run
    // the key numbers of its summary.
    std::string msg = r.exit_status != 0 ? r.message() : "";
    const double q = r.get("q_sat"), qe = r.get("q_sat_err"), lam = r.get("lambda"), lame = r.get("lambda_err");
    const double z0 = r.get("z0_over_d");
    std::vector<std::string> row = {c.label, outcome, std::to_string(r.exit_status)};
    if (transport && r.exit_status == 0) {
      row.insert(row.end(), {r.get("steady") > 0.5 ? "yes" : "no", cell(q), cell(qe, 2), cell(lam), cell(lame, 2),
                             cell(r.get("dt"), 3), "-"});
      msg = "t_ss = " + cell(r.get("t_steady"), 3) + ", n = " + cell(r.get("n"), 3) + ", u-bar = " + cell(r.get("u_bar"), 3) +
            ", phi_b = " + cell(r.get("phi_b"), 3);
    } else if (!transport && r.exit_status == 0) {
      row.insert(row.end(), {"-", "-", "-", "-", "-", "-", "z0/d = " + cell(z0)});
      msg = "lambda_b = " + cell(r.get("lambda_b_over_d"), 3) + " d, tau_top = " + cell(r.get("tau_top"), 6) +
            ", shooting iterations " + cell(r.get("shoot_iterations"), 3);
    } else {
      row.insert(row.end(), {"-", "-", "-", "-", "-", "-", "-"});
    }
    row.insert(row.end(), {std::to_string(nf.tokens), cell(r.cpu_s, 3), msg});
    table.push_back(row);

    // One informative summary row per case (the table carries the rest).
    validation::Row sr;
    sr.claim = "extreme case: " + c.label + " -> " + outcome;
    sr.run_time_s = r.cpu_s;
    sr.tolerance = nan;
    sr.paper_value = nan;
    sr.note = msg;
    if (transport && r.exit_status == 0) {
      sr.metric = "q_sat [d sqrt(g d)]";
      sr.value = q;
      sr.error_bar = std::isfinite(qe) ? qe : 0;
    } else if (!transport && r.exit_status == 0) {
      sr.metric = "z0/d";
      sr.value = z0;
    } else {
      sr.metric = "exit status";
      sr.value = r.exit_status;
    }
    drv.add(sr);
  }

  drv.add_text_table(
      "extremes",
      "stiff and extreme cases, each run by `sedrans run` of this build (" + std::string(full ? "full" : "quick") +
          " tier: L = " + L + " d, " + N + " grains, " + T +
          " sqrt(d/g) per transport case unless the case says otherwise). Exit status: 0 ok, 2 bad input (refused, "
          "nothing run), 3 numerical failure. q_sat and lambda with autocorrelation / block errors; NaN/inf = non-finite "
          "numbers found in the case's output files; CPU = user + system time of the process.",
      {"case", "outcome", "exit", "steady", "q_sat [d (gd)^1/2]", "+-", "lambda [d]", "+-", "dt [(d/g)^1/2]", "static bed",
       "NaN/inf in outputs", "CPU [s]", "message / details"},
      table);

  drv.add({"refusals: every out-of-range or unknown input exits 2 with a message naming the key", "cases not refused",
           static_cast<double>(bad_refusals), 0, 0, "scene checker", nan, 0, cpu_total,
           (bad_refusals ? "not refused or key not named: " + bad_list : "phi_b = 0.75, steps_per_contact = 4, grains.phi_b, a 10-grain bed thinner than coupling.start_depth") +
               "; " + validation::exact_note("a count of cases"), true});
  drv.add({"runs end with a result (exit 0) or a stated numerical failure (exit 3), never a crash", "runs failing otherwise",
           static_cast<double>(bad_runs), 0, 0, "sedrans exit status", nan, 0, cpu_total,
           (bad_runs ? bad_list : "all " + std::to_string(cases.size()) + " cases") + "; " + validation::exact_note("a count of runs"), true});
  drv.add({"no NaN ever reaches an output file (every file of every case scanned)", "non-finite numbers",
           static_cast<double>(nonfinite), 0, 0, "scan of the output files", nan, 0, cpu_total,
           std::to_string(files) + " files scanned" + (nonfinite_where.empty() ? "" : "; first: " + nonfinite_where) + "; " +
               validation::exact_note("a count of numbers"), true});
  drv.add({"CPU time of all extreme cases", "s", cpu_total, 0, 0, "", nan, nan, cpu_total, drv.tier() + " tier"});
  return drv.finish();
}
