// What the paper leaves unsaid, and how much it matters: a sensitivity study.
// For each parameter the paper does not fix, or fixes ambiguously, the same
// bed-load case (water, s = 2, Theta = 0.3 ~ 2.5 Theta_d, Re = 10) is run with
// the parameter changed, over an ensemble of bed seeds, and q_sat, lambda,
// u-bar and n are compared with the reference ensemble:
//  - the restitution convention: the paper quotes e = 0.9 with k = 5000,
//    gamma = 4.7, which give e = 0.863 for the grain pair its own t_c formula
//    describes (0.90 against a fixed grain): a pair e = 0.9 at the same t_c;
//  - polydispersity ("~0.2": 0.1 and 0.3);
//  - quasi-2D against 3D (the paper suggests 3D runs to refine Theta_d);
//  - the grain Reynolds number (the paper's runs are at R_e = 10: 5 and 20);
//  - the bed seed: the ensemble's own spread, the yardstick of the others.
// A sensitivity has no verdict: every row is informative, with the change
// and its error bar (standard errors of the two ensemble means in
// quadrature) and whether it exceeds two error bars.
// Not varied here: k_t/k_n and the tangential damping (fixed in
// src/dem/contact, no scene key) and phi_b of the bed (set by the bed
// preparation, reported per variant).
#include <atomic>
#include <cmath>
#include <exception>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "dem/contact/normal_linear.hpp"
#include "driver.hpp"
#include "transport_sweep.hpp"

using namespace sedrans;
namespace tr = sedrans::validation::transport;

namespace {

struct Variant {
  std::string name, what;
  std::vector<std::string> overrides;
  int grains_factor = 1;  // 3D runs hold width x the grains
};

struct Stat {
  double mean = std::nan(""), err = std::nan("");
  int n = 0;
};

Stat stat_of(const std::vector<double>& v) {
  std::vector<double> f;
  for (double x : v)
    if (std::isfinite(x)) f.push_back(x);
  Stat s;
  s.n = static_cast<int>(f.size());
  if (f.empty()) return s;
  const auto me = validation::mean_err(f);
  s.mean = me.mean;
  s.err = me.err;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  validation::Driver drv("sensitivity", argc, argv);
  const bool full = drv.full();
  const bool reuse = tr::reuse_runs(argc, argv);
  const std::string scene = std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/transport_water.toml";
  const double theta = 0.3;
  // Small boxes and an ensemble of seeds: a seed is an independent sample,
  // and the seed-to-seed spread of these runs is several times their
  // batch-means error, so only an ensemble gives honest error bars.
  const int seeds = full ? 12 : 6;
  const double length = full ? 100.0 : 30.0, duration = full ? 300.0 : 100.0;
  const int count = full ? 1500 : 450;

  // The pair restitution the paper quotes, at the pair contact time of its k, gamma.
  const dem::NormalLinear paper_law{};
  const double tc_pair = paper_law.contact_time(0.5);
  const auto e09 = dem::NormalLinear::from_targets(tc_pair, 0.9, 0.5);

  std::vector<Variant> variants{
      {"reference", "paper values: k = 5000, gamma = 4.7 (pair e = 0.863), polydispersity 0.2, quasi-2D, R_e = 10", {}},
      {"pair_e_0.9", "pair restitution 0.9 at the same pair t_c (k = " + validation::fmt(e09.k, 5) + ", gamma = " + validation::fmt(e09.gamma, 4) + ")",
       {"contact.k=" + core::format_double(e09.k), "contact.gamma=" + core::format_double(e09.gamma)}},
      {"poly_0.1", "polydispersity 0.1", {"grains.polydispersity=0.1"}},
      {"poly_0.3", "polydispersity 0.3", {"grains.polydispersity=0.3"}},
      {"3d_w4", "periodic 3D box, width 4 d (4 x the grains)", {"grains.layout=periodic_3d", "grains.width=4"}, 4},
      {"re_5", "R_e = 5", {"transport.Re=5"}},
      {"re_20", "R_e = 20", {"transport.Re=20"}},
  };

  // Every (variant, seed) run is independent: --jobs N of them at a time.
  struct Job {
    std::size_t v;
    int seed;
  };
  std::vector<Job> jobs;
  for (std::size_t v = 0; v < variants.size(); ++v)
    for (int k = 1; k <= seeds; ++k) jobs.push_back({v, k});
  std::vector<tr::Point> results(jobs.size());
  std::atomic<std::size_t> next{0};
  std::mutex out;
  auto worker = [&] {
    for (std::size_t j; (j = next++) < jobs.size();) {
      const auto& job = jobs[j];
      const auto& var = variants[job.v];
      std::vector<std::string> ov = {"grains.length=" + core::format_double(length),
                                     "grains.count=" + std::to_string(count * var.grains_factor),
                                     "transport.duration=" + core::format_double(duration),
                                     "grains.seed=" + std::to_string(job.seed)};
      ov.insert(ov.end(), var.overrides.begin(), var.overrides.end());
      results[j] = tr::run_point(drv, scene, theta, ov, reuse, "runs/" + var.name + "/seed_" + std::to_string(job.seed));
      std::lock_guard<std::mutex> lock(out);
      std::cout << "sensitivity: " << var.name << ", seed " << job.seed << ": q_sat = " << results[j].get("q_sat") << ", "
                << results[j].wall_s << " s" << (results[j].ok ? "" : " (failed: " + results[j].error + ")") << std::endl;
    }
  };
  const auto t0 = std::chrono::steady_clock::now();
  {
    std::vector<std::thread> pool;
    for (int t = 1; t < drv.jobs(); ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
  }
  const double total = validation::Driver::seconds_since(t0);

  const std::vector<std::pair<std::string, std::string>> quantities{
      {"q_sat", "q_sat [d sqrt(g d)]"}, {"lambda", "lambda [d]"}, {"u_bar", "u-bar [sqrt(g d)]"}, {"n", "n [1/d^2]"}};
  // ensemble statistics per variant and quantity
  std::vector<std::vector<Stat>> st(variants.size(), std::vector<Stat>(quantities.size() + 1));
  std::vector<double> wall(variants.size(), 0.0);
  int failed = 0;
  for (std::size_t v = 0; v < variants.size(); ++v) {
    for (std::size_t q = 0; q <= quantities.size(); ++q) {
      std::vector<double> vals;
      for (std::size_t j = 0; j < jobs.size(); ++j)
        if (jobs[j].v == v && results[j].ok) vals.push_back(results[j].get(q < quantities.size() ? quantities[q].first : "phi_b"));
      st[v][q] = stat_of(vals);
    }
    for (std::size_t j = 0; j < jobs.size(); ++j)
      if (jobs[j].v == v) {
        wall[v] += results[j].wall_s;
        failed += results[j].ok ? 0 : 1;
      }
  }
  const std::string setup = "water s = 2, Theta = " + validation::fmt(theta) + ", L = " + validation::fmt(length) + " d, " + std::to_string(count) +
                            " grains (quasi-2D), " + validation::fmt(duration) + " sqrt(d/g), " + std::to_string(seeds) +
                            " bed seeds per variant";
  drv.add({"sensitivity runs completed", "failed runs", static_cast<double>(failed), 0, 0, "", std::nan(""), std::nan(""), total,
           setup});

  std::vector<std::vector<std::string>> rows;
  for (std::size_t v = 0; v < variants.size(); ++v) {
    std::vector<std::string> row{variants[v].name, variants[v].what};
    for (std::size_t q = 0; q < quantities.size(); ++q) {
      const Stat& a = st[v][q];
      const Stat& r = st[0][q];
      std::string cell = validation::fmt(a.mean) + " +- " + validation::fmt(a.err, 2);
      if (v > 0 && std::isfinite(a.mean) && std::isfinite(r.mean) && r.mean != 0) {
        // relative change and its error bar: both ensemble means' standard errors
        const validation::Ratio ratio = validation::ratio_with_error(a.mean, a.err, r.mean, r.err);
        const double rel = ratio.value - 1.0, rel_err = ratio.err;
        const bool significant = std::fabs(rel) > 2.0 * rel_err;
        cell += " (" + std::string(rel >= 0 ? "+" : "") + validation::fmt(100.0 * rel, 2) + " +- " + validation::fmt(100.0 * rel_err, 2) + " %" +
                (significant ? ", > 2 sigma" : "") + ")";
        drv.add({"sensitivity of " + quantities[q].first + " to " + variants[v].what, "relative change", rel, rel_err, 0, "",
                 std::nan(""), std::nan(""), wall[v],
                 std::string(significant ? "exceeds two error bars" : "within two error bars") + "; " + setup});
      } else if (v == 0) {
        // the reference ensemble's seed-to-seed spread (the yardstick)
        const double sd = std::isfinite(a.err) ? a.err * std::sqrt(static_cast<double>(a.n)) : std::nan("");
        drv.add({"bed-seed spread of " + quantities[q].first + " (reference ensemble)", "standard deviation / mean",
                 sd / a.mean, 0, 0, "", std::nan(""), std::nan(""), wall[v],
                 "one run's seed-to-seed scatter; the ensemble mean's standard error is this / sqrt(" + std::to_string(a.n) + "); " +
                     setup});
      }
      row.push_back(cell);
    }
    row.push_back(validation::fmt(st[v][quantities.size()].mean, 4));
    rows.push_back(row);
  }
  drv.add_text_table("sensitivity",
                     "Sensitivity of the bed-load results to what the paper leaves open (" + setup +
                         "): ensemble mean +- standard error, and the change from the reference",
                     {"variant", "what changes", "q_sat", "lambda", "u-bar", "n", "phi_b (measured)"}, rows);
  return drv.finish();
}
