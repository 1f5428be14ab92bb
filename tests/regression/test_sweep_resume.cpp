// A validation sweep that outlives one sitting (make validate RESUME=1,
// driver flag --reuse-runs; validation/drivers/transport_sweep.hpp,
// run_point): a run interrupted after its last checkpoint is resumed and
// ends bit-identical to an uninterrupted one; a complete run is taken as it
// is; a folder holding a run of another scene (another tier, an edited
// scene) is run again. Scene: the tiny transport box of the checkpoint
// fuzzer (10 grains, 2 sqrt(d/g), a checkpoint every 0.5).
#define BOOST_TEST_MODULE sweep_resume
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "core/output.hpp"
#include "transport_sweep.hpp"

namespace tr = sedrans::validation::transport;

namespace {
std::string slurp(const std::filesystem::path& f) { return sedrans::core::read_file(f); }
}  // namespace

BOOST_AUTO_TEST_SUITE(sweep_resume)

BOOST_AUTO_TEST_CASE(interrupted_run_resumes_bit_identical_and_complete_runs_are_reused) {
  const auto out = std::filesystem::temp_directory_path() / ("sedrans_sweep_resume_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  std::string a0 = "test", a1 = "--out", a2 = out.string();
  char* argv[] = {a0.data(), a1.data(), a2.data()};
  sedrans::validation::Driver drv("sweep_resume", 3, argv);
  const std::string scene = std::string(SEDRANS_SOURCE_DIR) + "/tests/fuzz/checkpoint_scene.toml";
  const double theta = 0.3;

  const auto whole = tr::run_point(drv, scene, theta, {}, false, "whole");
  BOOST_TEST_REQUIRE(whole.ok, whole.error);

  // the same run stopped at t = 1.2 (as a killed driver leaves it: the last
  // checkpoint, summary.json with complete = false), then taken up
  {
    auto sc = sedrans::scene::load_scene(scene, {"transport.theta=" + sedrans::core::format_double(theta)});
    sedrans::scene::RunOptions o;
    o.out_dir = out / "split";
    o.quiet = true;
    o.stop_after = 1.2;
    sedrans::scene::run_scene(sc, o);
  }
  BOOST_TEST_REQUIRE((tr::stored_run(out / "split") == tr::Stored::checkpoint));
  // (a resume leaves scene.resolved.toml as it is; a fresh run rewrites it)
  const auto scene_time = std::filesystem::last_write_time(out / "split" / "scene.resolved.toml");
  const auto split = tr::run_point(drv, scene, theta, {}, true, "split");
  BOOST_TEST((std::filesystem::last_write_time(out / "split" / "scene.resolved.toml") == scene_time));
  BOOST_TEST_REQUIRE(split.ok, split.error);
  BOOST_TEST((tr::stored_run(out / "split") == tr::Stored::complete));
  BOOST_TEST(split.get("q_sat") == whole.get("q_sat"));  // to the last bit
  BOOST_TEST(slurp(out / "split" / "timeseries.dat") == slurp(out / "whole" / "timeseries.dat"));

  // a complete run is read back, not run again (its files stay untouched)
  const auto t_before = std::filesystem::last_write_time(out / "split" / "summary.json");
  const auto again = tr::run_point(drv, scene, theta, {}, true, "split");
  BOOST_TEST_REQUIRE(again.ok, again.error);
  BOOST_TEST((std::filesystem::last_write_time(out / "split" / "summary.json") == t_before));
  BOOST_TEST(again.get("q_sat") == whole.get("q_sat"));
  BOOST_TEST(again.wall_s == again.get("run_time_s"));

  // as kept in data/full_tier/ (report/tier_save.sh): no checkpoint, no
  // time series and no exchange table: still reused, its exchange ensemble
  // empty; without its profiles: run again
  std::filesystem::copy(out / "split", out / "kept", std::filesystem::copy_options::recursive);
  std::filesystem::remove(out / "kept" / "checkpoint.bin");
  std::filesystem::remove(out / "kept" / "timeseries.dat");
  std::filesystem::remove(out / "kept" / "exchange.dat");
  const auto t_kept = std::filesystem::last_write_time(out / "kept" / "summary.json");
  const auto kept = tr::run_point(drv, scene, theta, {}, true, "kept");
  BOOST_TEST_REQUIRE(kept.ok, kept.error);
  BOOST_TEST((std::filesystem::last_write_time(out / "kept" / "summary.json") == t_kept));
  BOOST_TEST(kept.get("q_sat") == whole.get("q_sat"));
  BOOST_TEST(kept.exchange.empty());
  BOOST_TEST(!std::filesystem::exists(out / "kept" / "exchange.dat"));
  std::filesystem::remove(out / "kept" / "fluid_profile.dat");
  const auto rerun = tr::run_point(drv, scene, theta, {}, true, "kept");
  BOOST_TEST_REQUIRE(rerun.ok, rerun.error);
  BOOST_TEST(std::filesystem::exists(out / "kept" / "fluid_profile.dat"));
  BOOST_TEST(rerun.get("q_sat") == whole.get("q_sat"));

  // another scene in the same folder (Theta changed): run again, not reused
  const auto other = tr::run_point(drv, scene, 0.35, {}, true, "split");
  BOOST_TEST_REQUIRE(other.ok, other.error);
  BOOST_TEST(other.get("theta") == 0.35);
  BOOST_TEST((std::filesystem::last_write_time(out / "split" / "summary.json") != t_before));
  std::filesystem::remove_all(out);
}

BOOST_AUTO_TEST_SUITE_END()
