// A transport scene with [inflow] (scene/inflow_run.hpp), run by the scene
// runner as `sedrans run` runs it: q(x) in inflow_profile.dat with its
// columns, the flux about zero at the inflow and growing downstream, the fit
// in summary.json; its keys checked before anything runs; no resume (the
// kind writes no checkpoint).
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "core/compare.hpp"
#include "core/errors.hpp"
#include "core/output.hpp"
#include "scene/runner.hpp"
#include "scene/schema.hpp"

namespace fs = std::filesystem;
using namespace sedrans;

namespace {

std::string lsat_scene() { return std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/lsat_water.toml"; }

// A small box: 900 grains on L = 60 d, 5 + 30 sqrt(d/g) (a few CPU-seconds).
std::vector<std::string> tiny() {
  return {"grains.length=60", "grains.count=900", "transport.duration=30", "inflow.spin_up=5"};
}

std::vector<std::string> columns_of(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("# columns:", 0) == 0) {
      std::istringstream ts(line.substr(10));
      std::vector<std::string> c;
      for (std::string t; ts >> t;) c.push_back(t);
      return c;
    }
  return {};
}

}  // namespace

BOOST_AUTO_TEST_SUITE(inflow_scene)

BOOST_AUTO_TEST_CASE(inflow_run_writes_q_of_x_that_grows_from_zero_downstream_of_the_strip) {
  const fs::path dir = fs::temp_directory_path() / ("sedrans_inflow_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  scene::RunOptions o;
  o.out_dir = dir;
  o.quiet = true;
  const auto sum = scene::run_scene(scene::load_scene(lsat_scene(), tiny()), o);
  for (const char* f : {"inflow_profile.dat", "bed_level.dat", "summary.json", "scene.resolved.toml"})
    BOOST_TEST(fs::exists(dir / f), f);
  BOOST_TEST(!fs::exists(dir / "checkpoint.bin"));
  const auto cols = columns_of(dir / "inflow_profile.dat");
  BOOST_REQUIRE_EQUAL(cols.size(), 3u + 8u);
  BOOST_TEST(cols[0] == "x[d]");
  BOOST_TEST(cols[1] == "q[d*sqrt(g*d)]");
  BOOST_TEST(cols[2] == "q_err[d*sqrt(g*d)]");
  BOOST_TEST(cols[3] == "q_b0[d*sqrt(g*d)]");
  BOOST_TEST(columns_of(dir / "bed_level.dat") ==
                 (std::vector<std::string>{"x[d]", "level_t0[d]", "level_spin_up_end[d]", "level_end[d]"}),
             boost::test_tools::per_element());
  const auto t = core::read_table((dir / "inflow_profile.dat").string());
  // the growth region: 60 - 20 (strip) - 5 (catch zone) = 35 d in 2 d bins
  BOOST_REQUIRE_EQUAL(t.size(), 17u);
  BOOST_TEST(t.front().at(0) == 1.0);
  double far = 0;
  for (std::size_t k = t.size() / 2; k < t.size(); ++k) far += t[k].at(1) / static_cast<double>(t.size() - t.size() / 2);
  BOOST_TEST(far > 0.1);  // transport downstream (Theta = 0.3, about 2.5 Theta_d)
  // about zero at the inflow: the first bin carries a small fraction of the far field
  BOOST_TEST(t.front().at(1) < 0.25 * far);
  BOOST_TEST(t[1].at(1) < far);
  const auto get = [&](const char* k) { return std::get<double>(*sum.find(k)); };
  BOOST_TEST(get("q_far") == far, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(get("x10") > 0.0);
  BOOST_TEST(get("x10") <= get("x50"));
  BOOST_TEST(std::get<long long>(*sum.find("inflow_caught")) > 0);
  BOOST_TEST(std::get<long long>(*sum.find("fluid_segments")) == 6);
  BOOST_TEST(std::get<bool>(*sum.find("complete")));
  // the jackknife of l_sat says which error it is; the time batches (30/8 =
  // 3.75 sqrt(d/g) here) are checked against the far-field flux's tau_int
  const auto src = std::get<std::string>(*sum.find("l_sat_err_source"));
  BOOST_TEST((src == "jackknife" || src == "fit"), src);
  BOOST_TEST(get("inflow_batch_length") == 30.0 / 8.0, boost::test_tools::tolerance(1e-14));
  const double tau = get("q_far_tau_int");
  BOOST_TEST(tau > 0.0);
  // (flagged also where the series is too short for the window of its tau_int)
  BOOST_TEST((std::get<bool>(*sum.find("inflow_batches_correlated")) || get("inflow_batch_length") >= 2.0 * tau));
  // grains: the box's; the mobile ones at the end are those not fixed under
  // the strip at t = 0 nor caught by the sink
  const auto count = [&](const char* k) { return std::get<long long>(*sum.find(k)); };
  BOOST_TEST(count("grains") == 900);
  BOOST_TEST(count("grains_mobile_end") == count("grains") - count("inflow_fixed") - count("inflow_caught"));
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(resume_of_an_inflow_run_is_refused_it_writes_no_checkpoint) {
  const fs::path dir = fs::temp_directory_path() / ("sedrans_inflow_resume_" + std::to_string(::getpid()));
  scene::RunOptions o;
  o.out_dir = dir;
  o.quiet = true;
  o.resume = true;
  BOOST_CHECK_EXCEPTION(scene::run_scene(scene::load_scene(lsat_scene(), tiny()), o), InputError,
                        [](const InputError& e) { return std::string(e.what()).find("[inflow]") != std::string::npos; });
  BOOST_TEST(!fs::exists(dir));
}

BOOST_AUTO_TEST_CASE(inflow_keys_that_do_not_fit_the_box_are_refused_together_before_anything_runs) {
  // each problem alone, then all at once: one message names every key
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"inflow.width=40", "'inflow.width' = 40"},
      {"inflow.bin=50", "'inflow.bin' = 50"},
      {"transport.vtk_interval=1", "'transport.vtk_interval' = 1"},
      {"transport.target_rel_error=0.05", "'transport.target_rel_error' = 0.05"},
      {"grains.bed=\"rigid\"", "'grains.bed' = \"rigid\""},
  };
  auto message = [&](const std::vector<std::string>& sets) {
    auto o = tiny();
    o.insert(o.end(), sets.begin(), sets.end());
    try {
      scene::load_scene(lsat_scene(), o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::vector<std::string> all;
  for (const auto& [set, named] : bad) {
    const auto m = message({set});
    BOOST_TEST(m.find(named) != std::string::npos, set << ": " << m);
    BOOST_TEST(m.find("1 problem ") != std::string::npos, m);
    all.push_back(set);
  }
  const auto m = message(all);
  BOOST_TEST(m.find(std::to_string(bad.size()) + " problems") != std::string::npos, m);
  for (const auto& [set, named] : bad) BOOST_TEST(m.find(named) != std::string::npos, named);
}

BOOST_AUTO_TEST_SUITE_END()
