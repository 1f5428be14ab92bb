// sedrans_bench_coupled: cost of the coupled DEM-RANS run.
//
//   sedrans_bench_coupled [--length L] [--count N] [--spin T] [--time T]
//                         [--regime water|air|both] [--threads K] [--sort STEPS] [--inner-skin S]
//                         [--bed FILE]   (prepared bed cached in FILE: read if present)
//
// Defaults: the paper's domain (quasi-2D, L = 1000 d, 15000 grains), the
// transport scenes validation/scenes/transport_{water,air}.toml. Both regimes
// start from ONE prepared bed (the bed depends on the grains and the contact
// law only); each runs `spin` sqrt(d/g) to leave the start-up transient (air:
// the surface grains launched by transport.initial_kick are saltating), then
// `time` sqrt(d/g) are timed. Printed per regime: wall time per simulated
// sqrt(d/g), the share in the fluid solve, in the per-grain fluid forces and
// in the DEM, neighbour-list rebuilds per 1000 steps, ns per particle-step
// all-in, the process CPU time per sqrt(d/g), and the projected wall time of
// the paper's run (1000 sqrt(d/g)) with that thread count, whose target is
// 5 minutes with 2 threads. The DEM and the grain fluid forces run on the
// threads, the fluid solve and the binning of the feedback samples on one
// (their sum: serial_share); a one-thread run also prints the Amdahl
// prediction of the 2-thread paper run from its CPU time, which a shared
// machine's load does not inflate as it does a 2-thread wall time.
#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "core/errors.hpp"
#include "coupling/solver.hpp"
#include "dem/bed.hpp"
#include "scene/schema.hpp"
#include "scene/transport_case.hpp"

using namespace sedrans;

namespace {

std::string loadavg() {
  std::FILE* f = std::fopen("/proc/loadavg", "r");
  if (!f) return "n/a";
  char buf[64] = {0};
  const bool ok = std::fgets(buf, sizeof buf, f) != nullptr;
  std::fclose(f);
  std::string s = ok ? std::string(buf) : "n/a";
  return s.substr(0, s.find(' ', s.find(' ', s.find(' ') + 1) + 1));  // 1, 5, 15 min
}

double cpu_now() {  // process CPU time, all threads summed
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Options {
  double length = 1000, spin = 10, time = 5;
  long count = 15000;
  long sort = -1;  // -1: the case's default
  double inner_skin = -1;  // -1: the engine's default (neighbor_list.hpp)
  int threads = 1;
  std::string regime = "both";
  std::string bed_file;  // cache of the prepared bed (LAMMPS data file)
};

// The prepared bed, from the cache file when it exists (same grains in the
// same order, at rest; the springs of the bed at rest start from zero),
// otherwise prepared and written to it.
scene::PreparedBed load_or_prepare_bed(const scene::TransportCase& c, const Options& o) {
  if (o.bed_file.empty() || !std::filesystem::exists(o.bed_file)) {
    auto b = scene::prepare_transport_bed(c);
    if (!o.bed_file.empty()) dem::write_lammps_data(b.sys, o.bed_file, b.phi0.z_surface + 10.0);
    return b;
  }
  const dem::System shape = dem::place_bed(c.bed);
  const auto recs = dem::read_lammps_data(o.bed_file);
  if (recs.size() != shape.particles().size())
    throw InputError("sedrans_bench_coupled: " + o.bed_file + " holds " + std::to_string(recs.size()) +
                     " grains, the scene " + std::to_string(shape.particles().size()) + ": delete the file");
  dem::System sys(shape.domain(), shape.contact(), shape.dt(), shape.neighbor_list().skin);
  const double y = shape.particles().pos[0].y;
  for (const auto& r : recs)
    sys.add({r.pos.x, sys.domain().is_3d() ? r.pos.y : y, r.pos.z}, r.diameter, {}, {}, r.fixed);
  sys.set_threads(c.threads);
  sys.set_sort_interval(c.sort_interval);
  auto phi0 = dem::measure_phi_profile(sys, 0.1);
  return scene::PreparedBed{std::move(sys), std::move(phi0), {}, 0.0};
}

scene::TransportCase load_case(const std::string& name, const Options& o) {
  const std::string path = std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/transport_" + name + ".toml";
  const auto s = scene::load_scene(path, {"grains.length=" + std::to_string(o.length),
                                          "grains.count=" + std::to_string(o.count),
                                          "transport.threads=" + std::to_string(o.threads)});
  return scene::transport_case(s);
}

void run_regime(const std::string& name, const scene::TransportCase& c, const scene::PreparedBed& bed,
                const Options& o) {
  dem::System sys = bed.sys;
  if (o.sort >= 0) sys.set_sort_interval(o.sort);
  if (o.inner_skin >= 0) sys.set_inner_skin(o.inner_skin);
  coupling::CoupledSolver solver(sys, c.flow, c.column, c.layers, c.schedule, bed.phi0.z_surface);
  solver.initialise();
  if (c.kick > 0) solver.kick_surface(c.kick);
  solver.run(o.spin, 0, {});
  const auto s0 = solver.stats();
  const long b0 = sys.neighbor_list().builds, n0 = sys.step_count(), ib0 = sys.neighbor_list().inner_builds;
  const double t0 = now(), c0 = cpu_now();
  solver.run(o.time, 0, {});
  const double wall = now() - t0, cpu = cpu_now() - c0;
  const auto s1 = solver.stats();
  const long steps = sys.step_count() - n0, builds = sys.neighbor_list().builds - b0;
  const long inner_builds = sys.neighbor_list().inner_builds - ib0;
  const double fluid = s1.fluid_wall_s - s0.fluid_wall_s, force = s1.force_wall_s - s0.force_wall_s;
  const double grains = static_cast<double>(sys.particles().mobile_count());
  const double per_unit = wall / o.time;
  std::printf("%-6s s = %-6g Theta = %-5g grains %6.0f  steps %6ld  wall %7.2f s\n", name.c_str(), c.flow.s,
              c.flow.theta, grains, steps, wall);
  std::printf("  wall_s_per_time_unit      %.3f\n", per_unit);
  std::printf("  ns_per_particle_step      %.1f  (all-in)\n", 1e9 * wall / (grains * static_cast<double>(steps)));
  std::printf("  share fluid solve         %.1f %%  (on one thread)\n", 100.0 * fluid / wall);
  const double binning = s1.binning_wall_s - s0.binning_wall_s;
  std::printf("  share grain fluid forces  %.1f %%  (on %d thread(s); of it binning the feedback samples %.1f %%, on one)\n",
              100.0 * force / wall, o.threads, 100.0 * binning / wall);
  std::printf("  share DEM + diagnostics   %.1f %%  (on %d thread(s))\n", 100.0 * (wall - fluid - force) / wall, o.threads);
  std::printf("  spatial reorders           %ld (every %ld steps)\n", sys.sorts(), sys.sort_interval());
  std::printf("  neighbour_builds_per_1000_steps %.1f\n", 1000.0 * static_cast<double>(builds) / static_cast<double>(steps));
  std::printf("  inner_list_builds_per_1000_steps %.1f  (inner skin %g d; %.2f inner / %.2f outer entries per grain)\n",
              1000.0 * static_cast<double>(inner_builds) / static_cast<double>(steps), sys.neighbor_list().inner_skin,
              static_cast<double>(sys.neighbor_list().inbr.size()) / sys.particles().size(),
              static_cast<double>(sys.neighbor_list().pair_count()) / sys.particles().size());
  std::printf("  listed pairs per grain    %.2f  (half list, at the end)\n",
              static_cast<double>(sys.neighbor_list().nbr.size()) / grains);
  std::printf("  contacts per grain        %.2f  (grain-grain + floor, at the end)\n",
              static_cast<double>(sys.contact_count()) / grains);
  std::printf("  load average (1/5/15 min) at the end: %s (this machine has %u hardware threads)\n", loadavg().c_str(),
              std::thread::hardware_concurrency());
  std::printf("  cpu_s_per_time_unit       %.3f  (process CPU time, %d thread(s) summed)\n", cpu / o.time, o.threads);
  std::printf("  paper_run_minutes         %.1f  (predicted wall time of 1000 sqrt(d/g) at %.0f grains with %d thread(s), "
              "the bed's preparation left out; target 5 with 2 threads)\n",
              per_unit * 1000.0 / 60.0, grains, o.threads);
  // Amdahl from a one-thread run: its CPU time (the work, whatever the load)
  // with the fluid solve and the binning on one thread and the rest on two,
  // at the ideal speed-up 2 and at the DEM's 2-thread speed-up of 1.7
  // measured on an idle machine (validation/perf/README.md); the DEM's own
  // serial parts (the outer neighbour list builds) are in the rest.
  const double serial = (fluid + binning) / wall;
  std::printf("  serial_share              %.1f %%  (fluid solve + binning: one thread at every thread count)\n",
              100.0 * serial);
  if (o.threads == 1)
    std::printf("  amdahl_paper_run_minutes_2_threads %.1f (rest 2x faster) to %.1f (rest 1.7x)  (from cpu_s_per_time_unit)\n",
                cpu / o.time * (serial + (1.0 - serial) / 2.0) * 1000.0 / 60.0,
                cpu / o.time * (serial + (1.0 - serial) / 1.7) * 1000.0 / 60.0);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    Options o;
    for (int a = 1; a < argc; ++a) {
      const std::string k = argv[a];
      if (a + 1 >= argc) throw InputError("sedrans_bench_coupled: " + k + " needs a value");
      const std::string v = argv[++a];
      if (k == "--length") o.length = std::stod(v);
      else if (k == "--count") o.count = std::stol(v);
      else if (k == "--spin") o.spin = std::stod(v);
      else if (k == "--time") o.time = std::stod(v);
      else if (k == "--threads") o.threads = std::stoi(v);
      else if (k == "--regime") o.regime = v;
      else if (k == "--sort") o.sort = std::stol(v);
      else if (k == "--inner-skin") o.inner_skin = std::stod(v);
      else if (k == "--bed") o.bed_file = v;
      else throw InputError("sedrans_bench_coupled: unknown option '" + k + "' (see the header of bench_coupled.cpp)");
    }
    if (o.regime != "water" && o.regime != "air" && o.regime != "both")
      throw InputError("sedrans_bench_coupled: --regime " + o.regime + " (allowed water, air, both)");
    std::printf("== sedrans coupled DEM-RANS benchmark (quasi-2D, L = %g d, %ld grains, %d thread(s)) ==\n", o.length,
                o.count, o.threads);
    std::printf("spin-up %g sqrt(d/g), timed %g sqrt(d/g) per regime\n", o.spin, o.time);
    std::vector<std::string> names;
    if (o.regime != "air") names.push_back("water");
    if (o.regime != "water") names.push_back("air");
    const auto first = load_case(names.front(), o);
    const double tb = now();
    const scene::PreparedBed bed = load_or_prepare_bed(first, o);
    std::printf("bed prepared in %.1f s (phi_b %.3f)\n", now() - tb, bed.phi0.phi_b);
    for (const auto& n : names) {
      const auto c = n == names.front() ? first : load_case(n, o);
      if (c.bed.n_grains != first.bed.n_grains || c.bed.length_x != first.bed.length_x ||
          c.bed.polydispersity != first.bed.polydispersity || c.bed.seed != first.bed.seed)
        throw InputError("sedrans_bench_coupled: the water and air scenes describe different beds");
      run_regime(n, c, bed, o);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sedrans_bench_coupled: %s\n", e.what());
    return 2;
  }
  return 0;
}
