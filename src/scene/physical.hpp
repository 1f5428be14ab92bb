#pragma once
// A scene written in SI: the [physical] section (grain diameter and density,
// fluid density and kinematic viscosity, g, and for a transport scene the
// shear velocity or the bed shear stress). It is converted once, when the
// scene is loaded (schema.cpp calls apply_physical), into the dimensionless
// keys it replaces ([transport] s, theta, Re; [settling] s, Re) with
// models/conversions.hpp; the rest of sedrans sees only those. The resolved
// scene shows the derived values and the units of the run as comments, and
// summary.json gains the results in SI (add_si_results).
#include <string>
#include <vector>

#include "core/output.hpp"
#include "models/conversions.hpp"
#include "scene/schema.hpp"

namespace sedrans::scene {

// The scene's [physical] inputs (the scene must have the section).
models::PhysicalInputs physical_inputs(const Scene& scene);

// Replace the dimensionless keys by the values derived from [physical]
// (marked Value::derived) and add the conversion as notes of the section.
// Returns the problems: a dimensionless key given beside [physical], the
// flow missing or given twice, a grain not denser than the fluid, a derived
// value outside the range of the key it replaces. No-op without [physical].
std::vector<Problem> apply_physical(Scene& scene);

// Append to a run's summary the SI inputs, the units of the run (length,
// time, velocity, stress, flux) and its results in SI beside the
// dimensionless ones: q_sat in m^2/s and kg/(m s), velocities in m/s,
// lengths in m, times in s. The key names end with their unit
// (q_sat_m2_per_s, q_sat_err_kg_per_m_s, lambda_m, t_steady_s, ...).
// No-op for a scene without [physical].
void add_si_results(const Scene& scene, core::Summary& summary);

}  // namespace sedrans::scene
