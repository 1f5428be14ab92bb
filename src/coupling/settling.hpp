#pragma once
// A single grain settling in still fluid (no contacts, no feedback): gravity
// -d^3 e_z, Archimedes +d^3/s e_z (eq:arch with dtau_f/dz = 0), drag eq:drag
// with CdofR, integrated by the DEM engine through System::step(ext). The
// terminal velocity must match models::settling_velocity (the closed-form
// root of the same balance).
#include <vector>

#include "coupling/flow.hpp"

namespace sedrans::coupling {

struct SettlingCase {
  FlowParams flow{};          // s, Re, drag law (theta unused: still fluid)
  double diameter = 1.0;      // [d]
  double duration = 0.0;      // [sqrt(d/g)]; <= 0: 12 velocity-relaxation times
  double dt = 0.0;            // <= 0: the DEM default (t_c/50 of the paper contact law)
  long record_every = 200;    // steps between trajectory rows
};

struct SettlingResult {
  double w_terminal = 0;      // measured |v_z| at the end [sqrt(g d)]
  double w_model = 0;         // models::settling_velocity [sqrt(g d)]
  double rel_error = 0;       // w_terminal/w_model - 1
  double relaxation_time = 0; // w_model/((1 - 1/s) g), the time scale of the approach
  double duration = 0;
  long steps = 0;
  std::vector<double> t, w;   // trajectory: time, settling speed
};

SettlingResult run_settling(const SettlingCase& c);

}  // namespace sedrans::coupling
