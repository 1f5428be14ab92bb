// Runs that never lie (issue 30): a resumed run is bit-identical to an
// uninterrupted one at every thread count; an output folder is locked by its
// run and holds one run's files; every check `run` makes is a check of the
// scene (exit 2 before anything is written); a scene beyond the memory is
// refused up front; names and values are refused, not taken silently; the
// messages name only keys that exist (issue 32, item 5).
#define BOOST_TEST_MODULE runs
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/checkpoint.hpp"
#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/run_folder.hpp"
#include "scene/runner.hpp"
#include "scene/schema.hpp"
#include "scene/transport_case.hpp"
#include "scene/transport_checkpoint.hpp"
#include "run_compare.hpp"

namespace fs = std::filesystem;
using namespace sedrans;
using namespace sedrans::test;

namespace {

std::string water_scene() { return std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/transport_water.toml"; }
std::string scene_file(const std::string& name) {
  return std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/" + name;
}

// The issue's small water scene, shortened: 150 grains on L = 20 d.
std::vector<std::string> small(int threads) {
  return {"grains.count=150",          "grains.length=20",
          "grains.relax_time=100",     "transport.duration=8",
          "transport.checkpoint_interval=2", "coupling.layer_height=10",
          "transport.threads=" + std::to_string(threads)};
}

// What a call throws (type name + message), "" when it does not.
template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

struct TempRoot {
  fs::path root;
  explicit TempRoot(const std::string& name) : root(fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()))) { fs::remove_all(root); }
  ~TempRoot() { fs::remove_all(root); }
};

}  // namespace

// ---- 1. resume at 1, 2, 3 and 4 threads -----------------------------------
BOOST_AUTO_TEST_SUITE(threaded_resume)

// A threaded contact pass cuts its work units at equal numbers of inner
// neighbour-list entries; a resume that rebuilt the inner list (other
// entries, other build steps) summed the forces in another order: q_sat
// 0.534 against 0.530 at 2 threads on this scene. The checkpoint now holds
// the inner level and its schedule.
BOOST_AUTO_TEST_CASE(stopped_and_resumed_runs_are_bit_identical_at_1_to_4_threads) {
  TempRoot t("sedrans_test_runs_threads");
  for (int threads : {1, 2, 3, 4}) {
    const auto sc = scene::load_scene(water_scene(), small(threads));
    const fs::path a = t.root / ("a" + std::to_string(threads)), b = t.root / ("b" + std::to_string(threads));
    scene::run_scene(sc, options(a));
    // (stopped between two checkpoints)
    BOOST_TEST(stop_resume_matches(sc, a, b, 3.1, "stop + resume at " + std::to_string(threads) + " threads") >= 4);
  }
}

// The same with the fluid fluctuations on ([fluctuations], their per-grain
// state in the checkpoint): the stopped and resumed run is the uninterrupted
// one to the bit, at 1 and 3 threads.
BOOST_AUTO_TEST_CASE(stopped_and_resumed_runs_with_fluctuations_are_bit_identical) {
  TempRoot t("sedrans_test_runs_fluct");
  for (int threads : {1, 3}) {
    auto ov = small(threads);
    ov.push_back("fluctuations.model=langevin");
    ov.push_back("fluctuations.seed=7");
    const auto sc = scene::load_scene(water_scene(), ov);
    const fs::path a = t.root / ("a" + std::to_string(threads)), b = t.root / ("b" + std::to_string(threads));
    scene::run_scene(sc, options(a));
    BOOST_TEST(stop_resume_matches(sc, a, b, 3.1,
                                   "stop + resume with fluctuations at " + std::to_string(threads) + " threads") >= 4);
  }
}

// The per-grain fluid forces run on the threads in ranges of 256 grains
// (CoupledSolver::add_fluid_forces); the scenes above have fewer grains, so
// here 600 (three ranges), with the fluctuations, at 2 threads: the stopped
// and resumed run is the uninterrupted one to the bit.
BOOST_AUTO_TEST_CASE(stopped_and_resumed_runs_with_threaded_fluid_forces_are_bit_identical) {
  TempRoot t("sedrans_test_runs_fforces");
  auto ov = small(2);
  for (auto& o : ov) {
    if (o.rfind("grains.count=", 0) == 0) o = "grains.count=600";
    if (o.rfind("grains.length=", 0) == 0) o = "grains.length=40";
  }
  ov.push_back("fluctuations.model=langevin");
  ov.push_back("fluctuations.seed=7");
  const auto sc = scene::load_scene(water_scene(), ov);
  const fs::path a = t.root / "a", b = t.root / "b";
  scene::run_scene(sc, options(a));
  auto ob = options(b);
  ob.stop_after = 3.1;
  scene::run_scene(sc, ob);
  auto orb = options(b);
  orb.resume = true;
  scene::run_scene(scene::load_scene((b / "scene.resolved.toml").string()), orb);
  for (const char* f : {"timeseries.dat", "transport_profile.dat", "fluid_profile.dat", "exchange.dat"})
    BOOST_TEST((core::read_file(a / f) == core::read_file(b / f)), f << " differs after stop + resume, 600 grains, 2 threads");
  BOOST_TEST((summary_without_timing(a / "summary.json") == summary_without_timing(b / "summary.json")));
}

// An open channel ([channel]: gravity tilted by the slope) stopped and
// resumed is the uninterrupted run to the bit, with each channel option on
// in turn: none, the walls' friction on the fluid (wall_width, both laws),
// on the grains (grain_wall_mu), the hindered drag (hindrance_exponent) and
// the fluctuations, then all of them at 2 threads. The tilt must be set
// before the checkpoint's grains are loaded: set after, it marks the loaded
// forces stale, the first resumed step rebuilds the neighbour list and sums
// the forces in another order, and the runs part at that step.
BOOST_AUTO_TEST_CASE(stopped_and_resumed_channel_runs_are_bit_identical_with_each_channel_option) {
  TempRoot t("sedrans_test_runs_channel");
  // EXP14's flume shortened: 150 grains on L = 20 d
  const std::vector<std::string> base{"grains.length=20",           "grains.count=150",
                                      "grains.relax_time=100",      "transport.duration=4",
                                      "transport.checkpoint_interval=1"};
  const std::vector<std::pair<std::string, std::vector<std::string>>> variants{
      {"slope", {"channel.wall_width=0"}},
      {"wall_friction_prandtl", {"channel.wall_friction=prandtl"}},  // (the scene's walls, 1.0833 d apart)
      {"wall_friction_yade", {"channel.wall_friction=yade"}},
      {"grain_wall_mu", {"channel.grain_wall_mu=0.4"}},
      {"hindrance", {"coupling.hindrance_exponent=3.1"}},
      {"fluctuations", {"fluctuations.model=langevin", "fluctuations.seed=7"}},
      {"all_2_threads",
       {"channel.grain_wall_mu=0.4", "coupling.hindrance_exponent=3.1",
        "fluctuations.model=langevin", "fluctuations.seed=7", "transport.threads=2"}}};
  std::vector<std::string> series;
  for (const auto& [name, keys] : variants) {
    auto ov = base;
    ov.insert(ov.end(), keys.begin(), keys.end());
    const auto sc = scene::load_scene(scene_file("channel_frey2014_exp14.toml"), ov);
    const fs::path a = t.root / (name + "_a"), b = t.root / (name + "_b");
    scene::run_scene(sc, options(a));
    // (stopped between two checkpoints)
    BOOST_TEST(stop_resume_matches(sc, a, b, 1.5, "stop + resume (" + name + ")") >= 4);
    // each option is on: its run is none of the others
    const std::string ts = core::read_file(a / "timeseries.dat");
    for (std::size_t k = 0; k < series.size(); ++k)
      BOOST_TEST((ts != series[k]), name << " runs as " << variants[k].first << " does");
    series.push_back(ts);
  }
}

// Off by default: a [fluctuations] section with model = "none" is the scene
// without it (same scene hash, so its checkpoints are interchangeable, and
// the same run to the bit); model = "langevin" changes the run.
BOOST_AUTO_TEST_CASE(fluctuations_off_leave_the_run_and_its_scene_hash_unchanged) {
  TempRoot t("sedrans_test_runs_fluct_off");
  const auto plain = scene::load_scene(water_scene(), small(1));
  auto ov = small(1);
  ov.push_back("fluctuations.model=none");
  const auto none = scene::load_scene(water_scene(), ov);
  ov.back() = "fluctuations.model=langevin";
  const auto on = scene::load_scene(water_scene(), ov);
  BOOST_TEST(scene::scene_hash(plain) == scene::scene_hash(none));
  BOOST_TEST(scene::scene_hash(plain) != scene::scene_hash(on));
  // every default written out (the resolved scene of a run) hashes as left out
  fs::create_directories(t.root);
  const fs::path rs = t.root / "resolved_on.toml";
  core::write_file_atomic(rs, on.to_toml());
  BOOST_TEST(scene::scene_hash(scene::load_scene(rs.string())) == scene::scene_hash(on));
  for (const auto& [name, sc] : {std::pair{"plain", &plain}, {"none", &none}, {"on", &on}})
    scene::run_scene(*sc, options(t.root / name));
  BOOST_TEST((core::read_file(t.root / "plain" / "timeseries.dat") == core::read_file(t.root / "none" / "timeseries.dat")));
  BOOST_TEST((core::read_file(t.root / "plain" / "timeseries.dat") != core::read_file(t.root / "on" / "timeseries.dat")));
}

BOOST_AUTO_TEST_CASE(bad_fluctuation_keys_are_refused_naming_them) {
  auto ov = small(1);
  ov.push_back("fluctuations.model=random_walk");
  BOOST_TEST(has(input_error([&] { scene::load_scene(water_scene(), ov); }), "fluctuations.model"));
  ov.back() = "fluctuations.model=langevin";
  ov.push_back("fluctuations.c_u=0.5");  // c_u c_w = 0.635 < 1: no covariance gives the Reynolds stress
  const auto sc = scene::load_scene(water_scene(), ov);
  const std::string e = input_error([&] { scene::transport_case(sc); });
  BOOST_TEST(has(e, "fluctuations.c_u"), e);
  BOOST_TEST(has(e, "reynolds_stress"), e);
  ov.push_back("fluctuations.reynolds_stress=false");
  BOOST_CHECK_NO_THROW(scene::transport_case(scene::load_scene(water_scene(), ov)));
  // a [fluctuations] section is for the scene kinds that read it
  BOOST_TEST(has(input_error([&] {
               scene::load_scene_text("[settling]\n[fluctuations]\nmodel = \"langevin\"\n", "inline.toml");
             }),
             "[fluctuations]"));
}

BOOST_AUTO_TEST_SUITE_END()

// ---- 3. and 7. output folders ----------------------------------------------
BOOST_AUTO_TEST_SUITE(output_folders)

BOOST_AUTO_TEST_CASE(a_locked_folder_is_refused_naming_the_holder) {
  TempRoot t("sedrans_test_runs_lock");
  const fs::path dir = t.root / "locked";
  core::FolderLock held(dir);  // (this process holds it: the run below must not take it again)
  const auto sc = scene::load_scene(scene_file("static_bed.toml"));
  const std::string m = input_error([&] { scene::run_scene(sc, options(dir)); });
  BOOST_TEST(has(m, "is in use by another sedrans run (pid " + std::to_string(::getpid()) + ","), m);
  BOOST_TEST(core::run_files(dir).empty());
}

BOOST_AUTO_TEST_CASE(a_folder_holding_a_run_is_refused_without_force_and_emptied_with_it) {
  TempRoot t("sedrans_test_runs_force");
  const fs::path dir = t.root / "run";
  // a transport folder: checkpoint.bin and the transport tables
  scene::run_scene(scene::load_scene(water_scene(), small(1)), options(dir));
  BOOST_REQUIRE(fs::exists(dir / "checkpoint.bin"));
  core::write_file_atomic(dir / "notes.txt", "the user's own file\n");
  const std::string before = core::read_file(dir / "summary.json");
  const auto settling = scene::load_scene(scene_file("settling_water.toml"));
  const std::string m = input_error([&] { scene::run_scene(settling, options(dir)); });
  BOOST_TEST(has(m, "holds a run ("), m);
  BOOST_TEST(has(m, "--force replaces it"), m);
  BOOST_TEST(core::read_file(dir / "summary.json") == before);  // nothing written
  auto of = options(dir);
  of.force = true;
  scene::run_scene(settling, of);
  // one run's files only: the settling run's, and the user's file kept
  std::set<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.insert(e.path().filename().string());
  const std::set<std::string> want{"scene.resolved.toml", "summary.json", "settling.dat", "notes.txt",
                                   core::lock_file_name};
  BOOST_TEST((left == want));
  BOOST_TEST(has(core::read_file(dir / "scene.resolved.toml"), "[settling]"));
}

BOOST_AUTO_TEST_CASE(every_file_a_run_writes_is_a_run_file) {
  TempRoot t("sedrans_test_runs_files");
  const fs::path dir = t.root / "run";
  auto sets = small(1);
  sets.push_back("transport.vtk_interval=4");
  scene::run_scene(scene::load_scene(water_scene(), sets), options(dir));
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_directory()) continue;
    const fs::path rel = fs::relative(e.path(), dir);
    if (rel == core::lock_file_name) continue;
    BOOST_TEST(core::is_run_file(rel), rel.string() << " is written by a run but not a run file (--force would keep it)");
  }
  BOOST_TEST(fs::exists(dir / "vtk" / "grains_00000.vtu"));
  BOOST_TEST(fs::exists(dir / "vtk" / "fluid_00000.vtu"));
  BOOST_TEST(fs::exists(dir / "snapshots.pvd"));
  // --force empties the folder of them: a rerun without snapshots leaves none behind
  auto of = options(dir);
  of.force = true;
  scene::run_scene(scene::load_scene(water_scene(), small(1)), of);
  BOOST_TEST(!fs::exists(dir / "snapshots.pvd"));
  BOOST_TEST(!fs::exists(dir / "vtk" / "grains_00000.vtu"));
}

BOOST_AUTO_TEST_CASE(stale_temporaries_of_a_killed_run_are_removed_by_the_next_run) {
  TempRoot t("sedrans_test_runs_tmp");
  const fs::path dir = t.root / "run";
  scene::run_scene(scene::load_scene(water_scene(), small(1)), options(dir));
  // what kill -9 during a checkpoint write leaves
  core::write_file_atomic(dir / ".checkpoint.bin.tmp.999999", std::string(1000, 'x'));
  fs::create_directories(dir / "vtk");
  core::write_file_atomic(dir / "vtk" / ".grains_00003.vtk.tmp.999998", "x");
  core::write_file_atomic(dir / ".mine.tmp.12", "the user's");  // not a run file's temporary: kept
  auto o = options(dir);
  o.resume = true;
  scene::run_scene(scene::load_scene((dir / "scene.resolved.toml").string()), o);
  BOOST_TEST(!fs::exists(dir / ".checkpoint.bin.tmp.999999"));
  BOOST_TEST(!fs::exists(dir / "vtk" / ".grains_00003.vtk.tmp.999998"));
  BOOST_TEST(fs::exists(dir / ".mine.tmp.12"));
}

BOOST_AUTO_TEST_SUITE_END()

// ---- 4. every check of run is a check of the scene --------------------------
BOOST_AUTO_TEST_SUITE(check_matches_run)

// Each case the issue found: `check` passed, `run` refused after writing (or
// failed with an internal error). Now load_scene or check_scene refuses it,
// naming the key, and run_scene writes nothing.
BOOST_AUTO_TEST_CASE(values_run_would_refuse_are_refused_by_check_naming_the_key) {
  TempRoot t("sedrans_test_runs_check");
  struct Case {
    std::string scene, set, key;
  };
  const std::vector<Case> cases{
      {"transport_water.toml", "contact.k=1e-308", "contact.k"},
      {"transport_water.toml", "contact.gamma=1e6", "contact.gamma"},
      {"smooth_wall_van_driest.toml", "smooth_wall.kappa=1e-308", "smooth_wall.kappa"},
      {"smooth_wall_van_driest.toml", "smooth_wall.R_c=1e308", "smooth_wall.R_c"},
      {"static_bed.toml", "static_bed.kappa=1e-308", "static_bed.kappa"},
      {"static_bed.toml", "static_bed.Re_star=1e-308", "static_bed.Re_star"},
      {"settling_water.toml", "settling.diameter=1e-308", "settling.diameter"},
  };
  int k = 0;
  for (const auto& c : cases) {
    const fs::path dir = t.root / std::to_string(k++);
    const std::string m = input_error([&] {
      const auto sc = scene::load_scene(scene_file(c.scene), {c.set});
      scene::check_scene(sc);
    });
    BOOST_TEST(has(m, c.key), c.set << ": " << (m.empty() ? std::string("accepted by check") : m));
    const std::string mr = input_error([&] { scene::run_scene(scene::load_scene(scene_file(c.scene), {c.set}), options(dir)); });
    BOOST_TEST(!mr.empty(), c.set << ": run did not refuse it as bad input");
    BOOST_TEST(!fs::exists(dir), c.set << ": run wrote " << dir.string());
  }
}

BOOST_AUTO_TEST_SUITE_END()

// ---- 5. memory --------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(memory)

struct Memory {  // a machine of 2 GB for the test
  Memory() { ::setenv("SEDRANS_MEMORY_BYTES", "2000000000", 1); }
  ~Memory() { ::unsetenv("SEDRANS_MEMORY_BYTES"); }
};

BOOST_AUTO_TEST_CASE(a_scene_beyond_the_memory_is_refused_with_the_estimate_and_the_keys) {
  Memory m;
  const std::string g = input_error([] {
    scene::check_scene(scene::load_scene(water_scene(), {"grains.count=100000000", "grains.length=100000"}));
  });
  BOOST_TEST(has(g, "the run needs about"), g);
  BOOST_TEST(has(g, "more than the 2.0 GB available"), g);
  BOOST_TEST(has(g, "lower grains.count"), g);
  const std::string c = input_error([] {
    scene::check_scene(scene::load_scene(water_scene(), {"coupling.z_top=1e8", "coupling.growth=1", "coupling.dz_fraction=0.001"}));
  });
  BOOST_TEST(has(c, "mesh nodes"), c);
  BOOST_TEST(has(c, "lower coupling.z_top"), c);
  // the scenes of the repository fit
  BOOST_CHECK_NO_THROW(scene::check_scene(scene::load_scene(water_scene())));
}

BOOST_AUTO_TEST_CASE(the_checkpoint_reader_refuses_a_file_larger_than_the_scene_can_need) {
  TempRoot t("sedrans_test_runs_ckpt_size");
  fs::create_directories(t.root);
  core::CheckpointExpect ex;
  ex.max_bytes = 1000;
  core::write_file_atomic(t.root / "big.bin", std::string(5000, 'x'));
  std::string m = input_error([&] { (void)core::CheckpointReader::from_file(t.root / "big.bin", ex); });
  BOOST_TEST(has(m, "larger than the 1000 bytes a checkpoint of this scene can need"), m);
  fs::create_symlink("/dev/zero", t.root / "zero.bin");
  m = input_error([&] { (void)core::CheckpointReader::from_file(t.root / "zero.bin", ex); });
  BOOST_TEST(has(m, "not a regular file"), m);
  // the bound of the small scene is met by its own checkpoint
  const auto c = scene::transport_case(scene::load_scene(water_scene(), small(1)));
  BOOST_TEST(scene::transport_memory(c).checkpoint_max < 100000000u);
  BOOST_TEST(scene::transport_memory(c).checkpoint_max > 1000000u);
}

BOOST_AUTO_TEST_SUITE_END()

// ---- 6. names and values ------------------------------------------------------
BOOST_AUTO_TEST_SUITE(names_and_values)

std::string refusal(const std::vector<std::string>& sets, const std::string& scene = "transport_water.toml") {
  return input_error([&] { (void)scene::load_scene(scene_file(scene), sets); });
}

BOOST_AUTO_TEST_CASE(a_repeated_set_key_is_refused) {
  const std::string m = refusal({"transport.theta=0.2", "transport.theta=0.4"});
  BOOST_TEST(has(m, "'transport.theta' = 0.4: given twice"), m);
}

BOOST_AUTO_TEST_CASE(a_newline_in_a_set_value_is_refused) {
  const std::string m = refusal({"transport.theta=0.2\ntransport.Re=5"});
  BOOST_TEST(has(m, "a control character (byte 10, e.g. a newline)"), m);
}

BOOST_AUTO_TEST_CASE(negative_values_other_than_minus_one_are_refused) {
  for (const std::string s : {"transport.exchange_start=-0.5", "transport.log_z_min=-0.5", "transport.log_z_max=0"}) {
    const std::string m = refusal({s});
    BOOST_TEST(has(m, s.substr(0, s.find('='))), s << ": " << m);
    BOOST_TEST(has(m, "allowed -1 (automatic) or"), s << ": " << m);
  }
  const std::string m = refusal({"settling.duration=-0.5"}, "settling_water.toml");
  BOOST_TEST(has(m, "settling.duration"), m);
  BOOST_CHECK_NO_THROW(scene::load_scene(scene_file("settling_water.toml"), {"settling.duration=-1"}));
  BOOST_CHECK_NO_THROW(scene::load_scene(water_scene(), {"transport.log_z_min=-1", "transport.exchange_start=0"}));
}

BOOST_AUTO_TEST_CASE(an_integer_beyond_64_bits_is_refused_as_written) {
  std::string m = refusal({"grains.seed=99999999999999999999"});
  BOOST_TEST(has(m, "99999999999999999999"), m);
  BOOST_TEST(has(m, "integer out of the 64-bit range"), m);
  BOOST_TEST(!has(m, "9223372036854775807"), m);
  m = input_error([] {
    (void)scene::load_scene_text("[transport]\n[grains]\nseed = 99999999999999999999\n", "over.toml");
  });
  BOOST_TEST(has(m, "over.toml:3"), m);
  BOOST_TEST(has(m, "integer out of the 64-bit range"), m);
}

// The executable refuses such names (cli_runs_test.sh); what a library
// caller writes stays valid UTF-8 JSON and one-line TOML comments.
BOOST_AUTO_TEST_CASE(names_written_into_the_outputs_stay_valid_utf8_on_one_line) {
  BOOST_TEST(core::json_escape("bad\xff.toml") == "bad\\ufffd.toml");
  BOOST_TEST(core::json_escape("gr\xc3\xa8s") == "gr\xc3\xa8s");  // (well-formed UTF-8 kept)
  auto sc = scene::load_scene(scene_file("static_bed.toml"));
  sc.source = "two\nlines.toml";
  const std::string toml = sc.to_toml();
  BOOST_TEST(toml.substr(0, toml.find('\n')) == "# resolved scene (defaults filled in) from two\\nlines.toml");
}

BOOST_AUTO_TEST_CASE(a_huge_value_is_not_echoed_whole) {
  const std::string big(10 * 1000 * 1000, 'a');
  const std::string m = refusal({"grains.layout=" + big});
  BOOST_TEST(m.size() < 2000u);
  BOOST_TEST(has(m, "... (10000002 bytes)"), m.substr(0, 300));
}

BOOST_AUTO_TEST_SUITE_END()

// ---- issue 32 item 5: messages name real keys --------------------------------
BOOST_AUTO_TEST_SUITE(message_keys)

// Every "section.key" in a string literal of src/ whose section is a scene
// section must be a key of that section (a message that tells the user to
// raise max_time, or cites a key of another scene kind, is caught here).
BOOST_AUTO_TEST_CASE(every_key_named_in_the_sources_exists_in_the_schema) {
  std::set<std::string> sections;
  for (const auto& s : scene::section_specs()) sections.insert(s.name);
  const std::regex literal(R"re("([^"\\]|\\.)*")re");
  const std::regex dotted(R"(\b([a-z_]+)\.([A-Za-z_][A-Za-z0-9_]*))");
  int named = 0;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(SEDRANS_SOURCE_DIR) / "src")) {
    const auto ext = e.path().extension();
    if (ext != ".cpp" && ext != ".hpp") continue;
    std::string text;  // (without the #include lines: file names are not keys)
    {
      std::istringstream in(core::read_file(e.path()));
      for (std::string line; std::getline(in, line);)
        if (line.rfind("#include", 0) != 0) text += line + "\n";
    }
    for (auto it = std::sregex_iterator(text.begin(), text.end(), literal); it != std::sregex_iterator(); ++it) {
      const std::string lit = it->str();
      for (auto jt = std::sregex_iterator(lit.begin(), lit.end(), dotted); jt != std::sregex_iterator(); ++jt) {
        const std::string sec = (*jt)[1], key = (*jt)[2];
        if (!sections.count(sec)) continue;
        static const std::set<std::string> file_types{"hpp", "cpp", "dat", "toml", "json", "bin", "vtk", "md"};
        if (file_types.count(key)) continue;  // (a file name: static_bed.toml)
        ++named;
        const auto* spec = scene::find_section(sec);
        BOOST_TEST((spec->find(key) != nullptr),
                   e.path().filename().string() << " names " << sec << "." << key << ", which is not a scene key");
      }
    }
  }
  BOOST_TEST(named > 20);
}

BOOST_AUTO_TEST_CASE(a_bed_that_cannot_come_to_rest_names_grains_relax_time) {
  TempRoot t("sedrans_test_runs_relax");
  std::string m;
  try {
    scene::run_scene(scene::load_scene(water_scene(), {"grains.count=150", "grains.length=20", "grains.relax_time=1"}),
                     options(t.root / "r"));
  } catch (const NumericalError& e) {
    m = e.what();
  }
  BOOST_TEST(has(m, "raise grains.relax_time (now 1 sqrt(d/g))"), m);
  BOOST_TEST(!has(m, "max_time"), m);
}

BOOST_AUTO_TEST_CASE(resume_of_a_static_bed_folder_names_the_kind_not_the_checkpoint_interval) {
  TempRoot t("sedrans_test_runs_resume_kind");
  const fs::path dir = t.root / "bed";
  scene::run_scene(scene::load_scene(scene_file("static_bed.toml")), options(dir));
  auto o = options(dir);
  o.resume = true;
  const std::string m = input_error([&] { scene::run_scene(scene::load_scene((dir / "scene.resolved.toml").string()), o); });
  BOOST_TEST(has(m, "--resume continues transport runs only"), m);
  BOOST_TEST(!has(m, "checkpoint_interval"), m);
}

BOOST_AUTO_TEST_SUITE_END()
