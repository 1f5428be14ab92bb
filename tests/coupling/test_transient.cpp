// Controls for the saturation transients (validate_saturation): a step change
// of the Shields number of a running solver, and the inflow of zero flux
// (sink + strip of still fluid, inflow.hpp).
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <memory>

#include "coupling/dem_access.hpp"
#include "coupling/inflow.hpp"
#include "dem/bed.hpp"
#include "helpers.hpp"

namespace tt = boost::test_tools;
using namespace sedrans;

namespace {
struct Bed {
  dem::System sys{test::quasi2d(40.0), dem::ContactModel::paper()};
  double zs;
  std::unique_ptr<coupling::CoupledSolver> solver;
  explicit Bed(double theta) {
    zs = test::hex_bed(sys, 12, 40);
    coupling::FlowParams flow;
    flow.theta = theta;
    coupling::LayerSpec l;
    l.height = 20.0;
    solver = std::make_unique<coupling::CoupledSolver>(sys, flow, coupling::ColumnSpec{}, l, coupling::Schedule{}, zs);
    solver->initialise();
  }
};
}  // namespace

BOOST_AUTO_TEST_SUITE(transient)

BOOST_AUTO_TEST_CASE(set_theta_gives_the_fluid_of_a_solver_built_at_the_new_theta) {
  Bed stepped(0.3), direct(0.15);
  stepped.solver->set_theta(0.15);
  BOOST_TEST(stepped.solver->flow().theta == 0.15);
  for (double dz : {-1.0, 0.0, 0.5, 2.0, 10.0}) {
    const double z = stepped.zs + dz;
    BOOST_TEST(stepped.solver->fluid_u(z) == direct.solver->fluid_u(z), tt::tolerance(1e-6));
  }
  BOOST_CHECK_THROW(stepped.solver->set_theta(-1.0), InputError);
}

BOOST_AUTO_TEST_CASE(inflow_sink_parks_the_grains_in_transport_that_reach_the_strip_and_leaves_the_bed) {
  Bed b(0.3);
  auto& sys = b.sys;
  coupling::InflowSpec in;
  in.x0 = 20.0;
  in.width = 10.0;  // catch zone [15, 25), strip [20, 30), growth region from 30 on
  const std::size_t rolling = sys.add({16.0, 0.5, b.zs + 0.3}, 1.0, {1.0, 0.0, 0.0});   // catch zone, moving
  const std::size_t flyer = sys.add({23.0, 0.5, b.zs + 3.0}, 1.0, {3.0, 0.0, 0.5});     // strip's upstream half, high
  const std::size_t late = sys.add({27.0, 0.5, b.zs + 3.0}, 1.0, {3.0, 0.0, 0.5});      // strip's downstream half
  const std::size_t free_ = sys.add({35.0, 0.5, b.zs + 3.0}, 1.0, {3.0, 0.0, 0.5});     // growth region
  // bed grains of the catch zone at rest: one of the top layer (stays mobile), one deeper than
  // fixed_depth (made fixed where it is, so that the sink cannot dig into the bed)
  std::size_t resting = sys.particles().size(), deep = resting;
  {
    const auto& p = sys.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.fixed[i] != 0 || p.pos[i].x < 16.0 || p.pos[i].x > 19.0) continue;
      if (p.pos[i].z > b.zs - 0.5 && p.pos[i].z < b.zs) resting = i;
      if (p.pos[i].z < b.zs - 2.0) deep = i;
    }
  }
  BOOST_REQUIRE(resting < sys.particles().size());
  BOOST_REQUIRE(deep < sys.particles().size());
  const auto deep_at = sys.particles().pos[deep];
  coupling::CoupledSolver solver(sys, coupling::FlowParams{}, coupling::ColumnSpec{}, coupling::LayerSpec{},
                                 coupling::Schedule{}, b.zs);
  coupling::InflowStrip strip(solver, in);
  BOOST_TEST(strip.in_catch_zone(15.5));
  BOOST_TEST(strip.in_catch_zone(24.9));
  BOOST_TEST(!strip.in_catch_zone(25.1));
  BOOST_TEST(!strip.in_catch_zone(14.9));
  BOOST_TEST(strip.downstream(30.0) == 0.0);
  BOOST_TEST(strip.downstream(10.0) == 20.0);  // periodic: 40 - 30 + 10
  const auto before = sys.particles().pos[resting];
  strip.apply(sys);
  const auto& q = sys.particles();
  BOOST_TEST(strip.stats().caught == 2);
  BOOST_TEST(strip.stats().caught_volume == 2.0 * M_PI / 6.0, tt::tolerance(1e-12));
  for (std::size_t i : {rolling, flyer}) {
    BOOST_TEST(q.fixed[i] == 1);
    BOOST_TEST(q.mot[i].inv_mass == 0.0);
    BOOST_TEST(q.mot[i].vx == 0.0);
    BOOST_TEST(q.pos[i].z >= strip.z_park());
  }
  // parked grains touch nothing
  for (std::size_t j = 0; j < q.size(); ++j) {
    if (j == rolling) continue;
    const double dx = q.pos[j].x - q.pos[rolling].x, dz = q.pos[j].z - q.pos[rolling].z;
    BOOST_TEST(std::hypot(dx, dz) > q.pos[j].r + q.pos[rolling].r);
  }
  for (std::size_t i : {late, free_}) {
    BOOST_TEST(q.fixed[i] == 0);
    BOOST_TEST(q.mot[i].vx == 3.0);
  }
  BOOST_TEST(strip.stats().fixed > 20);
  BOOST_TEST(q.fixed[deep] == 1);
  BOOST_TEST(q.pos[deep].z == deep_at.z);
  BOOST_TEST(q.fixed[resting] == 0);
  BOOST_TEST(q.pos[resting].x == before.x);
  BOOST_TEST(q.pos[resting].z == before.z);
  // a second pass catches nothing new; the run goes on with the parked grains still
  strip.apply(sys);
  BOOST_TEST(strip.stats().caught == 2);
  const double zp = q.pos[flyer].z;
  solver.run(0.05, 1, [&](const coupling::CoupledSolver&) { strip.apply(sys); });
  BOOST_TEST(sys.particles().pos[flyer].z == zp);
}

BOOST_AUTO_TEST_CASE(bed_feeder_raises_the_base_by_the_deficit_at_its_rate_only_in_the_growth_region) {
  Bed b(0.3);
  auto& sys = b.sys;
  std::vector<std::size_t> base;
  for (int i = 0; i < 40; ++i) base.push_back(sys.add({i + 0.5, 0.5, -0.5}, 1.0, {}, {}, true));
  coupling::InflowSpec in;
  in.x0 = 20.0;
  in.width = 10.0;  // strip [20, 30), catch zone [15, 25): segments centred at 17.5, 22.5, 27.5 are not fed
  coupling::InflowStrip strip(*b.solver, in);
  coupling::FeederSpec fs;  // 5 d segments, updates every 0.05, at most 0.2 d per sqrt(d/g)
  const double phi_b = 0.6;
  coupling::BedFeeder feeder(sys, strip, b.zs, phi_b, fs);
  // take the top three layers of the segment [5, 10) out
  double removed = 0;
  {
    auto& p = sys.mutable_particles();
    long k = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.fixed[i] == 0 && p.pos[i].x >= 5.0 && p.pos[i].x < 10.0 && p.pos[i].z > b.zs - 3.0) {
        coupling::dem_access::park(p, i, 1.5 * static_cast<double>(k), 100.0);
        ++k;
        removed += M_PI / 6.0;
      }
    BOOST_REQUIRE(k > 10);
  }
  const double target = removed / (phi_b * 5.0);
  const long every = std::lround(fs.interval / sys.dt());
  const double per_update = fs.max_rate * sys.dt() * static_cast<double>(every);
  BOOST_REQUIRE(target > 3.0 * per_update);
  for (long s = 0; s < every; ++s) feeder.apply(sys);
  BOOST_TEST(feeder.updates() == 1);
  BOOST_TEST(feeder.lift_at(7.5) == per_update, tt::tolerance(1e-12));  // rate-limited
  const long needed = static_cast<long>(std::ceil(target / per_update)) + 2;
  for (long s = 0; s < needed * every; ++s) feeder.apply(sys);
  BOOST_TEST(feeder.lift_at(7.5) == target, tt::tolerance(1e-12));
  BOOST_TEST(feeder.max_lift() == target, tt::tolerance(1e-12));
  BOOST_TEST(sys.particles().pos[base[7]].z == -0.5 + target, tt::tolerance(1e-12));  // the grain under the centre
  BOOST_TEST(sys.particles().pos[base[5]].z == -0.5 + 0.6 * target, tt::tolerance(1e-12));  // x = 5.5, 3/5 of the way from 2.5
  for (double x : {17.5, 22.5, 27.5, 32.5}) BOOST_TEST(feeder.lift_at(x) == 0.0);  // strip, catch zone; nothing taken
  BOOST_TEST(sys.particles().pos[base[32]].z == -0.5);
  // twice the volume put back: the base comes down again, and no lower than it started
  for (int k = 0; k < 2 * static_cast<int>(std::lround(removed / (M_PI / 6.0))); ++k)
    sys.add({5.0 + 0.1 * k, 0.5, b.zs + 2.0 + 1.1 * k}, 1.0);
  for (long s = 0; s < (needed + 2) * every; ++s) feeder.apply(sys);
  BOOST_TEST(feeder.lift_at(7.5) == 0.0);
  BOOST_TEST(sys.particles().pos[base[7]].z == -0.5);
}

BOOST_AUTO_TEST_CASE(grains_in_the_still_band_feel_the_fluid_at_rest) {
  Bed b(0.3);
  auto& sys = b.sys;
  const std::size_t in_band = sys.add({5.0, 0.5, b.zs + 2.0}, 1.0);
  const std::size_t outside = sys.add({25.0, 0.5, b.zs + 2.0}, 1.0);
  b.solver->set_still_band(0.0, 10.0);
  BOOST_TEST(b.solver->in_still_band(9.9));
  BOOST_TEST(!b.solver->in_still_band(10.1));
  std::vector<dem::Load> buf(sys.particles().size(), dem::Load{});
  b.solver->add_fluid_forces(sys.particles(), coupling::dem_access::make_view(buf), false);
  BOOST_TEST(buf[in_band].fx == 0.0);   // at rest in still fluid: no drag, no stress-gradient force
  BOOST_TEST(buf[outside].fx > 0.1);    // the flow drags it downstream
  BOOST_TEST(buf[in_band].fz == buf[outside].fz, tt::tolerance(1e-12));  // Archimedes either way
  BOOST_TEST(buf[in_band].fz > 0.0);
  BOOST_CHECK_THROW(b.solver->set_still_band(0.0, 50.0), InputError);
  BOOST_CHECK_THROW(b.solver->set_still_band(-1.0, 5.0), InputError);
}

BOOST_AUTO_TEST_CASE(inflow_sink_and_bed_feeder_refuse_bad_settings_naming_them) {
  Bed b(0.3);
  coupling::InflowSpec in;
  in.width = 30.0;
  BOOST_CHECK_THROW(coupling::InflowStrip(*b.solver, in), InputError);
  in.width = 10.0;
  in.catch_length = 15.0;
  BOOST_CHECK_THROW(coupling::InflowStrip(*b.solver, in), InputError);
  in.catch_length = 5.0;
  in.v_catch = 0.0;
  BOOST_CHECK_THROW(coupling::InflowStrip(*b.solver, in), InputError);
  in.v_catch = 0.3;
  in.fixed_depth = -1.0;
  BOOST_CHECK_THROW(coupling::InflowStrip(*b.solver, in), InputError);
  in.fixed_depth = 0.5;
  const coupling::InflowStrip strip(*b.solver, in);
  coupling::FeederSpec fs;
  fs.segment = 0.5;  // below a grain
  BOOST_CHECK_THROW(coupling::BedFeeder(b.sys, strip, b.zs, 0.6, fs), InputError);
  fs.segment = 5.0;
  fs.max_rate = 0.0;
  BOOST_CHECK_THROW(coupling::BedFeeder(b.sys, strip, b.zs, 0.6, fs), InputError);
  fs.max_rate = 0.2;
  BOOST_CHECK_THROW(coupling::BedFeeder(b.sys, strip, b.zs, 1.2, fs), InputError);  // phi_b outside (0, 1)
}

// A short coupled run (~15 s): the inflow's purpose. The first design, a strip
// of held grains, killed the transport in the whole box within 50 sqrt(d/g).
BOOST_AUTO_TEST_CASE(flux_grows_from_zero_downstream_of_the_inflow_sink_and_stays_alive) {
  test::WaterRun w(100.0, 1500, 0.5);
  auto& sys = w.sys;
  auto& solver = *w.solver;
  const auto& phi0 = w.phi0;
  coupling::InflowStrip strip(solver, coupling::InflowSpec{});  // strip [0, 20), catch zone [95, 100) + [0, 10)
  coupling::BedFeeder feeder(sys, strip, phi0.z_surface, phi0.phi_b);
  const double span = 100.0 - 20.0 - 5.0;
  // flux over [0, 10) and [span/2, span) downstream of the strip, per third of the measurement
  double near[3] = {0, 0, 0}, far[3] = {0, 0, 0};
  long n[3] = {0, 0, 0};
  const double spin = 20.0, meas = 60.0;
  bool measuring = false;
  double t0 = 0;
  auto observe = [&](const coupling::CoupledSolver& cs) {
    strip.apply(sys);
    feeder.apply(sys);
    if (!measuring) return;
    const auto third = std::min(2, static_cast<int>(3.0 * (cs.system().time() - t0) / meas));
    const auto& p = cs.system().particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto g = coupling::dem_access::grain(p, i);
      if (!g.mobile) continue;
      const double x = strip.downstream(g.x), v = M_PI / 6.0 * 8.0 * g.r * g.r * g.r * g.vx / phi0.phi_b;
      if (x < 10.0) near[third] += v / 10.0;
      else if (x >= 0.5 * span && x < span) far[third] += v / (0.5 * span);
    }
    ++n[third];
  };
  solver.run(spin, 1, observe);
  measuring = true;
  t0 = sys.time();
  solver.run(meas, 1, observe);
  double q_near = 0, q_far = 0;
  for (int k = 0; k < 3; ++k) {
    BOOST_REQUIRE(n[k] > 0);
    near[k] /= static_cast<double>(n[k]);
    far[k] /= static_cast<double>(n[k]);
    q_near += near[k] / 3.0;
    q_far += far[k] / 3.0;
  }
  BOOST_TEST_MESSAGE("inflow sink: q 0-10 d " << q_near << ", far " << far[0] << " / " << far[1] << " / " << far[2]
                                               << " (thirds), caught " << strip.stats().caught << ", base lift max "
                                               << feeder.max_lift() << " mean " << feeder.mean_lift());
  BOOST_TEST(q_far > 0.3);                 // transport lives (periodic box at Theta = 0.5: ~2)
  BOOST_TEST(far[2] > 0.5 * far[0]);       // and does not die out
  BOOST_TEST(q_near < 0.5 * q_far);        // the flux starts from far below saturation
  BOOST_TEST(strip.stats().caught > 10);   // the sink took the arriving flux
  BOOST_TEST(feeder.mean_lift() < 3.0);    // the bed was fed, within reason
}

BOOST_AUTO_TEST_SUITE_END()
