// sedrans_bench: cost of the DEM engine on settled beds.
//
//   sedrans_bench                      full table (quasi-2D + 3D peer scene, 1/2 threads,
//                                      memory, scaling 1e3..1e6), exports the peer scene
//   sedrans_bench --scaling N [--rounds R]
//                                      the scaling table alone, up to N grains (1e6: the
//                                      full table's), R timed blocks per bed (default 5)
//   sedrans_bench --order-study [--rounds R]
//                                      the 1e6-grain wide 3D bed in other cell orders
//                                      (y-strips, Morton) against the engine's, and the
//                                      1e6-grain strip: ratios to the 1e4-grain bed
//   sedrans_bench --time FILE [--steps N] [--threads T] [--blocks B]
//                                      time N steps of the bed in a LAMMPS data file
//                                      (the peer scene: used by validation/perf/run_peers.sh);
//                                      with B > 1 the N steps are timed in B blocks and the
//                                      median and the fastest block are printed (the fastest
//                                      is the least disturbed by other tenants of the machine);
//                                      --inner-skin S sets the inner list's skin (0: one-level list);
//                                      --print-blocks prints every block's time;
//                                      --batched-pairs forces the batched (non-AVX) contact
//                                      and kick-drift passes (same values, for timing them);
//                                      --reference runs the reference contact pass (one pair
//                                      at a time) and the scalar kick-drift (same values);
//                                      --no-avx512 keeps the AVX forms of the contact passes
//                                      on a CPU with AVX-512 (same values);
//                                      --kick-drift-avx2 keeps only the kick-drift at AVX2;
//                                      --unfused runs the force pass and the next kick-drift
//                                      one after the other instead of fused (same values);
//                                      --check-inner checks every grain's inner displacement
//                                      in every step (System::EngineOptions::inner_bound = false; same
//                                      values);
//                                      --units S cuts a threaded step into S work units
//                                      (System::set_work_units; the default follows the
//                                      grain count);
//                                      --row-prefetch / --no-row-prefetch: the contact
//                                      passes' row prefetch always / never (EngineOptions::prefetch;
//                                      by default only on beds larger than the caches; same
//                                      values); --copies K times K copies of the bed
//                                      side by side along x (K = 7: 105000 grains)
//   sedrans_bench --time quasi2d ...   the same for the quasi-2D paper bed of the full table
//   sedrans_bench --time FILE|quasi2d --force-pass C [--steps N] [--blocks B] [--threads T]
//                                      N steps, then B blocks of C force evaluations at the
//                                      state reached (histories not advanced, nothing moves):
//                                      the contact pass + gravity and floor, without the
//                                      kick-drift pass and the list builds, and with far less
//                                      spread than whole steps on a shared machine
//   sedrans_bench --write-profile PATH measure phi(z) of a prepared quasi-2D bed, write it
//
// Timings are medians of interleaved repeats (the machine is shared).
#include <algorithm>
#include <array>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <thread>
#include <fstream>
#include <iostream>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "dem/bed.hpp"

using namespace sedrans::dem;
namespace fs = std::filesystem;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

long status_kb(const char* key) {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind(key, 0) == 0) return std::stol(line.substr(std::strlen(key)));
  return 0;
}

double cpu_now() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
// What the command line asks of the engine (every mode) and of the timed bed (--time).
struct BenchOptions {
  EngineOptions engine;  // --reference, --batched-pairs, --no-avx512, --kick-drift-avx2, --unfused, --check-inner, --[no-]row-prefetch
  int units = 0;         // --units: System::set_work_units (0: the default for the grain count)
  int copies = 1;        // --copies K: the bed copied K times along x
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The peer scene: 15000 monodisperse spheres, 200 x 5, flat floor.
BedSpec peer_spec() {
  BedSpec s;
  s.layout = Layout::periodic_3d;
  s.length_x = 200.0;
  s.width_y = 5.0;
  s.n_grains = 15000;
  s.polydispersity = 0.0;
  s.base = Base::flat_floor;
  s.seed = 42;
  s.threads = 1;  // 1000-grain tiles: a second thread only adds barrier waits
  s.rest_kinetic_energy = 1e-6;
  return s;
}

// Paper layout: quasi-2D, polydisperse, rough base; 15000 grains in L = 1000.
BedSpec quasi2d_spec(std::size_t n, double L) {
  BedSpec s;
  s.layout = Layout::quasi_2d;
  s.length_x = L;
  s.width_y = 1.0;
  s.n_grains = n;
  s.polydispersity = 0.2;
  s.base = Base::rough_fixed_grains;
  s.seed = 7;
  s.threads = 1;  // 1000-grain tiles: a second thread only adds barrier waits
  return s;
}

System from_data(const std::vector<GrainRecord>& g, const Domain& dom, const ContactModel& m) {
  System sys(dom, m);
  for (const auto& r : g) sys.add(r.pos, r.diameter, {}, {}, r.fixed);
  sys.sort_spatially();
  return sys;
}

// Copy a periodic bed `tx` times along x and `ty` times along y (ty > 1:
// a 3D bed only), in the engine's spatial order (sort_spatially).
System tiled(const System& src, int tx, int ty = 1) {
  Domain dom = src.domain();
  const double L = dom.length_x, W = dom.width_y;
  dom.length_x = L * tx;
  if (ty > 1) {
    if (!dom.is_3d()) throw sedrans::InputError("tiled: copies along y need a 3D bed");
    dom.width_y = W * ty;
  }
  System sys(dom, src.contact(), src.dt());
  const Particles& p = src.particles();
  for (int u = 0; u < ty; ++u)
    for (int t = 0; t < tx; ++t)
      for (std::size_t i = 0; i < p.size(); ++i)
        sys.add({p.pos[i].x + t * L, p.pos[i].y + u * W, p.pos[i].z}, 2 * p.pos[i].r, {}, {}, p.fixed[i]);
  sys.sort_spatially();
  return sys;
}

// The grains of `src` (at rest, no contact history) in a random memory
// order: a bed whose order is not local, as a bed whose grains have mixed
// over a long run without reordering (the worst case of it).
System shuffled(const System& src, std::uint64_t seed) {
  const Particles& p = src.particles();
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  System sys(src.domain(), src.contact(), src.dt());
  for (std::size_t i : order) sys.add({p.pos[i].x, p.pos[i].y, p.pos[i].z}, 2 * p.pos[i].r, {}, {}, p.fixed[i]);
  return sys;
}

// ns per (mobile) particle-step over `steps` steps after a warm-up, with the
// engine options e; cpu_ns: the same in process CPU time (all threads summed;
// robust to a shared machine).
double time_steps(System& sys, const EngineOptions& e, int threads, long steps, double* cpu_ns = nullptr) {
  sys.set_engine(e);
  sys.set_threads(threads);
  sys.run(20);
  const double c0 = cpu_now(), t0 = now();
  sys.run(steps);
  const double t1 = now(), c1 = cpu_now();
  if (cpu_ns) *cpu_ns = (c1 - c0) * 1e9 / (static_cast<double>(steps) * sys.particles().mobile_count());
  return (t1 - t0) * 1e9 / (static_cast<double>(steps) * sys.particles().mobile_count());
}

}  // namespace
namespace sedrans::dem {
// One force evaluation (gravity, floor and the contact pass) at a frozen
// state, again and again: the histories are not advanced and nothing moves,
// so every call does the same work on the same data. The step's own cost
// less the kick-drift pass and the list builds, with far less spread than
// whole steps on a shared machine (blocks agree within ~1 %).
struct ForcePassProbe {
  static double ns_per_grain(System& s, int calls) {
    s.finish_kick();
    const double t0 = now();
    for (int c = 0; c < calls; ++c) s.compute_forces(false);
    return (now() - t0) * 1e9 / (static_cast<double>(calls) * s.p_.mobile_count());
  }
};
}  // namespace sedrans::dem
namespace {

// Head-on collision of two mean grains (no gravity): measured e and t_c with
// dt = t_c/N, against the closed form. The accuracy study behind N = 50.
void accuracy_study() {
  const ContactModel m = ContactModel::paper();
  const double tc = m.normal.contact_time(0.5), e = m.normal.restitution(0.5);
  std::printf("accuracy study (head-on pair, paper k, gamma): N = t_c/dt, relative errors\n");
  std::printf("%8s %14s %14s\n", "N", "err(e)", "err(t_c)");
  for (int N : {10, 20, 50, 100, 200}) {
    Domain dom;
    dom.layout = Layout::periodic_3d;
    dom.length_x = dom.width_y = 20.0;
    dom.gravity = {0, 0, 0};
    System sys(dom, m, tc / N);
    sys.add({10, 10, 6.01}, 1.0, {0, 0, -1.0});
    sys.add({10, 10, 5.0}, 1.0);
    auto gap = [&] { return sys.particles().pos[0].z - sys.particles().pos[1].z - 1.0; };
    double g0 = gap(), ts = -1, te = -1;
    while (te < 0 && sys.time() < 1.0) {
      sys.step();
      const double g = gap();
      if (ts < 0 && g <= 0) ts = sys.time() - sys.dt() * g / (g - g0);
      if (ts >= 0 && g > 0 && g0 <= 0) te = sys.time() - sys.dt() * g / (g - g0);
      g0 = g;
    }
    const double em = sys.particles().mot[0].vz - sys.particles().mot[1].vz;
    std::printf("%8d %14.2e %14.2e\n", N, std::abs(em / e - 1.0), std::abs((te - ts) / tc - 1.0));
  }
}

fs::path exe_dir() { return fs::canonical("/proc/self/exe").parent_path(); }

// The 3D peer scene read from a LAMMPS data file (box from its header).
System peer_system(const std::string& file) {
  const auto grains = read_lammps_data(file);
  Domain dom;
  dom.layout = Layout::periodic_3d;
  dom.length_x = 200.0;
  dom.width_y = 5.0;
  dom.floor_z = 0.0;
  {  // box from the header
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream ls(line);
      double a, b;
      std::string k1, k2;
      if (ls >> a >> b >> k1 >> k2) {
        if (k1 == "xlo") dom.length_x = b - a;
        if (k1 == "ylo") dom.width_y = b - a;
      }
      if (line.rfind("Atoms", 0) == 0) break;
    }
  }
  return from_data(grains, dom, ContactModel::paper());
}

// The quasi-2D paper bed of the full bench (15 copies of a settled
// 1000-grain tile, L = 1000 d; settling the tile takes a few seconds).
System quasi2d_paper_bed() {
  BedReport rep;
  const System tile = prepare_bed(quasi2d_spec(1000, 1000.0 / 15.0), &rep);
  return tiled(tile, 15);
}

// The compiler of this build (the engine's is the same: one CMake project).
std::string compiler() {
#if defined(__clang__)
  std::string v = "Clang " __clang_version__;
#elif defined(__GNUC__)
  std::string v = "GCC " __VERSION__;
#else
  std::string v = "an unknown compiler";
#endif
  while (!v.empty() && v.back() == ' ') v.pop_back();
  return v;
}

// The machine, the vector forms in use and the compiler (every mode prints it first).
void print_machine(const EngineOptions& e) {
  std::ifstream cpu("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(cpu, line))
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  std::printf("machine: %s, %u hardware threads; %s; built with %s\n", model.c_str(),
              std::thread::hardware_concurrency(), describe(engine_forms(e)).c_str(), compiler().c_str());
}

// file: a LAMMPS data file of the 3D peer scene, or "quasi2d" for the quasi-2D paper bed.
int run_time_mode(const BenchOptions& opt, const std::string& file, long steps, int threads, int blocks,
                  double inner_skin, bool print_blocks, int force_pass) {
  System sys = file == "quasi2d" ? quasi2d_paper_bed() : peer_system(file);
  if (opt.copies > 1) sys = tiled(sys, opt.copies);
  sys.set_engine(opt.engine);
  sys.set_work_units(opt.units);
  if (inner_skin >= 0) {
    sys.set_inner_skin(inner_skin);
    sys.mutable_particles();  // the list is built again, with that inner skin, before the first step
  }
  if (force_pass > 0) {  // `steps` steps, then blocks of force_pass evaluations at the state reached
    sys.set_threads(threads);
    sys.run(steps);
    std::vector<double> ns;
    for (int b = 0; b < blocks; ++b) ns.push_back(sedrans::dem::ForcePassProbe::ns_per_grain(sys, force_pass));
    std::sort(ns.begin(), ns.end());
    std::printf("sedrans: %zu grains after %ld steps, %d thread(s), inner list entries/grain = %.2f\n",
                sys.particles().size(), steps, threads,
                static_cast<double>(sys.neighbor_list().inbr.size()) / sys.particles().size());
    std::printf("sedrans_force_pass_ns_per_grain %.2f  (median of %d blocks of %d evaluations; fastest %.2f)\n",
                ns[ns.size() / 2], blocks, force_pass, ns.front());
    return 0;
  }
  std::vector<double> block_ns;
  const long per_block = std::max(1L, steps / blocks);
  double cpu_ns = 0;  // (of the last block)
  for (int b = 0; b < blocks; ++b) block_ns.push_back(time_steps(sys, opt.engine, threads, per_block, &cpu_ns));
  const double ns = median(block_ns);
  if (print_blocks)
    for (double b : block_ns) std::printf("sedrans_block_ns_per_particle_step %.2f\n", b);
  std::printf("sedrans: %zu grains, %ld steps, %d thread(s), dt = %.6g, contacts/grain = %.2f, "
              "list entries/grain = %.2f (inner %.2f), list builds = %ld (inner %ld)\n",
              sys.particles().size(), steps, threads, sys.dt(),
              2.0 * sys.contact_count() / sys.particles().size(),
              static_cast<double>(sys.neighbor_list().pair_count()) / sys.particles().size(),
              static_cast<double>(sys.neighbor_list().inbr.size()) / sys.particles().size(),
              sys.neighbor_list().builds, sys.neighbor_list().inner_builds);
  std::printf("sedrans: inner checks left out in %ld of the fused steps' kick-drifts, redone after %ld of them\n",
              sys.inner_checks_skipped(), sys.inner_checks_redone());
  std::printf("sedrans_ns_per_particle_step %.2f\n", ns);
  {  // FNV-1a of the final positions, velocities and angular velocities (the
     // state, not the per-grain constants): equal hashes = bit-identical trajectories
    const Particles& p = sys.particles();
    std::uint64_t h = 1469598103934665603ULL;
    auto mix = [&](const void* data, std::size_t bytes) {
      const auto* c = static_cast<const unsigned char*>(data);
      for (std::size_t k = 0; k < bytes; ++k) { h ^= c[k]; h *= 1099511628211ULL; }
    };
    for (std::size_t i = 0; i < p.size(); ++i) {
      mix(&p.pos[i].x, 3 * sizeof(double));
      mix(&p.mot[i].vx, 6 * sizeof(double));
    }
    std::printf("sedrans_state_hash %016llx  (after %ld steps)\n", static_cast<unsigned long long>(h), sys.step_count());
  }
  if (blocks > 1)
    std::printf("sedrans_ns_per_particle_step_fastest_block %.2f  (of %d blocks of %ld steps)\n",
                *std::min_element(block_ns.begin(), block_ns.end()), blocks, per_block);
  std::printf("sedrans_cpu_ns_per_particle_step %.2f  (process CPU time of the last block; all threads summed)\n", cpu_ns);
  return 0;
}

int run_profile_mode(const std::string& path) {
  BedReport rep;
  const BedSpec spec = quasi2d_spec(15000, 1000.0);
  System sys = prepare_bed(spec, &rep);
  const PhiProfile prof = measure_phi_profile(sys, 0.1);
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "quasi-2D bed: %zu mobile + %zu fixed grains, L = 1000 d, box thickness 1 d, "
                "d uniform in [0.8, 1.2] d (seed %llu), rough base of fixed grains",
                spec.n_grains, rep.fixed_grains, static_cast<unsigned long long>(spec.seed));
  std::vector<std::string> comments{buf};
  std::snprintf(buf, sizeof buf,
                "contact: k = 5000, gamma = 4.7, mu = 0.5, k_t = 2/7 k, dt = t_c/50; relaxed %.1f sqrt(d/g) "
                "to kinetic energy %.2g m g d per grain (gamma_t = 2.35 while relaxing only)",
                rep.settle_time, rep.kinetic_energy_per_grain);
  comments.emplace_back(buf);
  comments.emplace_back("written by: build/sedrans_bench --write-profile data/bed_profile_quasi2d.dat");
  write_phi_profile(prof, path, comments);
  std::printf("phi_b %.4f  (z_surface %.3f d), written to %s\n", prof.phi_b, prof.z_surface, path.c_str());
  return 0;
}

System peer_tile(BedReport* rep);

// The grains of `src` (at rest, no contact history) in another memory
// order of the cells (size c = 2 r_max + skin, as the engine's), for
// sedrans_bench --order-study: strip_cells > 0: the (x, y) plane cut into
// strips of that many cells along y, each ordered by (x-column, z-slab, y)
// (a strip as wide as the box: the engine's order); 0: the (x, y) columns
// in Morton (Z-curve) order, z within a column.
enum class CellOrder { strips, morton };
System reordered(const System& src, CellOrder how, std::uint64_t strip_cells) {
  const Particles& p = src.particles();
  const double c = 2.0 * p.max_radius() + src.neighbor_list().skin;
  std::vector<std::array<std::uint64_t, 4>> key(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto ix = static_cast<std::uint64_t>(std::max(0.0, std::floor(p.pos[i].x / c)));
    const auto iz = static_cast<std::uint64_t>(std::max(0.0, std::floor(p.pos[i].z / c + 1e3)));
    const auto iy = static_cast<std::uint64_t>(std::max(0.0, std::floor(p.pos[i].y / c)));
    if (how == CellOrder::morton) {
      std::uint64_t m = 0;
      for (int b = 0; b < 21; ++b) m |= ((ix >> b) & 1u) << (2 * b) | ((iy >> b) & 1u) << (2 * b + 1);
      key[i] = {m, iz, 0, 0};
    } else {
      key[i] = {iy / strip_cells, ix, iz, iy % strip_cells};
    }
  }
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return key[a] < key[b]; });
  System sys(src.domain(), src.contact(), src.dt());
  for (std::size_t i : order) sys.add({p.pos[i].x, p.pos[i].y, p.pos[i].z}, 2 * p.pos[i].r, {}, {}, p.fixed[i]);
  return sys;
}

// sedrans_bench --order-study: the 1e6-grain wide 3D bed of the scaling
// table (267 x 250 d) in other cell orders, and the 1e6-grain strip; each
// timed in `rounds` blocks of 20 whole steps and of 4 force evaluations
// (ForcePassProbe), each right after the same on the 1e4-grain wide bed;
// printed: the medians of the ratios (steps: of CPU times).
int run_order_study(const EngineOptions& e, int rounds) {
  BedReport rep;
  const System tile3 = peer_tile(&rep);
  System ref = tiled(tile3, 2, 5);
  std::vector<System> beds;
  std::vector<std::string> names;
  {
    const System w = tiled(tile3, 20, 50);
    beds.push_back(reordered(w, CellOrder::strips, std::uint64_t{1} << 40));
    names.emplace_back("wide, (x, z, y) cells (boxes under 32 columns)");
    beds.push_back(reordered(w, CellOrder::strips, 16));
    names.emplace_back("wide, y-strips of 16 cells");
    beds.push_back(reordered(w, CellOrder::strips, 4));
    names.emplace_back("wide, y-strips of 4 cells");
    beds.push_back(reordered(w, CellOrder::morton, 0));
    names.emplace_back("wide, Morton order of columns (the engine)");
  }
  beds.push_back(tiled(tile3, 1000));
  names.emplace_back("strip 13333 x 5 d (the engine's order)");
  double c;
  time_steps(ref, e, 1, 1000, &c);
  for (auto& b : beds) time_steps(b, e, 1, 20, &c);
  std::vector<std::vector<double>> step_ratio(beds.size()), force_ratio(beds.size());
  for (int r = 0; r < rounds; ++r)
    for (std::size_t k = 0; k < beds.size(); ++k) {
      double c_ref, c_bed;
      time_steps(ref, e, 1, 1000, &c_ref);
      time_steps(beds[k], e, 1, 20, &c_bed);
      step_ratio[k].push_back(c_bed / c_ref);
      const double f_ref = sedrans::dem::ForcePassProbe::ns_per_grain(ref, 200);
      force_ratio[k].push_back(sedrans::dem::ForcePassProbe::ns_per_grain(beds[k], 4) / f_ref);
    }
  std::printf("1e6-grain 3D beds against the 1e4-grain wide bed (1 thread, medians of %d paired blocks):\n", rounds);
  std::printf("%-44s %12s %18s\n", "order", "steps (CPU)", "force pass (wall)");
  for (std::size_t k = 0; k < beds.size(); ++k)
    std::printf("%-44s %12.3f %18.3f\n", names[k].c_str(), median(step_ratio[k]), median(force_ratio[k]));
  return 0;
}

// Engine data of a system [bytes per grain]: the grain arrays, both list
// levels and the floor history (2 doubles per grain).
double engine_bytes_per_grain(const System& s) {
  const std::size_t n = s.particles().size();
  return static_cast<double>(s.particles().bytes() + s.neighbor_list().state_bytes()) / n + 16;
}

// Cost per particle-step as the bed grows, from copies of the settled
// 1000-grain tiles (tile3: the 3D peer scene's, 13.3 x 5 d; tileq: the
// quasi-2D paper bed's, 66.7 d). 3D beds "wide": tiled along x and y to a
// nearly square bed (1e6 grains: 267 x 250 d, the wide 3D domain of a
// user); "strip": tiled along x only (5 d wide, the peer scene's shape);
// "shuffled": the wide bed with its grains in a random memory order (a bed
// whose order is lost), "resorted": that bed after one
// System::reorder_keep_history (what set_sort_interval does at its next
// list build). Each bed is timed in `rounds` blocks, each right after a
// block of the 1e4-grain bed of its layout (wide 3D / quasi-2D); the ratio
// printed is the median of the ratios of those pairs, robust to a host
// whose speed changes between blocks. 1 thread.
void scaling_table(const System& tile3, const System& tileq, const EngineOptions& e, std::size_t max_n, int rounds) {
  struct Size {
    int tx, ty;
  };
  const Size wide[] = {{1, 1}, {2, 5}, {5, 20}, {10, 30}, {20, 50}};  // 1e3, 1e4, 1e5, 3e5, 1e6
  auto steps_for = [](std::size_t n) { return std::max(20L, static_cast<long>(1e7 / static_cast<double>(n))); };
  System ref3 = tiled(tile3, 2, 5), refq = tiled(tileq, 10);
  const long ref3_steps = steps_for(ref3.particles().size()), refq_steps = steps_for(refq.particles().size());
  time_steps(ref3, e, 1, ref3_steps);
  time_steps(refq, e, 1, refq_steps);
  struct Result {
    double ns = 0, cpu = 0, ratio = 0, bytes = 0;
    long builds = 0, inner_builds = 0, steps = 0;
  };
  // rounds of (reference block, bed block); bed is warmed up by time_steps' own 20 steps
  auto measure = [&](System& bed, System& ref, long ref_steps) {
    const long st = steps_for(bed.particles().size());
    const long b0 = bed.neighbor_list().builds, i0 = bed.neighbor_list().inner_builds, s0 = bed.step_count();
    std::vector<double> ns, cpu, ratio;
    for (int r = 0; r < rounds; ++r) {
      double c_ref = 0, c = 0;
      time_steps(ref, e, 1, ref_steps, &c_ref);
      ns.push_back(time_steps(bed, e, 1, st, &c));
      cpu.push_back(c);
      ratio.push_back(c / c_ref);
    }
    return Result{median(ns), median(cpu), median(ratio), engine_bytes_per_grain(bed), bed.neighbor_list().builds - b0,
                  bed.neighbor_list().inner_builds - i0, bed.step_count() - s0};
  };
  std::printf("\nscaling (copies of the settled 1000-grain tiles, 1 thread; ns per particle-step in wall and in "
              "process CPU time, medians of %d blocks; to 1e4: median over the blocks of the ratio of CPU times to "
              "the 1e4-grain bed of the layout timed just before each; engine data per grain; wide: tiled along x "
              "and y, strip: along x, shuffled: the wide bed in a random memory order, resorted: that bed after "
              "one reorder_keep_history):\n",
              rounds);
  std::printf("%9s %-17s %9s %8s %8s %8s %11s  %s\n", "N", "bed", "L x W [d]", "ns/p-st", "CPU ns", "to 1e4", "bytes/grain",
              "list builds outer/inner in steps");
  for (const Size& z : wide) {
    const std::size_t tiles = static_cast<std::size_t>(z.tx) * z.ty;
    if (tiles * tile3.particles().size() > max_n) break;
    auto row = [&](const char* label, System& s, System& ref, long ref_steps) {
      const Result r = measure(s, ref, ref_steps);
      std::printf("%9zu %-17s %4.0f x %-4.0f %8.2f %8.2f %8.3f %11.0f  %ld/%ld in %ld\n", s.particles().mobile_count(), label,
                  s.domain().length_x, s.domain().is_3d() ? s.domain().width_y : 1.0, r.ns, r.cpu, r.ratio, r.bytes,
                  r.builds, r.inner_builds, r.steps);
      return r;
    };
    {
      System w = tiled(tile3, z.tx, z.ty);
      row("3D wide", w, ref3, ref3_steps);
      if (tiles >= 10) {
        System sh = shuffled(w, 1234);
        row("3D wide shuffled", sh, ref3, ref3_steps);
        sh.reorder_keep_history();
        row("3D wide resorted", sh, ref3, ref3_steps);
      }
    }
    if (z.ty > 1) {
      System strip = tiled(tile3, z.tx * z.ty);
      row("3D strip", strip, ref3, ref3_steps);
    }
    // the quasi-2D bed (L x 1 d) stops at 1e5 grains, L = 6667 d: 7 times the paper's domain
    if (tiles <= 100) {
      System q = tiled(tileq, static_cast<int>(tiles));
      row("quasi-2D", q, refq, refq_steps);
    }
  }
  std::printf("peak RSS of the process %.0f MiB (at most two beds of the largest size alive at once, with the "
              "two 1e4 references)\n",
              status_kb("VmHWM:") / 1024.0);
}

// The 3D peer scene's settled 1000-grain tile (200/15 x 5 d; 15 copies
// side by side along x are the peer scene).
System peer_tile(BedReport* rep) {
  BedSpec tile_spec = peer_spec();
  tile_spec.n_grains = 1000;
  tile_spec.length_x = 200.0 / 15.0;
  return prepare_bed(tile_spec, rep);
}

// sedrans_bench --scaling N: the scaling table alone, up to N grains.
int run_scaling_mode(const EngineOptions& e, std::size_t max_n, int rounds) {
  BedReport rep;
  const System tile3 = peer_tile(&rep);
  const System tileq = prepare_bed(quasi2d_spec(1000, 1000.0 / 15.0), &rep);
  scaling_table(tile3, tileq, e, max_n, rounds);
  return 0;
}

int run_full(const EngineOptions& e) {
  std::printf("== sedrans DEM benchmark ==\n");
  const ContactModel m = ContactModel::paper();
  std::printf("contact: k = %g, gamma = %g (force coefficient), mu = %g, k_t = 2/7 k = %.1f, gamma_t = 0\n",
              m.normal.k, m.normal.gamma, m.tangential.mu, m.tangential.k_t);
  std::printf("  pair of mean grains (m_eff = m/2): t_c = %.6f, e = %.4f\n", m.normal.contact_time(0.5),
              m.normal.restitution(0.5));
  std::printf("  grain on fixed base (m_eff = m):   t_c = %.6f, e = %.4f\n", m.normal.contact_time(1.0),
              m.normal.restitution(1.0));
  std::printf("  dt = t_c/%d = %.6g\n", default_steps_per_contact, m.normal.contact_time(0.5) / default_steps_per_contact);
  accuracy_study();
  const long kb0 = status_kb("VmRSS:");

  // ---- 3D peer scene: a settled 1000-grain periodic tile (200/15 x 5 d)
  // copied 15 times along x. The copies of a bed at rest, periodic in x, are
  // a bed at rest (and settling 15000 grains directly takes far longer).
  const fs::path data = exe_dir() / "peer_scene.data";
  double t0 = now();
  BedReport rep;
  const System tile3 = peer_tile(&rep);
  System bed3 = tiled(tile3, 15);
  std::printf("\n3D peer scene: 15000 grains, 200 x 5 d, flat floor: 15 copies of a 1000-grain tile settled in "
              "%.1f sqrt(d/g) (%ld steps, %.0f s wall, 1 thread) to KE/grain %.2g m g d\n",
              rep.settle_time, rep.steps, now() - t0, rep.kinetic_energy_per_grain);
  double zmax = 0;
  for (const auto& q : bed3.particles().pos) zmax = std::max(zmax, q.z);
  write_lammps_data(bed3, data, zmax + 10.0);
  bed3.run(1);
  const PhiProfile prof3 = measure_phi_profile(bed3, 0.1);
  std::printf("  depth %.2f d, phi_b = %.3f, contacts/grain = %.2f; exported to %s\n", prof3.z_surface,
              prof3.phi_b, 2.0 * bed3.contact_count() / 15000.0, data.c_str());
  const auto grains = read_lammps_data(data);

  // ---- quasi-2D paper bed: 15 copies of a settled 1000-grain tile (L = 1000/15 d)
  t0 = now();
  BedReport rep2;
  const System tile2 = prepare_bed(quasi2d_spec(1000, 1000.0 / 15.0), &rep2);
  System bed2 = tiled(tile2, 15);
  bed2.run(1);
  const PhiProfile prof2 = measure_phi_profile(bed2, 0.1);
  std::printf("quasi-2D paper bed: 15000 grains (+%zu fixed), L = 1000 d, polydisperse +-20%%, rough base "
              "(15 copies of a tile settled in %.1f sqrt(d/g), %.0f s wall); phi_b = %.3f, contacts/grain = %.2f\n",
              15 * rep2.fixed_grains, rep2.settle_time, now() - t0, prof2.phi_b,
              2.0 * bed2.contact_count() / bed2.particles().size());

  // ---- timing, interleaved repeats (7: the 2-thread runs move most with
  // the host, since a step waits for both vCPUs)
  const long steps = 1000;
  constexpr int repeats = 7;
  std::vector<double> t3[3], t2[3];
  Domain dom3 = bed3.domain();
  for (int rep_i = 0; rep_i < repeats; ++rep_i) {
    for (int th : {1, 2}) {
      System s3 = from_data(grains, dom3, m);
      t3[th].push_back(time_steps(s3, e, th, steps));
      System s2 = tiled(bed2, 1);
      t2[th].push_back(time_steps(s2, e, th, steps));
    }
  }
  const long hwm = status_kb("VmHWM:");
  auto fastest = [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); };
  std::printf("\n%-34s %12s %12s %10s   %s\n", "ns per particle-step (median of 7)", "1 thread", "2 threads",
              "speed-up", "fastest runs: 1 / 2 threads, speed-up");
  std::printf("%-34s %12.2f %12.2f %10.2f   %.2f / %.2f, %.2f\n", "3D W=5d peer scene (15000)", median(t3[1]),
              median(t3[2]), median(t3[1]) / median(t3[2]), fastest(t3[1]), fastest(t3[2]),
              fastest(t3[1]) / fastest(t3[2]));
  std::printf("%-34s %12.2f %12.2f %10.2f   %.2f / %.2f, %.2f\n", "quasi-2D paper bed (15000)", median(t2[1]),
              median(t2[2]), median(t2[1]) / median(t2[2]), fastest(t2[1]), fastest(t2[2]),
              fastest(t2[1]) / fastest(t2[2]));
  std::printf("sedrans_ns_per_particle_step_3d_1t %.2f\n", median(t3[1]));
  std::printf("sedrans_ns_per_particle_step_3d_2t %.2f\n", median(t3[2]));
  std::printf("sedrans_ns_per_particle_step_q2d_1t %.2f\n", median(t2[1]));
  std::printf("sedrans_ns_per_particle_step_q2d_2t %.2f\n", median(t2[2]));
  {
    System s3 = from_data(grains, dom3, m);
    s3.run(1);
    const auto& nl = s3.neighbor_list();
    const std::size_t n = s3.particles().size();
    const double inner = static_cast<double>(nl.inbr.size()) / n;
    // the sizes of the engine's arrays: grains, both list levels, floor history (2 doubles per grain)
    const double bytes = static_cast<double>(s3.particles().bytes() + nl.state_bytes()) / n + 16;
    std::printf("memory: peak RSS growth %.0f bytes/grain over the whole run so far (two 15000 beds alive, "
                "tiling copies); engine data %.0f bytes/grain (%.2f list entries/grain, %.2f in the inner list)\n",
                (hwm - kb0) * 1024.0 / 30000.0, bytes, static_cast<double>(nl.pair_count()) / n, inner);
  }

  scaling_table(tile3, tile2, e, 1000000, 5);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress visible when piped
  try {
    std::string time_file, profile;
    long steps = 2000;
    int threads = 1, blocks = 1;
    double inner_skin = -1;  // < 0: the engine's default
    bool print_blocks = false;
    int force_pass = 0;
    long scaling = 0;
    bool order_study = false;
    int rounds = 5;
    BenchOptions opt;
    using Form = EngineOptions::Form;
    for (int a = 1; a < argc; ++a) {
      const std::string k = argv[a];
      auto val = [&]() -> std::string {
        if (a + 1 >= argc) throw sedrans::InputError("sedrans_bench: " + k + " needs a value");
        return argv[++a];
      };
      if (k == "--time") time_file = val();
      else if (k == "--steps") steps = std::stol(val());
      else if (k == "--threads") threads = std::stoi(val());
      else if (k == "--blocks") blocks = std::max(1, std::stoi(val()));
      else if (k == "--inner-skin") inner_skin = std::stod(val());
      else if (k == "--print-blocks") print_blocks = true;
      else if (k == "--batched-pairs") opt.engine.form = Form::batched;
      else if (k == "--reference") opt.engine.form = Form::reference;
      else if (k == "--no-avx512") opt.engine.form = Form::avx;
      else if (k == "--kick-drift-avx2") opt.engine.avx512_kick = false;
      else if (k == "--unfused") opt.engine.fused = false;
      else if (k == "--check-inner") opt.engine.inner_bound = false;
      else if (k == "--no-row-prefetch") opt.engine.prefetch = RowPrefetch::off;
      else if (k == "--row-prefetch") opt.engine.prefetch = RowPrefetch::on;
      else if (k == "--copies") {
        opt.copies = std::stoi(val());
        if (opt.copies < 1 || opt.copies > 1000) throw sedrans::InputError("--copies " + std::to_string(opt.copies) + " (allowed: 1 to 1000)");
      }
      else if (k == "--units") opt.units = std::stoi(val());  // (System::set_work_units refuses what it cannot use)
      else if (k == "--write-profile") profile = val();
      else if (k == "--force-pass") force_pass = std::max(1, std::stoi(val()));
      else if (k == "--scaling") {
        scaling = std::stol(val());
        if (scaling < 1000) throw sedrans::InputError("--scaling " + std::to_string(scaling) + " (at least 1000 grains)");
      }
      else if (k == "--rounds") rounds = std::max(1, std::stoi(val()));
      else if (k == "--order-study") order_study = true;
      else throw sedrans::InputError("sedrans_bench: unknown option '" + k +
                                     "' (allowed: --time FILE|quasi2d, --steps N, --threads T, --blocks B, --inner-skin S, --print-blocks, --batched-pairs, --reference, --no-avx512, --kick-drift-avx2, --unfused, --check-inner, --row-prefetch, --no-row-prefetch, --copies K, --units S, --force-pass CALLS, --scaling MAX_GRAINS, --rounds R, --order-study, --write-profile PATH)");
    }
    if (profile.empty()) print_machine(opt.engine);
    if (!time_file.empty()) return run_time_mode(opt, time_file, steps, threads, blocks, inner_skin, print_blocks, force_pass);
    if (!profile.empty()) return run_profile_mode(profile);
    if (order_study) return run_order_study(opt.engine, rounds);
    if (scaling > 0) return run_scaling_mode(opt.engine, static_cast<std::size_t>(scaling), rounds);
    return run_full(opt.engine);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sedrans_bench: %s\n", e.what());
    return 1;
  }
}
