// A validation sweep that outlives one sitting (make validate RESUME=1,
// driver flag --reuse-runs; validation/drivers/transport_sweep.hpp,
// run_point): a run interrupted after its last checkpoint is resumed and
// ends bit-identical to an uninterrupted one; a complete run is taken as it
// is; a folder holding a run of another scene (another tier, an edited
// scene) is run again. Scene: the tiny transport box of the checkpoint
// fuzzer (10 grains, 2 sqrt(d/g), a checkpoint every 0.5).
#define BOOST_TEST_MODULE sweep_resume
#include <boost/test/unit_test.hpp>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include <unistd.h>

#include "core/output.hpp"
#include "scene/runner.hpp"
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

// make validate-jobs (Driver --list-runs): a run the driver would make is
// written as one `sedrans run` command line into the folder the driver
// reads, instead of run; once that command has run (here with the shell, as
// GNU parallel or a Slurm task would), the driver with --reuse-runs takes
// the run as it is, with the same numbers as a run made by the driver
// itself; listing again leaves the complete run out, and a run stopped at
// a checkpoint is listed as a resume.
BOOST_AUTO_TEST_CASE(listed_run_is_a_command_line_whose_run_the_driver_reuses) {
  namespace fs = std::filesystem;
  const auto out = fs::temp_directory_path() / ("sedrans_list_runs_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string scene = std::string(SEDRANS_SOURCE_DIR) + "/tests/fuzz/checkpoint_scene.toml";
  const double theta = 0.3;
  auto driver = [&](const std::string& list) {
    std::vector<std::string> a = {"test", "--out", out.string()};
    if (!list.empty()) a.insert(a.end(), {"--list-runs", list});
    std::vector<char*> argv;
    for (auto& x : a) argv.push_back(x.data());
    return sedrans::validation::Driver("list_runs", static_cast<int>(argv.size()), argv.data(), true);
  };
  auto lines = [](const fs::path& f) {
    std::vector<std::string> v;
    std::istringstream in(slurp(f));
    for (std::string l; std::getline(in, l);)
      if (!l.empty()) v.push_back(l);
    return v;
  };
  fs::create_directories(out);
  const auto list1 = (out / "list1.txt").string();
  {
    auto lister = driver(list1);
    BOOST_TEST(lister.listing());
    const auto p = tr::run_point(lister, scene, theta, {"grains.seed=3"}, false, "runs/a");
    BOOST_TEST(!p.ok);  // listed, not run
    BOOST_TEST(!fs::exists(out / "runs" / "a"));
    BOOST_TEST(lister.finish() == 0);
  }
  const auto cmd = lines(list1);
  BOOST_TEST_REQUIRE(cmd.size() == 1u);
  BOOST_TEST(cmd[0].find(" run ") != std::string::npos);
  BOOST_TEST(cmd[0].find("--out '" + (out / "runs" / "a").string() + "'") != std::string::npos);
  BOOST_TEST(cmd[0].find("--set 'transport.theta=0.3'") != std::string::npos);
  BOOST_TEST(!fs::exists(out / "results.tsv"));  // a listing driver writes no results
  BOOST_TEST_REQUIRE(std::system(cmd[0].c_str()) == 0);

  // the job's run, reused as it is (files untouched), equals the driver's own run
  auto drv = driver("");
  const auto t_job = fs::last_write_time(out / "runs" / "a" / "summary.json");
  const auto reused = tr::run_point(drv, scene, theta, {"grains.seed=3"}, true, "runs/a");
  BOOST_TEST_REQUIRE(reused.ok, reused.error);
  BOOST_TEST((fs::last_write_time(out / "runs" / "a" / "summary.json") == t_job));
  const auto own = tr::run_point(drv, scene, theta, {"grains.seed=3"}, false, "runs/own");
  BOOST_TEST_REQUIRE(own.ok, own.error);
  BOOST_TEST(reused.get("q_sat") == own.get("q_sat"));  // to the last bit
  BOOST_TEST(slurp(out / "runs" / "a" / "timeseries.dat") == slurp(out / "runs" / "own" / "timeseries.dat"));

  // listing again: the complete run is left out (and read, as --reuse-runs does)
  const auto list2 = (out / "list2.txt").string();
  {
    auto lister = driver(list2);
    const auto p = tr::run_point(lister, scene, theta, {"grains.seed=3"}, false, "runs/a");
    BOOST_TEST(p.ok);
    BOOST_TEST(p.get("q_sat") == own.get("q_sat"));
  }
  BOOST_TEST(lines(list2).empty());

  // a run stopped at a checkpoint is listed as a resume of its folder
  {
    auto sc = sedrans::scene::load_scene(scene, {"grains.seed=3", "transport.theta=0.3"});
    sedrans::scene::RunOptions o;
    o.out_dir = out / "runs" / "b";
    o.quiet = true;
    o.stop_after = 1.2;
    sedrans::scene::run_scene(sc, o);
  }
  const auto list3 = (out / "list3.txt").string();
  {
    auto lister = driver(list3);
    tr::run_point(lister, scene, theta, {"grains.seed=3"}, false, "runs/b");
  }
  const auto resume = lines(list3);
  BOOST_TEST_REQUIRE(resume.size() == 1u);
  BOOST_TEST(resume[0].find("--resume '" + (out / "runs" / "b").string() + "'") != std::string::npos);
  BOOST_TEST_REQUIRE(std::system(resume[0].c_str()) == 0);
  auto drv2 = driver("");
  const auto b = tr::run_point(drv2, scene, theta, {"grains.seed=3"}, true, "runs/b");
  BOOST_TEST_REQUIRE(b.ok, b.error);
  BOOST_TEST(b.get("q_sat") == own.get("q_sat"));
  fs::remove_all(out);
}

// Continuation order (transport_sweep.hpp, sweep_order): without
// continuation the points run as given; with it from the highest Theta
// down, so that each point after the first starts from its neighbour just
// above, whatever order the driver lists them in (ties keep their order).
BOOST_AUTO_TEST_CASE(continuation_runs_from_the_highest_theta_down_each_from_its_neighbour_above) {
  const std::vector<double> th{0.01, 0.03, 0.02, 0.05};
  BOOST_TEST((tr::sweep_order(th, false) == std::vector<std::size_t>{0, 1, 2, 3}));
  BOOST_TEST((tr::sweep_order(th, true) == std::vector<std::size_t>{3, 1, 2, 0}));
  BOOST_TEST((tr::sweep_order({0.2, 0.2, 0.1}, true) == std::vector<std::size_t>{0, 1, 2}));
  BOOST_TEST(tr::sweep_order({}, true).empty());
}

// run_sweep with continuation on the tiny scene: the points come back in
// the order of the Theta list; the highest Theta starts from a bed at rest,
// every other one from the end checkpoint of its neighbour above (the
// start_from of its resolved scene), and the runs differ from fresh starts
// at the same Theta (the start is really taken).
BOOST_AUTO_TEST_CASE(sweep_by_continuation_starts_each_point_from_its_neighbour_above) {
  namespace fs = std::filesystem;
  const auto out = fs::temp_directory_path() / ("sedrans_sweep_continuation_" + std::to_string(::getpid()));
  fs::remove_all(out);
  std::string a0 = "test", a1 = "--out", a2 = out.string();
  char* argv[] = {a0.data(), a1.data(), a2.data()};
  sedrans::validation::Driver drv("sweep_continuation", 3, argv);
  const std::string scene = std::string(SEDRANS_SOURCE_DIR) + "/tests/fuzz/checkpoint_scene.toml";
  const std::vector<double> th{0.3, 0.5, 0.4};
  const auto cont = tr::run_sweep(drv, scene, th, {}, false, true);
  BOOST_TEST_REQUIRE(cont.all.size() == th.size());
  for (std::size_t i = 0; i < th.size(); ++i) {
    BOOST_TEST_REQUIRE(cont.all[i].ok, cont.all[i].error);
    BOOST_TEST(cont.all[i].theta == th[i]);
    BOOST_TEST(fs::exists(cont.all[i].dir / "checkpoint.bin"));  // its end state, for the next point
  }
  auto start_of = [](const tr::Point& p) {  // summary.json names the checkpoint a continued run started from
    const auto* v = p.summary.find("start_from");
    const auto* s = v ? std::get_if<std::string>(v) : nullptr;
    return s ? *s : std::string();
  };
  BOOST_TEST(start_of(cont.all[1]).empty());  // Theta = 0.5: from rest
  BOOST_TEST(start_of(cont.all[2]) == fs::absolute(cont.all[1].dir / "checkpoint.bin").string());  // 0.4 from 0.5
  BOOST_TEST(start_of(cont.all[0]) == fs::absolute(cont.all[2].dir / "checkpoint.bin").string());  // 0.3 from 0.4
  // fresh starts (no continuation) into another folder: the highest Theta
  // is the same run, the continued ones are not
  std::string b2 = (out / "fresh").string();
  char* argv2[] = {a0.data(), a1.data(), b2.data()};
  sedrans::validation::Driver fresh_drv("sweep_fresh", 3, argv2);
  const auto fresh = tr::run_sweep(fresh_drv, scene, th, {}, false, false);
  BOOST_TEST_REQUIRE(fresh.all.size() == th.size());
  for (const auto& p : fresh.all) BOOST_TEST_REQUIRE(p.ok, p.error);
  BOOST_TEST(slurp(fresh.all[1].dir / "timeseries.dat") == slurp(cont.all[1].dir / "timeseries.dat"));
  BOOST_TEST(slurp(fresh.all[0].dir / "timeseries.dat") != slurp(cont.all[0].dir / "timeseries.dat"));
  BOOST_TEST(slurp(fresh.all[2].dir / "timeseries.dat") != slurp(cont.all[2].dir / "timeseries.dat"));
  // --reuse-runs: the runs from rest (as make validate-jobs lists the points
  // of a continuation) are taken as they are by a continued sweep, not run
  // again; and a continued sweep's own complete runs are reused too
  std::vector<fs::file_time_type> stamps;
  for (const auto& p : fresh.all) stamps.push_back(fs::last_write_time(p.dir / "summary.json"));
  sedrans::validation::Driver again_drv("sweep_fresh", 3, argv2);
  const auto again = tr::run_sweep(again_drv, scene, th, {}, true, true);
  for (std::size_t i = 0; i < th.size(); ++i) {
    BOOST_TEST_REQUIRE(again.all[i].ok, again.all[i].error);
    BOOST_TEST((fs::last_write_time(again.all[i].dir / "summary.json") == stamps[i]));
    BOOST_TEST(again.all[i].get("q_sat") == fresh.all[i].get("q_sat"));
  }
  const auto t_cont = fs::last_write_time(cont.all[0].dir / "summary.json");
  sedrans::validation::Driver cont_again("sweep_continuation", 3, argv);
  const auto cont2 = tr::run_sweep(cont_again, scene, th, {}, true, true);
  BOOST_TEST_REQUIRE(cont2.all[0].ok, cont2.all[0].error);
  BOOST_TEST((fs::last_write_time(cont2.all[0].dir / "summary.json") == t_cont));
  BOOST_TEST(cont2.all[0].get("q_sat") == cont.all[0].get("q_sat"));
  fs::remove_all(out);
}

BOOST_AUTO_TEST_SUITE_END()
