// Checkpoints: the container refuses every damaged
// or foreign file with a message naming the file, what is wrong and the
// byte; a transport run stopped at a checkpoint and resumed writes exactly
// the files of an uninterrupted run; a blow-up keeps the last good
// checkpoint.
#define BOOST_TEST_MODULE checkpoint
#include <boost/test/unit_test.hpp>

#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>
#include <unistd.h>

#include "core/checkpoint.hpp"
#include "core/compare.hpp"
#include "core/errors.hpp"
#include "core/output.hpp"
#include "scene/runner.hpp"
#include "scene/schema.hpp"
#include "scene/transport_checkpoint.hpp"
#include "diagnostics/transport.hpp"
#include "run_compare.hpp"
#include <cmath>

namespace fs = std::filesystem;
using namespace sedrans;
using namespace sedrans::test;

namespace {

struct Rec {
  double a;
  std::uint32_t b;
};

std::string sample_file(std::uint64_t hash = 42) {
  core::CheckpointWriter w;
  w.begin_section("first");
  w.put("x", 1.5);
  w.put("n", static_cast<std::int64_t>(-7));
  w.put("flag", true);
  w.put("v", std::vector<double>{1.0, 2.0, 3.0});
  w.end_section();
  w.begin_section("second");
  w.put("name", std::string("bed"));
  w.put("recs", std::vector<Rec>{{0.25, 3}, {0.5, 9}});
  w.put("bytes", std::vector<std::uint8_t>{});
  w.end_section();
  return w.finish(hash);
}

void read_all(core::CheckpointReader& r) {
  r.begin_section("first");
  (void)r.get<double>("x");
  (void)r.get<std::int64_t>("n");
  (void)r.get_flag("flag");
  (void)r.get_vector<double>("v");
  r.end_section();
  r.begin_section("second");
  (void)r.get_string("name");
  (void)r.get_vector<Rec>("recs");
  (void)r.get_vector<std::uint8_t>("bytes");
  r.end_section();
  r.expect_end();
}

std::string refusal(const std::string& bytes, core::CheckpointExpect ex = {42, true, true, true}) {
  try {
    core::CheckpointReader r(bytes, "test.bin", ex);
    read_all(r);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string slurp(const fs::path& p) { return sedrans::core::read_file(p); }

// A small water scene (200 grains, L = 20 d): a few seconds per run.
const std::vector<std::string> small_sets{"grains.length=20",        "grains.count=200",
                                          "transport.duration=4",    "coupling.layer_height=10",
                                          "grains.seed=11",          "transport.checkpoint_interval=1",
                                          "transport.sample_interval=0.05"};
std::string water_scene() { return std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/transport_water.toml"; }

}  // namespace

BOOST_AUTO_TEST_SUITE(checkpoint_format)

BOOST_AUTO_TEST_CASE(round_trip_returns_every_value) {
  core::CheckpointReader r(sample_file(), "test.bin", {42, true, true, true});
  BOOST_TEST(r.scene_hash() == 42u);
  BOOST_TEST(r.version() == core::program_version());
  r.begin_section("first");
  BOOST_TEST(r.get<double>("x") == 1.5);
  BOOST_TEST(r.get<std::int64_t>("n") == -7);
  BOOST_TEST(r.get_flag("flag"));
  BOOST_TEST((r.get_vector<double>("v", 3) == std::vector<double>{1.0, 2.0, 3.0}));
  r.end_section();
  r.begin_section("second");
  BOOST_TEST(r.get_string("name") == "bed");
  const auto recs = r.get_vector<Rec>("recs");
  BOOST_TEST(recs.size() == 2u);
  BOOST_TEST(recs[1].a == 0.5);
  BOOST_TEST(recs[1].b == 9u);
  BOOST_TEST(r.get_vector<std::uint8_t>("bytes").empty());
  r.end_section();
  r.expect_end();
}

BOOST_AUTO_TEST_CASE(bad_magic_is_refused_at_byte_0) {
  std::string b = sample_file();
  b[0] = 'X';
  const auto m = refusal(b);
  BOOST_TEST(has(m, "checkpoint test.bin: bad magic"), m);
  BOOST_TEST(has(m, "at byte 0"), m);
  BOOST_TEST(has(refusal(""), "empty file"));
}

BOOST_AUTO_TEST_CASE(other_format_version_is_refused) {
  std::string b = sample_file();
  const std::uint32_t v = 99;
  std::memcpy(b.data() + 12, &v, 4);
  const auto m = refusal(b);
  BOOST_TEST(has(m, "format version 99, this program reads version " + std::to_string(core::checkpoint_format_version)), m);
}

BOOST_AUTO_TEST_CASE(other_program_version_is_refused) {
  std::string b = sample_file();
  const std::size_t at = b.find(core::program_version());
  BOOST_REQUIRE(at != std::string::npos);
  b[at] = b[at] == '9' ? '8' : '9';
  const auto m = refusal(b);
  BOOST_TEST(has(m, "written by sedrans"), m);
  BOOST_TEST(has(m, std::string("this is sedrans ") + core::program_version()), m);
}

BOOST_AUTO_TEST_CASE(flipped_payload_byte_fails_the_checksum) {
  const std::string good = sample_file();
  for (std::size_t k = good.size() - 30; k < good.size(); ++k) {
    std::string b = good;
    b[k] = static_cast<char>(b[k] ^ 0x10);
    const auto m = refusal(b);
    BOOST_TEST(has(m, "payload checksum mismatch"), "byte " << k << ": " << m);
  }
}

BOOST_AUTO_TEST_CASE(every_truncation_is_refused_with_the_file_named) {
  const std::string good = sample_file();
  BOOST_TEST(refusal(good).empty());
  for (std::size_t k = 0; k < good.size(); ++k) {
    const auto m = refusal(good.substr(0, k));
    BOOST_TEST(has(m, "checkpoint test.bin: "), "length " << k << ": " << m);
  }
  BOOST_TEST(has(refusal(good.substr(0, good.size() - 1)), "truncated"));
  BOOST_TEST(has(refusal(good + "x"), "unexpected bytes after the payload"));
}

BOOST_AUTO_TEST_CASE(foreign_scene_hash_is_refused) {
  const auto m = refusal(sample_file(43));
  BOOST_TEST(has(m, "foreign checkpoint"), m);
  BOOST_TEST(has(m, "0x000000000000002b"), m);
}

BOOST_AUTO_TEST_CASE(garbled_payload_is_refused_by_name_without_the_checksum) {
  // the fuzz target's mode: the decoders themselves must refuse garbage
  std::string b = sample_file();
  const std::size_t at = b.find("recs");
  b[at] = 'X';
  const auto m = refusal(b, {42, true, true, false});
  BOOST_TEST(has(m, "expected field 'recs', found 'Xecs' in section 'second'"), m);
  std::string c = sample_file();
  const std::size_t v = c.find('v', c.find("flag") + 4);  // the item name "v"
  std::uint64_t huge = ~0ULL / 2;
  std::memcpy(c.data() + v + 1 + 1 + 4, &huge, 8);  // its element count
  const auto m2 = refusal(c, {42, true, true, false});
  BOOST_TEST(has(m2, "truncated: field 'v' in section 'first' claims"), m2);
}

BOOST_AUTO_TEST_CASE(scene_hash_ignores_origins_but_not_values) {
  const auto a = scene::load_scene(water_scene(), small_sets);
  const fs::path dir = fs::temp_directory_path() / ("sedrans_test_ckpt_hash_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  core::write_file_atomic(dir / "scene.resolved.toml", a.to_toml());
  const auto b = scene::load_scene((dir / "scene.resolved.toml").string());
  BOOST_TEST(scene::scene_hash(a) == scene::scene_hash(b));
  auto sets = small_sets;
  sets.push_back("transport.theta=0.31");
  BOOST_TEST(scene::scene_hash(a) != scene::scene_hash(scene::load_scene(water_scene(), sets)));
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(checkpoint_resume)

BOOST_AUTO_TEST_CASE(resumed_run_is_bit_identical_and_bad_checkpoints_are_refused) {
  const fs::path root = fs::temp_directory_path() / ("sedrans_test_ckpt_resume_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const auto sc = scene::load_scene(water_scene(), small_sets);
  // A: uninterrupted
  BOOST_TEST(complete(scene::run_scene(sc, options(root / "a"))));
  // B: stopped at t = 1.5 (between two checkpoints), then resumed
  auto ob = options(root / "b");
  ob.stop_after = 1.5;
  const auto sb = scene::run_scene(sc, ob);
  BOOST_TEST(!complete(sb));
  BOOST_REQUIRE(fs::exists(root / "b" / "checkpoint.bin"));
  {  // a stopped run reports its cost so far, whether or not its outputs so far could be written
    const std::string stopped = slurp(root / "b" / "summary.json");
    BOOST_TEST(has(stopped, "\"dem_wall_s\""), stopped);
    BOOST_TEST(has(stopped, "\"fluid_wall_s\""), stopped);
  }
  fs::copy_file(root / "b" / "checkpoint.bin", root / "b_checkpoint_at_1.5.bin");
  BOOST_TEST(complete(resume(root / "b")));
  // C: a blow-up at t = 2.5 keeps the checkpoint of t = 2; resuming from it
  // (without the fault) completes the run
  auto oc = options(root / "c");
  oc.inject_blowup_at = 2.5;
  std::string blowup;
  try {
    scene::run_scene(sc, oc);
  } catch (const NumericalError& e) {
    blowup = e.what();
  }
  BOOST_TEST(has(blowup, "the last good checkpoint"), blowup);
  // checkpoints fall on whole steps: round(1/dt) steps = 1.00013 sqrt(d/g)
  BOOST_TEST(has(blowup, "(t = 2.000"), blowup);
  BOOST_TEST(has(blowup, "is kept: sedrans run --resume"), blowup);
  BOOST_TEST(complete(resume(root / "c")));

  BOOST_TEST(outputs_match(root / "a", root / "b", "stop + resume", true) >= 5);
  BOOST_TEST(outputs_match(root / "a", root / "c", "blow-up + resume", true) >= 5);
  BOOST_TEST(has(summary_without_timing(root / "a" / "summary.json"), "\"q_sat\""));

  // D: a corrupt checkpoint (one payload byte flipped) is refused; the
  // results in the folder are untouched
  fs::create_directories(root / "d");
  for (const char* f : {"scene.resolved.toml", "summary.json"}) fs::copy_file(root / "b" / f, root / "d" / f);
  std::string bytes = slurp(root / "b_checkpoint_at_1.5.bin");
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x01);
  core::write_file_atomic(root / "d" / "checkpoint.bin", bytes);
  const std::string before = slurp(root / "d" / "summary.json");
  std::string m;
  try {
    resume(root / "d");
  } catch (const InputError& e) {
    m = e.what();
  }
  BOOST_TEST(has(m, (root / "d" / "checkpoint.bin").string() + ": payload checksum mismatch"), m);
  BOOST_TEST(slurp(root / "d" / "summary.json") == before);
  // E: a foreign checkpoint (the scene differs in one key) is refused
  fs::create_directories(root / "e");
  fs::copy_file(root / "b_checkpoint_at_1.5.bin", root / "e" / "checkpoint.bin");
  auto sets = small_sets;
  sets.push_back("transport.theta=0.31");
  core::write_file_atomic(root / "e" / "scene.resolved.toml", scene::load_scene(water_scene(), sets).to_toml());
  m.clear();
  try {
    resume(root / "e");
  } catch (const InputError& e) {
    m = e.what();
  }
  BOOST_TEST(has(m, "foreign checkpoint: written for a different scene"), m);
  BOOST_TEST(!fs::exists(root / "e" / "summary.json"));
  // a scene kind without checkpoints is refused by name
  m.clear();
  try {
    auto o = options(root / "f");
    o.resume = true;
    scene::run_scene(scene::load_scene(std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/static_bed.toml"), o);
  } catch (const InputError& e) {
    m = e.what();
  }
  BOOST_TEST(has(m, "--resume continues transport runs only"), m);
  fs::remove_all(root);
}

// A rigid bed (grains.bed = "rigid") resumes to the same run: the frozen
// grains are restored fixed, and the fluid and the diagnostics see them as
// the uninterrupted run did (LayerSpec::fixed_in_feedback,
// TransportSpec::fixed_volume come from the scene, not the checkpoint).
BOOST_AUTO_TEST_CASE(resumed_rigid_bed_run_is_bit_identical) {
  const fs::path root = fs::temp_directory_path() / ("sedrans_test_ckpt_resume_rigid_" + std::to_string(::getpid()));
  fs::remove_all(root);
  std::vector<std::string> sets;
  for (const auto& k : small_sets)
    if (k.rfind("grains.count=", 0) != 0) sets.push_back(k);
  for (const char* k : {"grains.count=140", "grains.bed=\"rigid\"", "grains.stock=10", "transport.theta=0.5"})
    sets.push_back(k);
  const auto sc = scene::load_scene(water_scene(), sets);
  BOOST_TEST(complete(scene::run_scene(sc, options(root / "a"))));
  BOOST_TEST(stop_resume_matches(sc, root / "a", root / "b", 1.5) >= 4);
  fs::remove_all(root);
}

// Steps of Theta (transport.theta_step): timeseries.dat carries the imposed
// Theta, which follows the square wave as summary.json reports it (switches
// on whole samples), and a run stopped under the other Theta and resumed
// writes the files of the uninterrupted run.
BOOST_AUTO_TEST_CASE(theta_steps_follow_the_schedule_and_resume_bit_identically) {
  const fs::path root = fs::temp_directory_path() / ("sedrans_test_ckpt_steps_" + std::to_string(::getpid()));
  fs::remove_all(root);
  auto sets = small_sets;
  for (const char* k : {"transport.theta_step=0.5", "transport.step_start=1", "transport.step_interval=1.2"})
    sets.push_back(k);
  const auto sc = scene::load_scene(water_scene(), sets);
  const auto sa = scene::run_scene(sc, options(root / "a"));
  BOOST_TEST(complete(sa));
  const double dt = std::get<double>(*sa.find("dt"));
  const double t0 = std::get<double>(*sa.find("step_start")), ti = std::get<double>(*sa.find("step_interval"));
  // within half a sample of the times asked for
  BOOST_TEST(std::fabs(t0 - 1.0) <= 0.5 * 0.05 + dt);
  BOOST_TEST(std::fabs(ti - 1.2) <= 0.5 * 0.05 + dt);
  const auto rows = core::read_table((root / "a" / "timeseries.dat").string());
  BOOST_REQUIRE(rows.size() > 40u);
  int low = 0, high = 0;
  for (const auto& row : rows) {
    BOOST_REQUIRE(row.size() == 7u);
    // the sample at t ends DEM step round(t/dt): Theta 0.3 up to the first switch, then 0.5, 0.3, 0.5, ...
    const long k = std::lround(row[0] / dt), n0 = std::lround(t0 / dt), ni = std::lround(ti / dt);
    const double expect = k <= n0 ? 0.3 : ((k - n0 - 1) / ni) % 2 == 0 ? 0.5 : 0.3;
    BOOST_TEST(row[6] == expect, "t = " << row[0]);
    (row[6] == 0.3 ? low : high) += 1;
  }
  BOOST_TEST(low > 10);
  BOOST_TEST(high > 10);
  // the flux answers the steps: higher on the plateau at 0.5 than before the first step
  double q_before = 0, q_high = 0;
  int nb = 0, nh = 0;
  for (const auto& row : rows) {
    if (row[0] < t0) { q_before += row[1]; ++nb; }
    else if (row[0] > t0 + 0.5 * ti && row[0] <= t0 + ti) { q_high += row[1]; ++nh; }
  }
  BOOST_TEST(q_high / nh > q_before / nb);
  // stopped at 1.5, under theta_step, and resumed
  BOOST_TEST(stop_resume_matches(sc, root / "a", root / "b", 1.5) >= 4);
  fs::remove_all(root);
}

// Stop at the error asked for (transport.target_rel_error): the run stops at
// one of the looks of diagnostics::target_check_times once the target is
// met, says why in summary.json, and a run stopped by a signal between two
// looks and resumed stops at the same step with the same files.
BOOST_AUTO_TEST_CASE(adaptive_run_stops_at_its_target_and_resumes_bit_identically) {
  const fs::path root = fs::temp_directory_path() / ("sedrans_test_ckpt_adaptive_" + std::to_string(::getpid()));
  fs::remove_all(root);
  auto sets = small_sets;
  // (the flux of this box rises for ~20 sqrt(d/g); 5 % is reached at ~50)
  for (const char* k : {"transport.target_rel_error=0.05", "transport.min_duration=16", "transport.max_duration=80"})
    sets.push_back(k);
  const auto sc = scene::load_scene(water_scene(), sets);
  const auto sa = scene::run_scene(sc, options(root / "a"));
  BOOST_TEST(complete(sa));
  const auto* why = sa.find("stop_reason");
  BOOST_REQUIRE(why);
  BOOST_TEST(std::get<std::string>(*why) == "target_rel_error");
  const double T = std::get<double>(*sa.find("duration"));
  const double reached = std::get<double>(*sa.find("target_rel_error_reached"));
  BOOST_TEST_MESSAGE("adaptive run: stopped at t = " << T << " with relative error " << reached);
  BOOST_TEST(T < 80.0);
  BOOST_TEST(T >= 20.0);  // the second look at the earliest
  BOOST_TEST(reached <= 0.05);
  BOOST_TEST(reached > 0.0);
  BOOST_TEST(std::get<double>(*sa.find("q_sat_err")) / std::get<double>(*sa.find("q_sat")) <= 0.05);
  // on a look: T = round(2 x 1.25^k / dt) dt
  bool on_look = false;
  const double dt = std::get<double>(*sa.find("dt"));
  for (double tc : diagnostics::target_check_times(16.0, 80.0))
    on_look = on_look || std::fabs(T - std::round(tc / dt) * dt) < 1e-6 * dt;
  BOOST_TEST(on_look);
  // stopped between two looks and resumed
  BOOST_TEST(stop_resume_matches(sc, root / "a", root / "b", 0.5 * (T + 16.0)) >= 4);
  // an impossible target runs to max_duration and says so
  auto hard = small_sets;
  for (const char* k : {"transport.target_rel_error=1e-6", "transport.min_duration=2", "transport.max_duration=3"})
    hard.push_back(k);
  const auto sh = scene::run_scene(scene::load_scene(water_scene(), hard), options(root / "h"));
  BOOST_TEST(std::get<std::string>(*sh.find("stop_reason")) == "max_duration");
  BOOST_TEST(std::get<double>(*sh.find("duration")) == 3.0, boost::test_tools::tolerance(1e-3));
  fs::remove_all(root);
}

// Continuation (transport.start_from): a run starts from the final state of
// another (transport.end_checkpoint) with Theta changed; the bed preparation
// and the kick are skipped, the bed reference is the neighbour's, and a
// checkpoint of another box is refused by name.
BOOST_AUTO_TEST_CASE(continued_run_starts_from_the_neighbours_final_state) {
  const fs::path root = fs::temp_directory_path() / ("sedrans_test_ckpt_continue_" + std::to_string(::getpid()));
  fs::remove_all(root);
  auto sets = small_sets;
  sets.push_back("transport.end_checkpoint=true");
  const auto sa = scene::run_scene(scene::load_scene(water_scene(), sets), options(root / "a"));
  BOOST_REQUIRE(fs::exists(root / "a" / "checkpoint.bin"));
  auto cont = sets;
  cont.push_back("transport.theta=0.35");
  cont.push_back("transport.start_from=" + (root / "a").string());
  const auto sb = scene::run_scene(scene::load_scene(water_scene(), cont), options(root / "b"));
  BOOST_TEST(complete(sb));
  BOOST_TEST(std::get<double>(*sb.find("theta")) == 0.35);
  BOOST_TEST(std::get<double>(*sb.find("z_surface_initial")) == std::get<double>(*sa.find("z_surface_initial")));
  BOOST_TEST(std::get<double>(*sb.find("phi_b_initial")) == std::get<double>(*sa.find("phi_b_initial")));
  BOOST_TEST(std::get<double>(*sb.find("bed_wall_s")) == 0.0);  // no bed prepared
  // the grains were moving from t = 0: the first samples carry transport
  const auto ts = core::read_table((root / "b" / "timeseries.dat").string());
  BOOST_TEST(ts.front()[1] > 0.2 * std::get<double>(*sb.find("q_sat")));
  const auto fresh = core::read_table((root / "a" / "timeseries.dat").string());
  BOOST_TEST(fresh.front()[1] < ts.front()[1]);
  // another box is refused, naming the file
  std::vector<std::string> other{"grains.length=30", "grains.count=300"};
  for (const auto& k : small_sets)
    if (k.rfind("grains.length", 0) != 0 && k.rfind("grains.count", 0) != 0) other.push_back(k);
  other.push_back("transport.start_from=" + (root / "a" / "checkpoint.bin").string());
  std::string m;
  try {
    scene::run_scene(scene::load_scene(water_scene(), other), options(root / "c"));
  } catch (const InputError& e) {
    m = e.what();
  }
  BOOST_TEST(has(m, (root / "a" / "checkpoint.bin").string()), m);
  BOOST_TEST(has(m, "grains.length"), m);
  // a missing file is refused with the key that named it
  auto missing = small_sets;
  missing.push_back("transport.start_from=" + (root / "nothing").string());
  m.clear();
  try {
    scene::run_scene(scene::load_scene(water_scene(), missing), options(root / "d"));
  } catch (const InputError& e) {
    m = e.what();
  }
  BOOST_TEST(has(m, "transport.start_from"), m);
  fs::remove_all(root);
}

BOOST_AUTO_TEST_SUITE_END()
