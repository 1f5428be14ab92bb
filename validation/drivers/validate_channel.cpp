// Open-channel bed load on a slope (issue 35; not a claim of the paper):
//  1. the clear-water channel of models/channel.hpp (free-surface damping of
//     the mixing length, Nezu & Nakagawa 1993): the smooth-bed quadrature
//     against the log law near the bed and its depth-averaged velocity
//     against the closed form (1/kappa)(ln h+ - 1) + B;
//  2. the quasi-2D flume of Frey (2014), cases EXP6, EXP14, EXP20 (Maurin et
//     al. 2015): sedrans' phi(z), u_p(z) and flux against the measured
//     profiles (data/external/frey2014/, Yade's copy), lateral wall friction
//     on, without fluid velocity fluctuations (Maurin et al. needed a
//     discrete random walk of the fluid velocity to match these profiles:
//     the cases with the fluctuation model are to be added where it exists);
//  3. the peer scene of Yade's two-way coupled HydroForceEngine example (6 mm
//     glass beads, 10 d x 10 d periodic, slope 0.05, 17.5 d of water):
//     sedrans' profiles with each model difference switched (hindrance,
//     fluctuations, the peer's fluid period), and Yade's beside them from
//     data/external/yade_hydroforceengine/ (profiles.tsv, summary.txt;
//     peer_profiles.hpp): q*, RMS differences of phi(z), u_p(z), u_f(z).
// Model differences to the peer (named for item 2 of the issue): drag law
// (CdofR, C_d^inf = 0.5, R_u^c = 24, against Dallavalle's 0.44 + 24/Re_p
// with the Richardson-Zaki hindrance (1 - phi)^(-3.1); sedrans' hindrance:
// coupling.hindrance_exponent, switched here); mixing length (eq:l
// integrated from inside the bed, damped by sqrt(1 - z/h), against Li &
// Sawamoto's kappa int (phi_max - phi)/phi_max dz, undamped, ilm = 2); the
// contact law (linear spring-dashpot at 20 steps per contact against
// ViscElMat with the same restitution); the fluid's stress-gradient force on
// the grains (eq:arch with dtau/dz, against Yade's full-vector buoyancy);
// the quasi-2D box of sedrans is 1 d thick with no grain-wall contacts
// (Frey's walls are 6.5 mm apart and touch the beads; Yade resolves them as
// planes of the beads' material; sedrans' channel.grain_wall_mu models their
// friction from Janssen's lateral load, switched here in the full tier).
//
// Units: the runs are SI scenes ([physical]); the comparison is in SI with
// z measured from the bed surface (phi = phi_b/2). phi of the quasi-2D box
// (1 d thick) is compared as grains per flume width: phi_sedrans d/W.
//
// Tiers: quick: 40 sqrt(d/g) of each Frey case (~1 s of flume time), 150 of
// EXP14 with the fluid's fluctuations, and 10 of the peer scene; full: 2000
// (each case without and with fluctuations) and 1000. The quick window holds the
// relaxation of the prepared bed: a flux row whose window drifts by more
// than its tolerance is informative there (undetermined); the full tier
// decides.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "core/compare.hpp"
#include "driver.hpp"
#include "models/channel.hpp"
#include "peer_profiles.hpp"

using namespace sedrans;
namespace fs = std::filesystem;

namespace {

struct Profile {
  std::vector<double> z, phi, u;  // z above the bed surface [m], phi per flume width, u_p [m/s]
};

double interp(const std::vector<double>& x, const std::vector<double>& y, double q) {
  if (x.empty() || q < x.front() || q > x.back()) return std::nan("");
  const auto it = std::upper_bound(x.begin(), x.end(), q);
  if (it == x.end()) return y.back();
  const std::size_t k = static_cast<std::size_t>(it - x.begin());
  if (k == 0) return y.front();
  const double w = (q - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + w * (y[k] - y[k - 1]);
}

// The bed surface of a measured profile: the highest crossing of phi_b/2,
// phi_b the mean over the lowest 2 d (as the scenes' water_depth).
double bed_surface(const std::vector<double>& z_d, const std::vector<double>& phi, double& phi_b) {
  double s = 0;
  int n = 0;
  for (std::size_t i = 0; i < z_d.size(); ++i)
    if (z_d[i] < z_d.front() + 2.0) { s += phi[i]; ++n; }
  phi_b = s / n;
  std::size_t i = 0;
  for (std::size_t k = 0; k < phi.size(); ++k)
    if (phi[k] >= 0.5 * phi_b) i = k;
  if (i + 1 >= phi.size()) return z_d.back();
  return z_d[i] + (0.5 * phi_b - phi[i]) * (z_d[i + 1] - z_d[i]) / (phi[i + 1] - phi[i]);
}

}  // namespace

int main(int argc, char** argv) {
  validation::Driver drv("channel", argc, argv, true);
  const double nan = std::nan("");
  const bool full = drv.full();
  const std::string src = SEDRANS_SOURCE_DIR;
  const std::string data = SEDRANS_DATA_DIR;
  const bool reuse = validation::transport::reuse_runs(argc, argv);

  // ---- 1. clear-water channel (models/channel.hpp) ---------------------------
  {
    const auto t0 = std::chrono::steady_clock::now();
    const double kappa = 0.4, r_vd = 26.0, hp = 1e4;
    const double B = models::smooth_wall_intercept(kappa, r_vd);
    models::SmoothChannel c;
    c.h_plus = hp;
    const double U = models::smooth_channel_depth_average(c);
    const double closed = (std::log(hp) - 1.0) / kappa + B;
    // The correction is first order in 1/h+ (the viscous layers at the bed and
    // under the surface; tests/models channel suite): 1e-3 of U+ at h+ = 1e4.
    drv.add({"clear-water smooth channel: depth-averaged velocity against the log-law mean (1/kappa)(ln h+ - 1) + B",
             "U+", U, 0, closed, "models/channel.hpp closed form, B of the same closure", nan, 1e-3,
             validation::Driver::seconds_since(t0),
             "h+ = 1e4, van Driest R_vD = 26 with sqrt(1 - z/h) damping; B = " + validation::fmt(B, 6) + "; " +
                 validation::exact_note("the closure's ODE solved to its numerical tolerance, no sampling")});
    // the profile of a deeper channel, h+ = 1e5, whose inner region
    // (z/h <= 0.1) reaches z+ = 1e4
    models::SmoothChannel deep = c;
    deep.h_plus = 1e5;
    std::vector<double> zp;
    for (double z = 1.0; z < deep.h_plus; z *= 1.05) zp.push_back(z);
    zp.push_back(deep.h_plus);
    const auto u = models::smooth_channel_velocity(deep, zp);
    core::Table t;
    t.title = "clear-water smooth channel (models/channel.hpp), h+ = 1e5";
    t.columns = {"z_plus[-]", "u_plus[-]", "log_law[-]"};
    double worst = 0;
    for (std::size_t i = 0; i < zp.size(); ++i) {
      const double ll = std::log(zp[i]) / kappa + B;
      t.rows.push_back({zp[i], u[i], ll});
      if (zp[i] >= 1e3 && zp[i] <= 0.1 * deep.h_plus) worst = std::max(worst, std::fabs(u[i] - ll) * kappa * kappa * zp[i]);
    }
    drv.write_table("clear_water.dat", t);
    // |u+ - log law| against its viscous bound 1/(kappa^2 z+) in the inner region
    drv.add({"clear-water smooth channel: log law in the inner region (1e3 <= z+ <= 0.1 h+)",
             "max |u+ - ln(z+)/kappa - B| kappa^2 z+", worst, 0, 0, "viscous part of eq:tauf_u, O(1/(kappa^2 z+))", nan,
             1.0, validation::Driver::seconds_since(t0), "error metric: <= 1 means within the bound; " +
                 validation::exact_note("the closure's ODE profile, no sampling"), true});
    drv.add_figure("channel_clear_water",
                   "Clear-water smooth channel, h+ = 1e5: u+(z+) with the free-surface damping of the mixing length "
                   "(models/channel.hpp) and the wall log law ln(z+)/kappa + B",
                   "set logscale x\nset xlabel 'z^+'\nset ylabel 'u^+'\nset key top left\n"
                   "plot 'clear_water.dat' u 1:2 w l lw 2 t 'channel', 'clear_water.dat' u 1:3 w l dt 2 t 'log law'");
  }

  // ---- 2. Frey (2014) flume cases --------------------------------------------
  const double d = 6e-3, W = 6.5e-3 / d;  // grain diameter [m], flume width [d]
  // Each case without and with the fluid's turbulent fluctuations
  // ([fluctuations] model = "langevin"; Maurin et al. 2015 needed a random
  // walk of the fluid velocity to reproduce these experiments). Quick: the
  // three cases without (40 sqrt(d/g)) and EXP14 with (150); full: all six.
  // EXP14 also with the Richardson-Zaki hindrance of the drag
  // (coupling.hindrance_exponent = 3.1, the peer's expoRZ), and in the full
  // tier with the walls' friction on the grains (channel.grain_wall_mu =
  // 0.4, the beads' friction Yade gives its walls), informative.
  struct FreyRun {
    int n;
    bool fluct;
    double duration;
    bool hind = false;
    bool walls = false;
  };
  std::vector<FreyRun> frey_runs;
  for (int n : {6, 14, 20}) frey_runs.push_back({n, false, full ? 2000.0 : 40.0});
  for (int n : {6, 14, 20})
    if (full || n == 14) frey_runs.push_back({n, true, full ? 2000.0 : 150.0});
  frey_runs.push_back({14, false, full ? 2000.0 : 40.0, true});
  if (full) {
    frey_runs.push_back({14, true, 2000.0, true});
    frey_runs.push_back({14, false, 2000.0, false, true});
    frey_runs.push_back({14, true, 2000.0, true, true});
  }
  std::vector<std::string> plots_phi, plots_u;
  for (const FreyRun& fr : frey_runs) {
    const int n = fr.n;
    const double duration = fr.duration;
    std::vector<std::string> ov = {"transport.duration=" + core::format_double(duration)};
    if (fr.fluct) ov.push_back("fluctuations.model=\"langevin\"");
    if (fr.hind) ov.push_back("coupling.hindrance_exponent=3.1");
    if (fr.walls) ov.push_back("channel.grain_wall_mu=0.4");
    for (const auto& o : drv.scene_overrides()) ov.push_back(o);
    const std::string exp_name = "exp" + std::to_string(n);
    const std::string name = exp_name + (fr.fluct ? "_fluct" : "") + (fr.hind ? "_hind" : "") + (fr.walls ? "_walls" : "");
    const std::string model = std::string(fr.fluct ? "with fluctuations" : "no fluctuations") +
                              (fr.hind ? ", hindrance n = 3.1" : "") + (fr.walls ? ", grain-wall friction 0.4" : "");
    const std::string scene = src + "/validation/scenes/channel_frey2014_" + exp_name + ".toml";
    const auto r = validation::cli::run(scene, drv.dir() / ("run_" + name), ov, reuse, &drv);
    if (drv.listing()) continue;
    // measured profile
    std::vector<double> zd, ph, up;
    for (const auto& row : core::read_table(data + "/external/frey2014/" + exp_name + "_profiles.dat")) {
      zd.push_back(row[1]); ph.push_back(row[2]); up.push_back(row[3]);
    }
    double phi_b_exp = 0;
    const double zs_exp = bed_surface(zd, ph, phi_b_exp);
    double q_exp = 0;
    for (std::size_t i = 1; i < zd.size(); ++i)
      q_exp += 0.5 * (ph[i] * up[i] + ph[i - 1] * up[i - 1]) * (zd[i] - zd[i - 1]) * d;
    core::Table te;
    te.title = "Frey (2014) " + exp_name + " measured (data/external/frey2014), z from the bed surface";
    te.columns = {"z[d]", "phi[-]", "u_p[m/s]"};
    for (std::size_t i = 0; i < zd.size(); ++i) te.rows.push_back({zd[i] - zs_exp, ph[i], up[i]});
    drv.write_table(exp_name + "_measured.dat", te);
    if (r.exit_status != 0 || !r.has_summary) {
      drv.add({"Frey 2014 " + exp_name + " (" + model + "): sedrans run", "exit status", static_cast<double>(r.exit_status), 0, 0, "", nan, 0,
               r.wall_s, r.message()});
      continue;
    }
    const double uv = r.get("unit_velocity_m_per_s"), uq = r.get("unit_flux_m2_per_s");
    const auto prof = core::read_table((r.dir / "transport_profile.dat").string());
    core::Table ts;
    ts.title = "sedrans " + exp_name + " (quasi-2D, walls on, " + model + "), z from the bed surface";
    ts.columns = {"z[d]", "phi_per_flume_width[-]", "u_p[m/s]"};
    std::vector<double> sz, sphi, su;
    for (const auto& row : prof) {
      sz.push_back(row[0]);
      sphi.push_back(row[1] / W);
      su.push_back(row[4] * uv);
      ts.rows.push_back({row[0], row[1] / W, row[4] * uv});
    }
    drv.write_table(name + "_sedrans.dat", ts);
    // flux per unit flume width: the 1 d box's flux spread over W
    const double q_sim = r.get("q_sat") * uq / W, q_sim_err = r.get("q_sat_err") * uq / W;
    // A factor-1.5 claim a priori: without the fluid fluctuations Maurin et
    // al. 2015 found the DEM-RANS flux of these cases clearly off, so only
    // the order of the flux is claimed here.
    // Drift of the flux inside its averaging window [t_steady, T]: the mean
    // over the first fifth against the mean over the last fifth (the run's
    // timeseries.dat). The prepared bed relaxes over tens of sqrt(d/g) (all
    // three cases: q falls by orders of magnitude before t = 40 and the bed
    // stops by t ~ 150, two bed seeds; validation/README.md), longer
    // than the detector's tests can tell from the noise of a 40 sqrt(d/g)
    // window. Where the window's own flux moves by more than the claim's
    // tolerance, the window decides nothing: the quick row is then
    // informative (undetermined) and the full tier holds the claim.
    double q_first = 0, q_last = 0;
    {
      std::vector<double> tt, qq;
      for (const auto& row : core::read_table((r.dir / "timeseries.dat").string()))
        if (row.size() >= 2 && row[0] >= r.get("t_steady")) { tt.push_back(row[0]); qq.push_back(row[1]); }
      const std::size_t m = tt.size() / 5;
      for (std::size_t i = 0; i < m; ++i) { q_first += qq[i] / m; q_last += qq[tt.size() - m + i] / m; }
    }
    const double tol = 0.5;
    const double drift = std::fabs(q_last - q_first) / std::max(std::fabs(r.get("q_sat")), 1e-300);
    const bool undetermined = !full && !(drift <= tol);
    // the hindered runs are a model variant beside the claim: informative
    const bool variant = fr.hind || fr.walls;
    std::string note = "Theta = " + validation::fmt(r.get("theta"), 4) + ", " + validation::fmt(duration, 4) + " sqrt(d/g) = " +
                       validation::fmt(duration * r.get("unit_time_s"), 4) + " s of flume time; ratio " + validation::fmt(q_sim / q_exp, 4) +
                       "; flux over the window's first and last fifths " + validation::fmt(q_first * uq / W, 3) + ", " +
                       validation::fmt(q_last * uq / W, 3) + " m^2/s (drift " + validation::fmt(drift, 3) + " of q)";
    if (variant) note = "informative (a model variant: hindrance or grain-wall friction as the peer's); " + note;
    if (undetermined)
      note = "undetermined in the quick tier: the window's flux drifts by more than the tolerance (the prepared bed "
             "still relaxing), the full tier decides; " + note;
    drv.add({"Frey 2014 " + exp_name + ": sediment flux per unit width (" + model + ")", "q [m^2/s]", q_sim, q_sim_err,
             q_exp, "Frey 2014 profiles, int phi u_p dz (data/external/frey2014)", nan,
             undetermined || variant ? nan : tol,
             r.cpu_s, note, false});
    // profiles on the measured heights inside both ranges
    double s_phi = 0, s_u = 0, s_u2 = 0;
    int cnt = 0;
    for (std::size_t i = 0; i < zd.size(); ++i) {
      const double z = zd[i] - zs_exp;
      if (z < -1.0 || z > 1.5) continue;
      const double p = interp(sz, sphi, z), u = interp(sz, su, z);
      if (!std::isfinite(p) || !std::isfinite(u)) continue;
      s_phi += (p - ph[i]) * (p - ph[i]);
      s_u += (u - up[i]) * (u - up[i]);
      s_u2 += up[i] * up[i];
      ++cnt;
    }
    if (cnt > 0) {
      drv.add({"Frey 2014 " + exp_name + " (" + model + "): phi(z) RMS difference, -1 d < z < 1.5 d", "RMS(phi_sim - phi_exp)",
               std::sqrt(s_phi / cnt), 0, 0, "Frey 2014 profile", nan, nan, r.cpu_s,
               "informative; phi_sim per flume width (d/W); " + std::to_string(cnt) + " heights", true});
      drv.add({"Frey 2014 " + exp_name + " (" + model + "): u_p(z) RMS difference relative to RMS u_p, -1 d < z < 1.5 d",
               "RMS(u_sim - u_exp)/RMS(u_exp)", std::sqrt(s_u / s_u2), 0, 0, "Frey 2014 profile", nan, nan, r.cpu_s,
               "informative", true});
    }
    const bool first_of_case = !fr.fluct && !fr.hind && !fr.walls;
    const std::string measured_phi = !first_of_case ? "" : "'" + exp_name + "_measured.dat' u 2:1 w p pt 7 ps 0.6 t '" + exp_name + " Frey 2014', ";
    const std::string measured_u = !first_of_case ? "" : "'" + exp_name + "_measured.dat' u 3:1 w p pt 7 ps 0.6 t '" + exp_name + " Frey 2014', ";
    const std::string style = fr.hind || fr.walls ? "w l lw 1 dt 3" : fr.fluct ? "w l lw 2 dt 2" : "w l lw 2";
    plots_phi.push_back(measured_phi + "'" + name + "_sedrans.dat' u 2:1 " + style + " t '" + exp_name + " sedrans, " + model + "'");
    plots_u.push_back(measured_u + "'" + name + "_sedrans.dat' u 3:1 " + style + " t '" + exp_name + " sedrans, " + model + "'");
  }
  auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", \\\n  ") + x;
    return s;
  };
  if (!plots_phi.empty()) {
    drv.add_figure("channel_frey_phi",
                   "Frey (2014) flume, 6 mm beads, slope 0.1: solid volume fraction per flume width against the height "
                   "above the bed surface, measured (points) and sedrans (lines, quasi-2D, lateral wall friction; "
                   "dashed: with the fluid's turbulent fluctuations)",
                   "set xlabel '{/Symbol f}'\nset ylabel 'z [d] (bed surface: {/Symbol f} = {/Symbol f}_b/2)'\n"
                   "set yrange [-3:3]\nset key top right\nplot " + join(plots_phi));
    drv.add_figure("channel_frey_up",
                   "Frey (2014) flume: streamwise grain velocity against the height above the bed surface, measured "
                   "(points) and sedrans (lines)",
                   "set xlabel 'u_p [m/s]'\nset ylabel 'z [d]'\nset yrange [-3:3]\nset key top left\nplot " +
                       join(plots_u));
  }

  // ---- 3. the peer scene (Yade's HydroForceEngine two-way example) ----------
  // sedrans with each model difference to the peer switched (hindrance of
  // the drag, the fluid's fluctuations, the column solved at the peer's
  // period fluidResolPeriod = 0.01 s = 0.40 sqrt(d/g) instead of the scene's
  // 0.2, the coarser column mesh of coupling.viscous_mesh = false), against
  // Yade's stored profiles (data/external/yade_hydroforceengine,
  // validation/drivers/peer_profiles.hpp): the flux q* = q/sqrt((s-1) g
  // cos(slope) d^3) and the RMS differences of phi(z), u_p(z), u_f(z) on the
  // peer's cells, z from each code's bed surface (phi = phi_b/2, the peer's
  // phi_b the mean over its lowest 2 d). Quick: the scene and the hindered
  // one, 10 sqrt(d/g) (the start-up transient: informative only); full:
  // 1000 each (the peer's own window is 283 sqrt(d/g)).
  {
    const std::string scene = src + "/validation/scenes/channel_peer_yade.toml";
    const fs::path ydir = fs::path(data) / "external/yade_hydroforceengine";
    const bool have_yade = fs::exists(ydir / "profiles.tsv") && fs::exists(ydir / "summary.txt");
    validation::PeerProfiles yade;
    std::vector<double> yz;  // the peer's heights from its bed surface [d]
    if (have_yade && !drv.listing()) {
      yade = validation::read_yade_peer(ydir);
      double pb = 0;
      const double zs = bed_surface(yade.z_d, yade.phi, pb);
      for (double z : yade.z_d) yz.push_back(z - zs);
      auto t = validation::peer_table(yade);
      for (std::size_t i = 0; i < yz.size(); ++i) t.rows[i][0] = yz[i];
      t.comments.push_back("z shifted to the peer's bed surface (phi = phi_b/2, phi_b = " + validation::fmt(pb, 3) +
                           " over its lowest 2 d), as sedrans' profiles");
      drv.write_table("peer_yade.dat", t);
    }
    struct PeerRun {
      std::string name, what;
      std::vector<std::string> sets;
    };
    std::vector<PeerRun> runs = {{"peer", "the scene (CdofR drag, no hindrance)", {}},
                                 {"peer_hind", "hindrance n = 3.1", {"coupling.hindrance_exponent=3.1"}}};
    if (full) {
      runs.push_back({"peer_fluct", "with fluctuations", {"fluctuations.model=\"langevin\""}});
      runs.push_back({"peer_hind_fluct", "hindrance n = 3.1 and fluctuations",
                      {"coupling.hindrance_exponent=3.1", "fluctuations.model=\"langevin\""}});
      runs.push_back({"peer_period", "column solved every 0.40 sqrt(d/g) (the peer's fluidResolPeriod)",
                      {"coupling.fluid_interval=0.4045"}});
      runs.push_back({"peer_coarse", "column mesh without the viscous length (viscous_mesh = false, dz_fraction 0.02)",
                      {"coupling.viscous_mesh=false", "coupling.dz_fraction=0.02"}});
    }
    std::string plot, plot_phi;
    for (const PeerRun& pr : runs) {
      std::vector<std::string> pov = {"transport.duration=" + core::format_double(full ? 1000.0 : 10.0)};
      for (const auto& o : pr.sets) pov.push_back(o);
      for (const auto& o : drv.scene_overrides()) pov.push_back(o);
      const auto r = validation::cli::run(scene, drv.dir() / ("run_" + pr.name), pov, reuse, &drv);
      if (drv.listing()) continue;
      if (r.exit_status != 0 || !r.has_summary) {
        drv.add({"peer scene (Yade example), " + pr.what + ": sedrans run", "exit status",
                 static_cast<double>(r.exit_status), 0, 0, "", nan, 0, r.wall_s, r.message()});
        continue;
      }
      const double uv = r.get("unit_velocity_m_per_s"), uq = r.get("unit_flux_m2_per_s");
      std::vector<double> pz, pphi, pup, fz, fu;
      core::Table ts;
      ts.title = "sedrans, the peer scene (channel_peer_yade.toml), " + pr.what + ", z from the bed surface";
      ts.columns = {"z[d]", "phi[-]", "u_p[m/s]", "u_p_sqrt_gd[sqrt(g*d)]"};
      for (const auto& row : core::read_table((r.dir / "transport_profile.dat").string())) {
        ts.rows.push_back({row[0], row[1], row[4] * uv, row[4]});
        pz.push_back(row[0]); pphi.push_back(row[1]); pup.push_back(row[4]);
      }
      drv.write_table(pr.name + "_sedrans.dat", ts);
      core::Table tf;
      tf.title = "sedrans fluid, the peer scene, " + pr.what;
      tf.columns = {"z[d]", "u_f[m/s]", "u_f_sqrt_gd[sqrt(g*d)]"};
      for (const auto& row : core::read_table((r.dir / "fluid_profile.dat").string())) {
        tf.rows.push_back({row[0], row[2] * uv, row[2]});
        fz.push_back(row[0]); fu.push_back(row[2]);
      }
      drv.write_table(pr.name + "_sedrans_fluid.dat", tf);
      const double q = r.get("q_sat") * uq;
      // q* of the peer's summary: q/sqrt((s-1) g cos(slope) d^3)
      const double qs_unit = 1.0 / std::sqrt((r.get("s") - 1.0) * std::cos(r.get("channel_slope")));
      const std::string split = "fluid column " + validation::fmt(r.get("fluid_wall_s"), 3) + " s, DEM " +
                                validation::fmt(r.get("dem_wall_s"), 3) + " s wall (" + validation::fmt(r.get("fluid_solves"), 4) +
                                " solves, " + validation::fmt(r.get("shoot_solves"), 5) + " shooting trials)";
      drv.add({"peer scene (Yade's two-way example), " + pr.what + ": sediment flux q*", "q* [-]",
               r.get("q_sat") * qs_unit, r.get("q_sat_err") * qs_unit, have_yade ? yade.q_star : 0.0,
               have_yade ? "Yade HydroForceEngine run (data/external/yade_hydroforceengine), +- " + validation::fmt(yade.q_star_se, 2)
                         : "",
               nan, nan, r.cpu_s,
               "informative; q = " + validation::fmt(q, 3) + " m^2/s; Theta = " + validation::fmt(r.get("theta"), 4) + "; " + split +
                   (have_yade ? "" : "; Yade's profiles not present")});
      const std::string sty = pr.name == "peer" ? "w l lw 2" : "w l lw 1";
      plot += std::string(plot.empty() ? "" : ", ") + "'" + pr.name + "_sedrans.dat' u 4:1 " + sty + " t 'u_p sedrans, " +
              pr.what + "', '" + pr.name + "_sedrans_fluid.dat' u 3:1 " + sty + " dt 2 t 'u_f sedrans, " + pr.what + "'";
      plot_phi += std::string(plot_phi.empty() ? "" : ", ") + "'" + pr.name + "_sedrans.dat' u 2:1 " + sty +
                  " t 'sedrans, " + pr.what + "'";
      if (!have_yade) continue;
      // RMS differences on the peer's cells: phi over -3 d..5 d; u_p where
      // grains are (-1 d..3 d, relative to the peer's RMS u_p there); u_f
      // over -1 d..16 d (relative)
      auto rms = [&](const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& ref,
                     double lo, double hi, bool relative) {
        double s2 = 0, r2 = 0;
        int n = 0;
        for (std::size_t i = 0; i < yz.size(); ++i) {
          if (yz[i] < lo || yz[i] > hi) continue;
          const double v = interp(x, y, yz[i]);
          if (!std::isfinite(v)) continue;
          s2 += (v - ref[i]) * (v - ref[i]);
          r2 += ref[i] * ref[i];
          ++n;
        }
        if (n == 0) return nan;
        return relative ? std::sqrt(s2 / r2) : std::sqrt(s2 / n);
      };
      drv.add({"peer scene, " + pr.what + ": phi(z) RMS difference to Yade, -3 d < z < 5 d", "RMS(phi - phi_yade)",
               rms(pz, pphi, yade.phi, -3.0, 5.0, false), 0, 0, "Yade profile", nan, nan, r.cpu_s, "informative", true});
      drv.add({"peer scene, " + pr.what + ": u_p(z) RMS difference to Yade relative to Yade's RMS, -1 d < z < 3 d",
               "RMS(u_p - u_p_yade)/RMS(u_p_yade)", rms(pz, pup, yade.u_p, -1.0, 3.0, true), 0, 0, "Yade profile", nan,
               nan, r.cpu_s, "informative", true});
      drv.add({"peer scene, " + pr.what + ": u_f(z) RMS difference to Yade relative to Yade's RMS, -1 d < z < 16 d",
               "RMS(u_f - u_f_yade)/RMS(u_f_yade)", rms(fz, fu, yade.u_f, -1.0, 16.0, true), 0, 0, "Yade profile", nan,
               nan, r.cpu_s, "informative", true});
    }
    if (!drv.listing() && !plot.empty()) {
      if (have_yade) {
        plot += ", 'peer_yade.dat' u 3:1 w p pt 7 ps 0.4 t 'u_p Yade', 'peer_yade.dat' u 4:1 w p pt 6 ps 0.4 t 'u_f Yade'";
        plot_phi += ", 'peer_yade.dat' u 2:1 w p pt 7 ps 0.4 t 'Yade'";
      }
      drv.add_figure("channel_peer", "The peer scene (6 mm glass beads, slope 0.05, 17.5 d of water): grain (solid) and "
                                     "fluid (dashed) velocity against the height above the bed surface, sedrans with each "
                                     "model difference switched (lines) and Yade's HydroForceEngine (points)",
                     "set xlabel 'u [sqrt(g d)]'\nset ylabel 'z [d] (bed surface: {/Symbol f} = {/Symbol f}_b/2)'\n"
                     "set yrange [-4:18]\nset key top left\nplot " + plot);
      drv.add_figure("channel_peer_phi", "The peer scene: solid volume fraction against the height above the bed surface, "
                                         "sedrans (lines) and Yade (points)",
                     "set xlabel '{/Symbol f}'\nset ylabel 'z [d]'\nset yrange [-4:6]\nset key top right\nplot " +
                         plot_phi);
    }
  }
  return drv.finish();
}
