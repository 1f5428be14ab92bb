// The coupling schedule: the implicit (linearised-drag) column solve is a
// Newton-like fixed point that converges in a few passes; the explicit
// prescribed-stress fixed point (tau_f = u_*^2 - tau_p measured) has a loop
// gain ~ (depth/lambda_b)^2 inside the bed and diverges, even under strong
// relaxation. This is what breaks when the feedback is made explicit.
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "helpers.hpp"

namespace tt = boost::test_tools;
using namespace sedrans;

namespace {
struct Bed {
  dem::System sys{test::quasi2d(20.0), dem::ContactModel::paper()};
  double zs;
  coupling::FlowParams flow;
  std::unique_ptr<coupling::CoupledSolver> solver;
  Bed(double s, double relaxation) {
    zs = test::hex_bed(sys, 12, 20);
    flow.s = s;
    flow.theta = s > 100 ? 0.01 : 0.3;
    coupling::LayerSpec l;
    l.height = 20.0;
    coupling::Schedule sc;
    sc.relaxation = relaxation;
    solver = std::make_unique<coupling::CoupledSolver>(sys, flow, coupling::ColumnSpec{}, l, sc, zs);
  }
  double u_surface() const { return solver->fluid_u(zs) / flow.u_star(); }
};
}  // namespace

BOOST_AUTO_TEST_SUITE(schedule)

BOOST_AUTO_TEST_CASE(implicit_static_passes_converge_for_water_and_air) {
  for (double s : {2.0, 2000.0}) {
    Bed b(s, 1.0);
    double prev = 0, change = 1;
    for (int it = 0; it < 8; ++it) {
      b.solver->static_pass(coupling::FeedbackMode::implicit_drag);
      const double u = b.u_surface();
      change = std::fabs(u / prev - 1.0);
      prev = u;
    }
    BOOST_TEST_MESSAGE("s = " << s << ": relative change of u(surface) after 8 passes " << change);
    BOOST_TEST(change < 1e-8);
  }
}

BOOST_AUTO_TEST_CASE(explicit_prescribed_stress_diverges_from_the_converged_state) {
  for (double relax : {1.0, 0.05}) {
    Bed b(2.0, relax);
    b.solver->initialise();
    const double u0 = b.u_surface();
    double worst = 0;
    bool threw = false;
    try {
      for (int it = 0; it < 8; ++it) {
        b.solver->static_pass(coupling::FeedbackMode::prescribed_stress);
        worst = std::max(worst, std::fabs(b.u_surface() / u0 - 1.0));
      }
    } catch (const NumericalError&) {
      threw = true;
    }
    BOOST_TEST_MESSAGE("relaxation " << relax << ": max |u/u_converged - 1| = " << worst << (threw ? " (solver failed)" : ""));
    BOOST_TEST((threw || worst > 10.0));
  }
}

BOOST_AUTO_TEST_CASE(bad_schedule_names_the_key) {
  coupling::Schedule s;
  s.relaxation = 0.0;
  try {
    s.validate();
    BOOST_FAIL("relaxation = 0 accepted");
  } catch (const InputError& e) {
    BOOST_TEST(std::string(e.what()).find("relaxation") != std::string::npos);
  }
}

BOOST_AUTO_TEST_SUITE_END()
