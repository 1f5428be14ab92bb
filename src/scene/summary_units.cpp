#include "scene/summary_units.hpp"

#include <map>

namespace sedrans::scene {

namespace {

// Key -> unit of the value. Units of the paper's Table I: length d, time
// sqrt(d/g), velocity sqrt(g*d), fluid stress rho_f*u_*^2; wall-clock
// seconds are "s".
const std::map<std::string, std::string>& table() {
  static const std::map<std::string, std::string> t = {
      // every run
      {"run_time_s", "s"},
      // smooth_wall (wall units nu/u_*, u_*)
      {"log_intercept_B", "-"},
      {"z0_plus", "-"},
      {"B_change_last_decade", "-"},
      {"n_rhs", "-"},
      {"solve_wall_s", "s"},
      // static_bed
      {"Re_star", "-"},
      {"phi_b", "-"},
      {"lambda_b_over_d", "-"},
      {"z0_over_d", "-"},
      {"z0_over_d_at_top_over_10", "-"},
      {"tau_top", "rho_f*u_*^2"},
      {"u_start", "u_*"},
      {"z_start_used", "d"},
      {"shoot_iterations", "-"},
      // transport: control parameters and run set-up
      {"s", "-"},
      {"theta", "-"},
      {"theta_step", "-"},
      {"step_start", "sqrt(d/g)"},
      {"step_interval", "sqrt(d/g)"},
      {"Re", "-"},
      {"u_star", "sqrt(g*d)"},
      {"nu", "d*sqrt(g*d)"},
      {"grains", "-"},
      {"grains_kicked", "-"},
      {"length", "d"},
      {"duration", "sqrt(d/g)"},
      {"dt", "sqrt(d/g)"},
      {"bed_relax_time", "sqrt(d/g)"},
      {"bed_wall_s", "s"},
      {"phi_b_initial", "-"},
      {"z_surface_initial", "d"},
      {"checkpoint_wall_s", "s"},
      {"stopped_at_t", "sqrt(d/g)"},
      {"vtk_snapshots", "-"},
      // transport: results (diagnostics/transport.cpp)
      {"t_steady", "sqrt(d/g)"},
      {"q_sat", "d*sqrt(g*d)"},
      {"q_sat_over_theta_buoyant", "-"},
      {"q_sat_profile", "d*sqrt(g*d)"},
      {"n", "1/d^2"},
      {"u_bar", "sqrt(g*d)"},
      {"w2", "g*d"},
      {"u_1d", "u_*"},
      {"u_1d_sd", "u_*"},
      // error bars of the time-series scalars (models::autocorrelation_mean)
      {"q_sat_err_batch_means", "d*sqrt(g*d)"},
      {"q_sat_tau_int", "sqrt(d/g)"},
      {"n_tau_int", "sqrt(d/g)"},
      {"u_bar_tau_int", "sqrt(d/g)"},
      {"w2_tau_int", "sqrt(d/g)"},
      {"u_1d_tau_int", "sqrt(d/g)"},
      {"q_sat_n_eff", "-"},
      {"q_sat_err_dof", "-"},
      {"n_n_eff", "-"},
      {"u_bar_n_eff", "-"},
      {"w2_n_eff", "-"},
      {"u_1d_n_eff", "-"},
      {"lambda", "d"},
      {"z_bar", "d"},
      {"z0", "d"},
      {"z_surface", "d"},
      {"z0_fit_z_min", "d"},
      {"z0_fit_z_max", "d"},
      {"momentum_residual_max", "rho_f*u_*^2"},
      {"momentum_residual_rms", "rho_f*u_*^2"},
      {"momentum_check_z_max", "d"},
      {"exchange_ensemble", "-"},
      {"T_ex", "sqrt(d/g)"},
      {"n_t0", "1/d^2"},
      {"n_t_inf", "1/d^2"},
      {"fluid_solves", "-"},
      {"shoot_solves", "-"},
      {"fluid_wall_s", "s"},
      {"dem_wall_s", "s"},
      {"fluid_share", "-"},
      {"wall_s_per_time_unit", "s/sqrt(d/g)"},
      {"grain_samples_above_layers", "-"},
      // transport with a target error (transport.target_rel_error)
      {"min_duration", "sqrt(d/g)"},
      {"max_duration", "sqrt(d/g)"},
      {"target_rel_error", "-"},
      {"target_rel_error_reached", "-"},
      {"target_checks", "-"},
      {"target_window_not_found", "0/1"},
      // transport with [inflow] (scene/inflow_run.cpp)
      {"spin_up", "sqrt(d/g)"},
      {"inflow_fixed", "-"},
      {"grains_below_base", "-"},
      {"inflow_caught", "-"},
      {"inflow_caught_volume", "d^3"},
      {"feeder_max_lift", "d"},
      {"feeder_mean_lift", "d"},
      {"fluid_segments", "-"},
      {"inflow_bins", "-"},
      {"inflow_x_max", "d"},
      {"q_far", "d*sqrt(g*d)"},
      {"q_far_first", "d*sqrt(g*d)"},
      {"q_far_last", "d*sqrt(g*d)"},
      {"x10", "d"},
      {"x50", "d"},
      {"lsat_fit_ok", "0/1"},
      {"lsat_fit_x0", "d"},
      {"l_sat", "d"},
      {"lsat_q_sat", "d*sqrt(g*d)"},
      {"lsat_q0", "d*sqrt(g*d)"},
      {"lsat_chi2_dof", "-"},
      {"lsat_loo_rejected", "-"},
      {"l_sat_err_source", "-"},
      {"inflow_batch_length", "sqrt(d/g)"},
      {"q_far_tau_int", "sqrt(d/g)"},
      {"inflow_batches_correlated", "0/1"},
      {"grains_mobile_end", "-"},
      {"scour", "d"},
      {"far_change", "d"},
      // settling
      {"w_terminal", "sqrt(g*d)"},
      {"w_model", "sqrt(g*d)"},
      {"rel_error", "-"},
      {"tolerance", "-"},
      {"relaxation_time", "sqrt(d/g)"},
      {"steps", "-"},
  };
  return t;
}

}  // namespace

const char* summary_unit(const std::string& key) {
  const auto& t = table();
  auto it = t.find(key);
  if (it == t.end() && key.size() > 4 && key.compare(key.size() - 4, 4, "_err") == 0) it = t.find(key.substr(0, key.size() - 4));
  return it == t.end() ? nullptr : it->second.c_str();
}

void attach_summary_units(core::Summary& sum) {
  for (const auto& k : sum.keys())
    if (const char* u = summary_unit(k)) sum.set_unit(k, u);
}

}  // namespace sedrans::scene
