// Drag law CdofR / eq:drag (models/drag.hpp): limits and the regularised form.
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "models/drag.hpp"

namespace tt = boost::test_tools;
using namespace sedrans::models;

BOOST_AUTO_TEST_SUITE(drag)

BOOST_AUTO_TEST_CASE(drag_coefficient_tends_to_cd_inf_in_turbulent_limit) {
  const DragLaw law;
  // correction 2 sqrt(r_c/(cd_inf R_u)) ~ 1.4e-5 at R_u = 1e12
  BOOST_TEST(drag_coefficient(law, 1e12) == law.cd_inf, tt::tolerance(1e-4));
  BOOST_TEST(drag_coefficient(law, 1e12) > law.cd_inf);
}

BOOST_AUTO_TEST_CASE(drag_coefficient_tends_to_stokes_24_over_r_in_viscous_limit) {
  // C_d -> R_u^c / R_u = 24/R_u: Stokes drag 3 pi mu d w for R_u^c = 24.
  const DragLaw law;
  const double r = 1e-8;
  BOOST_TEST(drag_coefficient(law, r) * r == 24.0, tt::tolerance(1e-3));
}

BOOST_AUTO_TEST_CASE(regularised_cd_w_abs_w_equals_cd_times_w_abs_w) {
  const DragLaw law;
  const double nu_over_d = 0.1;
  for (double w : {-3.0, -0.2, 1e-3, 0.7, 5.0}) {
    const double r = std::fabs(w) / nu_over_d;
    BOOST_TEST(cd_w_abs_w(law, w, nu_over_d) == drag_coefficient(law, r) * std::fabs(w) * w,
               tt::tolerance(1e-13));
  }
  BOOST_TEST(cd_w_abs_w(law, 0.0, nu_over_d) == 0.0);
}

BOOST_AUTO_TEST_SUITE_END()
