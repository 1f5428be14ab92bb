// Claim: smooth-wall law of the wall (paper section "Smooth surface", figure
// figUwall). The differential mixing length eq:l (R_c = 7) reproduces van
// Driest's eq:l2 (R_vD = 26) quantitatively; both give z0 ~ 0.1 nu/u* and
// follow the Lee & Moser (2015) DNS mean profile in the inner layer.
#include <cmath>
#include <string>

#include "core/compare.hpp"
#include "driver.hpp"
#include "fluid/smooth_wall.hpp"

using namespace sedrans;
using validation::Row;

namespace {

struct Dns {
  std::vector<double> y_plus, u_plus;
  double re_tau = 0;
};

Dns read_dns(const std::string& file, double re_tau) {
  Dns d;
  d.re_tau = re_tau;
  for (const auto& r : core::read_table(file))
    if (r.size() >= 3 && r[1] > 0) {
      d.y_plus.push_back(r[1]);
      d.u_plus.push_back(r[2]);
    }
  return d;
}

core::Table curve_table(const fluid::ColumnProfile& p, const std::string& title) {
  core::Table t;
  t.title = title;
  t.columns = {"z_plus[-]", "u_plus[-]", "l_plus[-]", "tau_visc[rho_f*u_*^2]", "tau_turb[rho_f*u_*^2]"};
  // log-spaced subsample for plotting
  double next = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.z[i] <= 0) continue;
    if (p.z[i] < next && i + 1 != p.size()) continue;
    t.rows.push_back({p.z[i], p.u[i], p.l[i], p.tau_visc[i], p.tau_turb[i]});
    next = p.z[i] * 1.03;
  }
  return t;
}

}  // namespace

// The paper's z0 ~ 0.1 nu/u* has one significant figure; the classical
// intercepts B = 5.0-5.5 at kappa = 0.4 give z0+ = exp(-kappa B) = 0.11-0.135,
// up to 35 % above 0.1. That span is the tolerance.
const std::string kZ0Tol = "; tolerance 35 %: classical B = 5.0-5.5 at kappa = 0.4 spans z0+ = 0.11-0.135";

int main(int argc, char** argv) {
  validation::Driver drv("figUwall", argc, argv);
  const double nan = std::nan("");
  fluid::SolverOptions opt;  // rk8pd, rel 1e-10: see work_precision for the choice

  fluid::SmoothWallCase vd_case;
  vd_case.closure.kind = fluid::ClosureKind::van_driest;
  fluid::SmoothWallCase dif_case;
  dif_case.closure.kind = fluid::ClosureKind::differential;

  auto t0 = std::chrono::steady_clock::now();
  const auto vd = fluid::solve_smooth_wall(vd_case, opt);
  const double t_vd = validation::Driver::seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const auto dif = fluid::solve_smooth_wall(dif_case, opt);
  const double t_dif = validation::Driver::seconds_since(t0);

  drv.write_table("van_driest.dat", curve_table(vd.profile, "smooth wall, van Driest eq:l2, R_vD = 26, kappa = 0.4"));
  drv.write_table("differential.dat", curve_table(dif.profile, "smooth wall, differential mixing length eq:l, R_c = 7, kappa = 0.4"));

  // z0 ~ 0.1 nu/u* (paper, after eq:l2), the classical smooth-wall roughness.
  drv.add({"van Driest (R_vD=26): smooth-wall roughness z0 u*/nu", "z0+", vd.z0_plus, vd.b_change_last_decade * 0.4 * vd.z0_plus,
           0.1, "paper (z0 ~ 0.1 nu/u*)", 0.1, 0.35, t_vd, "B = " + core::format_double(vd.b) + kZ0Tol});
  drv.add({"differential eq:l (R_c=7): smooth-wall roughness z0 u*/nu", "z0+", dif.z0_plus,
           dif.b_change_last_decade * 0.4 * dif.z0_plus, 0.1, "paper (z0 ~ 0.1 nu/u*)", 0.1, 0.35, t_dif,
           "B = " + core::format_double(dif.b) + kZ0Tol});
  drv.add({"van Driest (R_vD=26): log-law intercept", "B", vd.b, vd.b_change_last_decade, nan, "", nan, nan, t_vd,
           "converged: " + std::string(vd.converged ? "yes" : "no")});
  drv.add({"differential eq:l (R_c=7): log-law intercept", "B", dif.b, dif.b_change_last_decade, nan, "", nan, nan, t_dif,
           "converged: " + std::string(dif.converged ? "yes" : "no")});

  // The two closures against each other, z+ in [1, 1e3] (the comparison the paper fitted R_c on).
  {
    std::vector<double> zs = fluid::log_spaced(1.0, 1000.0, 200), a, b;
    for (double z : zs) {
      a.push_back(fluid::interpolate(dif.profile.z, dif.profile.u, z));
      b.push_back(fluid::interpolate(vd.profile.z, vd.profile.u, z));
    }
    const auto c = core::compare_curves(zs, a, b, 0.03, 0.0);
    drv.add({"differential eq:l vs van Driest eq:l2, u+(z+) for z+ in [1, 1e3]", "max rel. diff of u+", c.max_rel, 0, 0,
             "van Driest profile", nan, 0.03, t_vd + t_dif,
             c.describe("u+ differential vs van Driest") + "; " + validation::exact_note("two ODE profiles, no sampling"), true});
  }

  // Redo the paper's fit of R_c against van Driest.
  t0 = std::chrono::steady_clock::now();
  const auto fit = fluid::fit_rc_to_van_driest();
  const double t_fit = validation::Driver::seconds_since(t0);
  drv.add({"best-fit R_c of eq:l against van Driest R_vD=26 (RMS of u+ over z+ in [1,1e3])", "R_c", fit.r_c, 0, 7.0,
           "paper (R_c = 7)", 7.0, 0.15, t_fit,
           "RMS u+ residual " + core::format_double(fit.rms) + " at best fit, " + core::format_double(fit.rms_at_paper) +
               " at R_c = 7; " + validation::exact_note("a least-squares fit of two ODE profiles, no sampling")});

  // Against the Lee & Moser (2015) DNS, inner layer y+ in [1, 0.15 Re_tau].
  const std::string ext = std::string(SEDRANS_DATA_DIR) + "/external/";
  for (const auto& [file, re_tau] : {std::pair<std::string, double>{"LM_Channel_0550_mean_prof.dat", 543.5},
                                     std::pair<std::string, double>{"LM_Channel_5200_mean_prof.dat", 5185.9}}) {
    const Dns dns = read_dns(ext + file, re_tau);
    for (const auto* model : {&vd, &dif}) {
      std::vector<double> x, a, b;
      for (std::size_t i = 0; i < dns.y_plus.size(); ++i) {
        const double y = dns.y_plus[i];
        if (y < 1.0 || y > 0.15 * re_tau) continue;
        x.push_back(y);
        a.push_back(fluid::interpolate(model->profile.z, model->profile.u, y));
        b.push_back(dns.u_plus[i]);
      }
      // 6 %: a one-equation mixing-length model with kappa = 0.4 cannot follow the
      // DNS buffer layer and log slope (DNS kappa ~ 0.384) more closely than that.
      const auto c = core::compare_curves(x, a, b, 0.06, 0.0);
      const std::string which = model == &vd ? "van Driest" : "differential eq:l";
      drv.add({which + " u+(z+) vs Lee & Moser DNS Re_tau=" + core::format_double(std::round(re_tau)) +
                   ", y+ in [1, 0.15 Re_tau]",
               "max rel. error of u+", c.max_rel, 0, 0, "Lee & Moser (2015)", nan, 0.06, model == &vd ? t_vd : t_dif,
               c.describe("u+ vs DNS") + "; " +
                   validation::exact_note("an ODE profile against the tabulated DNS mean, whose own statistical error is far below the tolerance"),
               true});
    }
    core::Table t;
    t.title = "Lee & Moser (2015) DNS, Re_tau = " + core::format_double(re_tau) + " (data/external/" + file + ")";
    t.columns = {"y_plus[-]", "U_plus[-]"};
    for (std::size_t i = 0; i < dns.y_plus.size(); ++i) t.rows.push_back({dns.y_plus[i], dns.u_plus[i]});
    drv.write_table("dns_" + std::to_string(static_cast<int>(std::round(re_tau))) + ".dat", t);
  }

  const std::string b = core::format_double(vd.b);
  drv.add_figure("figUwall",
                 "u+(z+) with the differential mixing length eq:l (R_c = 7) and van Driest eq:l2 (R_vD = 26); "
                 "viscous sublayer u+ = z+ and log law u+ = ln(z+)/kappa + B (B from van Driest); Lee & Moser DNS points",
                 "set logscale x\nset xrange [0.1:1e5]\nset yrange [0:32]\nset xlabel 'z^+ = z u_*/{/Symbol n}'\n"
                 "set ylabel 'u^+ = u/u_*'\nset key top left\n"
                 "plot 'van_driest.dat' u 1:2 w l lw 2 lc rgb 'black' t 'van Driest, R_{vD} = 26', \\\n"
                 "  'differential.dat' u 1:2 w l lw 2 dt 2 lc rgb 'red' t 'differential eq:l, R_c = 7', \\\n"
                 "  (x < 15 ? x : 1/0) w l dt 3 lc rgb 'blue' t 'u^+ = z^+', \\\n"
                 "  (x > 5 ? log(x)/0.4 + " + b + " : 1/0) w l dt 4 lc rgb 'dark-green' t 'ln(z^+)/{/Symbol k} + B', \\\n"
                 "  'dns_544.dat' u 1:2 every 3 w p pt 6 ps 0.6 lc rgb 'gray40' t 'DNS Re_{/Symbol t} = 544', \\\n"
                 "  'dns_5186.dat' u 1:2 every 8 w p pt 4 ps 0.6 lc rgb 'orange' t 'DNS Re_{/Symbol t} = 5186'");
  drv.add_figure("figUwall_mixing_length",
                 "mixing length l+(z+) of both closures and the stress split (viscous vs turbulent) of eq:l",
                 "set logscale xy\nset xrange [0.1:1e5]\nset yrange [1e-6:1e5]\nset xlabel 'z^+'\nset ylabel 'l^+'\nset key top left\n"
                 "plot 'van_driest.dat' u 1:3 w l lw 2 lc rgb 'black' t 'van Driest', \\\n"
                 "  'differential.dat' u 1:3 w l lw 2 dt 2 lc rgb 'red' t 'differential eq:l', \\\n"
                 "  0.4*x w l dt 3 lc rgb 'blue' t '{/Symbol k} z^+', \\\n"
                 "  0.16*x**3/63 w l dt 4 lc rgb 'dark-green' t '{/Symbol k}^2 z^{+3}/(9 R_c)'");
  return drv.finish();
}
