#pragma once
// sedrans::fluid, the 1D RANS column of Duran, Andreotti & Claudin (2012):
//   column.hpp           shared integrator (grid, closure, GSL stepper, checks)
//   volume_fraction.hpp  phi(z) of a bed: analytic (erfc/tanh) or tabulated
//   smooth_wall.hpp      law of the wall, B and z0+, R_c fit to van Driest
//   static_bed.hpp       flow into a static bed (shooting on u_s), z0/d sweep,
//                        prescribed-stress mode for the coupling
//   work_precision.hpp   stepper x tolerance error / time / evaluations
#include "fluid/column.hpp"
#include "fluid/smooth_wall.hpp"
#include "fluid/static_bed.hpp"
#include "fluid/volume_fraction.hpp"
#include "fluid/work_precision.hpp"
