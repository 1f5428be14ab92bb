#include "transport_reference.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <cmath>
#include <stdexcept>
#include <variant>

#include "core/compare.hpp"
#include "core/output.hpp"
#include "scene/runner.hpp"
#include "scene/schema.hpp"

namespace sedrans::validation {

namespace {

double summary_real(const core::Summary& s, const std::string& key) {
  const auto* v = s.find(key);
  if (!v) throw std::runtime_error("reduced transport run: summary has no '" + key + "'");
  if (const auto* d = std::get_if<double>(v)) return *d;
  if (const auto* i = std::get_if<long long>(v)) return static_cast<double>(*i);
  throw std::runtime_error("reduced transport run: summary '" + key + "' is not a number");
}

std::vector<double> column(const std::vector<std::vector<double>>& t, std::size_t c) {
  std::vector<double> v;
  for (const auto& r : t) v.push_back(r.at(c));
  return v;
}

std::vector<double> grid(double a, double b, double step) {
  std::vector<double> g;
  for (int i = 0; a + i * step <= b + 1e-12; ++i) g.push_back(a + i * step);
  return g;
}

StatCurve sampled(std::string name, std::string title, std::string y_label, const std::vector<double>& xs,
                  const std::vector<double>& ys, const std::vector<double>& at) {
  StatCurve c{std::move(name), std::move(title), "z[d]", std::move(y_label), at, {}, {}};
  for (double z : at) c.y.push_back(core::interp_linear(xs, ys, z));
  return c;
}

}  // namespace

std::vector<StatCurve> run_transport_reference(unsigned seed, const std::filesystem::path& dir) {
  const std::string scene_file = std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/transport_water.toml";
  const auto sc = scene::load_scene(scene_file, {"grains.length=30", "grains.count=450", "transport.duration=100",
                                                 "grains.seed=" + std::to_string(seed), "transport.threads=1"});
  scene::RunOptions ro{dir, true};
  ro.force = true;  // (the driver's own folder: an earlier run is replaced)
  const auto sum = scene::run_scene(sc, ro);
  const auto tp = core::read_table((dir / "transport_profile.dat").string());
  const auto fp = core::read_table((dir / "fluid_profile.dat").string());
  const std::string what = "water s = 2, Theta = 0.3, Re = 10, L = 30 d, 450 grains, 100 sqrt(d/g)";
  std::vector<StatCurve> out;
  // Shapes, not amplitudes: the flux density normalised by q_sat (1/d) and
  // phi normalised by phi_b. The amplitudes (q_sat, phi_b) vary from bed to
  // bed by ~10 % on this small box and are compared as scalars; normalised,
  // the profiles' own seed-to-seed spread is smaller, so a change of shape
  // (where the grains move, how deep the flow enters) is caught more tightly.
  const auto zt = grid(-3.0, 5.0, 0.25);
  const double q = summary_real(sum, "q_sat"), phi_b = summary_real(sum, "phi_b");
  std::vector<double> th = column(tp, 3), ph = column(tp, 1);
  for (double& v : th) v /= q;
  for (double& v : ph) v /= phi_b;
  out.push_back(sampled("transport_water_theta_z", "flux density shape vartheta(z)/q_sat [1/d] (z = 0 where phi = phi_b/2), " + what,
                        "vartheta_over_q_sat[1/d]", column(tp, 0), th, zt));
  out.push_back(sampled("transport_water_phi_z", "volume fraction phi(z)/phi_b, " + what, "phi_over_phi_b[-]", column(tp, 0), ph, zt));
  out.push_back(sampled("transport_water_u_z", "fluid velocity u(z) [sqrt(g d)], " + what, "u[sqrt(g*d)]", column(fp, 0), column(fp, 2),
                        grid(-2.0, 10.0, 0.5)));
  StatCurve s{"transport_water_scalars", "scalars 1: q_sat [d sqrt(g d)], 2: lambda [d], 3: n [1/d^2], 4: u_bar [sqrt(g d)], 5: phi_b; " + what,
              "index[-]", "value[mixed]", {1, 2, 3, 4, 5}, {}, {}};
  for (const char* k : {"q_sat", "lambda", "n", "u_bar", "phi_b"}) s.y.push_back(summary_real(sum, k));
  out.push_back(std::move(s));
  return out;
}

std::vector<StatCurve> ensemble_transport_reference(unsigned first_seed, int count, const std::filesystem::path& work,
                                                    int threads) {
  std::vector<std::vector<StatCurve>> runs(static_cast<std::size_t>(count));
  std::vector<std::exception_ptr> failed(runs.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t k; (k = next++) < runs.size();) {
      const unsigned seed = first_seed + static_cast<unsigned>(k);
      try {
        runs[k] = run_transport_reference(seed, work / ("seed_" + std::to_string(seed)));
      } catch (...) {
        failed[k] = std::current_exception();
      }
    }
  };
  {
    std::vector<std::thread> pool;
    for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
  }
  for (const auto& e : failed)
    if (e) std::rethrow_exception(e);
  std::vector<StatCurve> out = runs.front();
  for (std::size_t c = 0; c < out.size(); ++c) {
    auto& cur = out[c];
    cur.samples = count;
    cur.sd.assign(cur.x.size(), 0.0);
    for (std::size_t i = 0; i < cur.x.size(); ++i) {
      double m = 0;
      for (const auto& r : runs) m += r[c].y[i];
      m /= static_cast<double>(count);
      double ss = 0;
      for (const auto& r : runs) ss += (r[c].y[i] - m) * (r[c].y[i] - m);
      cur.y[i] = m;
      cur.sd[i] = count > 1 ? std::sqrt(ss / static_cast<double>(count - 1)) : 0.0;
    }
  }
  return out;
}

std::vector<StatCurve> bless_transport_reference(const std::filesystem::path& work) {
  std::vector<StatCurve> out = ensemble_transport_reference(1, kBlessSeeds, work);
  const double scale = kTransportSigma * std::sqrt(1.0 / kTestSeeds + 1.0 / kBlessSeeds);
  for (auto& cur : out) {
    const std::size_t n = cur.x.size();
    double ymax = 0;
    for (double v : cur.y) ymax = std::max(ymax, std::fabs(v));
    // scalars are separate quantities: no neighbour widening, atol from each value
    const bool scalars = cur.name == "transport_water_scalars";
    cur.tol.clear();
    for (std::size_t i = 0; i < n; ++i) {
      double s = cur.sd[i];
      if (!scalars)
        for (std::size_t j = i >= 1 ? i - 1 : 0; j <= std::min(n - 1, i + 1); ++j) s = std::max(s, cur.sd[j]);
      const double atol = 1e-3 * (scalars ? std::fabs(cur.y[i]) : ymax);
      cur.tol.push_back(scale * s + atol);
    }
  }
  return out;
}

std::string stat_curve_file(const StatCurve& c, const std::string& provenance) {
  core::Table t;
  t.title = c.title;
  t.comments = {provenance,
                "value: mean over " + std::to_string(c.samples) + " bed seeds; regression tolerance per point for the mean of " +
                    std::to_string(kTestSeeds) + " other seeds: tol = " + core::format_double(kTransportSigma) + " sd sqrt(1/" +
                    std::to_string(kTestSeeds) + " + 1/" + std::to_string(c.samples) +
                    ") + 1e-3 max|value|, sd = seed-to-seed standard deviation (profiles: largest over +-1 neighbour); "
                    "statistical, see data/blessed/README.md"};
  std::string y_name, y_unit;
  core::parse_column_token(c.y_label, &y_name, &y_unit);
  const std::string u = "[" + (y_unit.empty() ? std::string("-") : y_unit) + "]";
  t.columns = {c.x_label, c.y_label, "tol" + u, "sd" + u};
  for (std::size_t i = 0; i < c.x.size(); ++i) t.rows.push_back({c.x[i], c.y[i], c.tol.at(i), c.sd.at(i)});
  return t.to_string();
}

}  // namespace sedrans::validation
