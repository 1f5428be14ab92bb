// Probe of the zero-flux inflow (a development aid, not a validation
// driver): runs the quick water L_sat case (s = 2, transport_water.toml) with
// or without the inflow sink (src/coupling/inflow.hpp) and prints, every
// `every` sqrt(d/g), the moving grains (|v| > 0.3 sqrt(g d)) in the two halves
// of the region downstream of the strip, the flux (interval means) 0-10 d
// downstream of the strip and over the downstream half, the fluid velocity
// 1 d above the initial bed surface and the grains caught so far.
// usage: probe_lsat THETA none|sink|feed [T] [L] [N] [every]
//   PROBE_DUMP=file: the grains at the end (x z vx vz mobile); PROBE_FEED_RATE: FeederSpec::max_rate;
//   PROBE_SEGMENTS=M: M fluid columns (LayerSpec::segments; default 1).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "core/output.hpp"
#include "coupling/dem_access.hpp"
#include "coupling/inflow.hpp"
#include "transport_sweep.hpp"

using namespace sedrans;

int main(int argc, char** argv) {
  if (argc < 3) { std::fprintf(stderr, "usage: probe_lsat THETA none|sink|feed [T] [L] [N] [every]\n"); return 2; }
  const double theta = std::atof(argv[1]);
  const std::string mode = argv[2];
  const bool sink = mode == "sink" || mode == "feed";
  const double T = argc > 3 ? std::atof(argv[3]) : 100.0;
  const double L = argc > 4 ? std::atof(argv[4]) : 200.0;
  const int N = argc > 5 ? std::atoi(argv[5]) : 3000;
  const double every_t = argc > 6 ? std::atof(argv[6]) : 5.0;
  auto c = validation::load_transport(
      "transport_water.toml", {"transport.s=2", "transport.theta=" + core::format_double(theta),
                               "grains.length=" + core::format_double(L), "grains.count=" + std::to_string(N)});
  if (const char* m = std::getenv("PROBE_SEGMENTS")) c.layers.segments = std::atoi(m);  // fluid columns (LayerSpec::segments)
  auto bed = scene::prepare_transport_bed(c);
  coupling::CoupledSolver solver(bed.sys, c.flow, c.column, c.layers, c.schedule, bed.phi0.z_surface);
  solver.initialise();
  if (c.kick > 0) solver.kick_surface(c.kick);
  std::optional<coupling::InflowStrip> strip;
  if (sink) strip.emplace(solver, coupling::InflowSpec{});
  std::optional<coupling::BedFeeder> feeder;
  if (mode == "feed") {
    coupling::FeederSpec fs;
    if (const char* r = std::getenv("PROBE_FEED_RATE")) fs.max_rate = std::atof(r);
    feeder.emplace(bed.sys, *strip, bed.phi0.z_surface, bed.phi0.phi_b, fs);
  }
  const coupling::InflowSpec in = strip ? strip->spec() : coupling::InflowSpec{};
  const auto& domain = bed.sys.domain();
  auto downstream = [&](double x) { return domain.offset_x(x, in.x0 + in.width); };
  const double zs = bed.phi0.z_surface, phi_b = bed.phi0.phi_b, span = L - in.width;
  const long every = std::max(1L, std::lround(every_t / bed.sys.dt()));
  long step = 0;
  std::printf("# theta %g %s L %g N %d z_surface %.3f\n", theta, sink ? "sink" : "no sink", L, N, zs);
  std::printf("# t  moving_near moving_far  q_0-10d  q_far  u(z_s+1)  caught  max_lift mean_lift\n");
  double acc_near = 0, acc_far = 0;
  long nacc = 0;
  auto obs = [&](const coupling::CoupledSolver& cs) {
    if (strip) strip->apply(bed.sys);
    if (feeder) feeder->apply(bed.sys);
    const auto& p = cs.system().particles();
    double qn = 0, qf = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto g = coupling::dem_access::grain(p, i);
      if (!g.mobile || downstream(g.x) >= span) continue;
      const double x = downstream(g.x), v = 8.0 * g.r * g.r * g.r * g.vx;
      if (x < 10.0) qn += v;
      else if (x > 0.5 * span) qf += v;
    }
    const double norm = M_PI / 6.0 / phi_b;
    acc_near += qn * norm / 10.0;
    acc_far += qf * norm / (0.5 * span);
    ++nacc;
    if (++step % every != 0) return;
    int mn = 0, mf = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto g = coupling::dem_access::grain(p, i);
      if (!g.mobile || std::hypot(g.vx, g.vz) < 0.3 || downstream(g.x) >= span) continue;
      (downstream(g.x) < 0.5 * span ? mn : mf)++;
    }
    std::printf("%6.1f %5d %5d  %.4g %.4g  %.3f %ld  %.3f %.3f\n", cs.system().time(), mn, mf, acc_near / nacc,
                acc_far / nacc, cs.fluid_u(zs + 1.0), strip ? strip->stats().caught : 0L,
                feeder ? feeder->max_lift() : 0.0, feeder ? feeder->mean_lift() : 0.0);
    std::fflush(stdout);
    acc_near = acc_far = 0;
    nacc = 0;
  };
  solver.run(T, 1, obs);
  if (const char* dump = std::getenv("PROBE_DUMP")) {
    FILE* f = std::fopen(dump, "w");
    const auto& p = solver.system().particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto g = coupling::dem_access::grain(p, i);
      std::fprintf(f, "%.4f %.4f %.4f %.4f %d\n", g.x, g.z, g.vx, g.vz, g.mobile ? 1 : 0);
    }
    std::fclose(f);
  }
  return 0;
}
