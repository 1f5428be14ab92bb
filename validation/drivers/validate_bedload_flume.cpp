// Claim (paper, "Saturated flux"): the dynamic threshold of the bed-load model
// is "consistent with experimental ones within a factor of 2", and the flux
// grows like Theta^{3/2} (qsatbedload). External data: the 105 flume runs of
// Meyer-Peter & Mueller (1948), data/external/Meyer-Peter_Muller_1948_data.csv.
// Both the data and the model are written as the Einstein number
// q* = q / sqrt((s-1) g d^3) against the Shields number.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "driver.hpp"
#include "models/bedload.hpp"
#include "models/fits.hpp"

using namespace sedrans;

int main(int argc, char** argv) {
  validation::Driver drv("bedload_flume", argc, argv);
  const double nan = std::nan("");
  const auto t0 = std::chrono::steady_clock::now();
  const std::string file = std::string(SEDRANS_DATA_DIR) + "/external/Meyer-Peter_Muller_1948_data.csv";
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  std::vector<double> theta, qstar, s_ratio;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) f.push_back(c);
    if (f.size() < 14) continue;
    try {
      const double rho_s = std::stod(f[4]), rho = std::stod(f[5]), th = std::stod(f[12]), q = std::stod(f[13]);
      if (th > 0 && q > 0) {
        theta.push_back(th);
        qstar.push_back(q);
        s_ratio.push_back(rho_s / rho);
      }
    } catch (const std::exception&) {
    }
  }
  core::Table data;
  data.title = "Meyer-Peter & Mueller (1948) flume runs (data/external/, see data/README.md)";
  data.columns = {"Shields[-]", "q_star[-]", "s[-]"};
  for (std::size_t i = 0; i < theta.size(); ++i) data.rows.push_back({theta[i], qstar[i], s_ratio[i]});
  drv.write_table("mpm_data.dat", data);
  drv.add({"Meyer-Peter & Mueller runs read (Shields > 0, q* > 0)", "runs", static_cast<double>(theta.size()), 0, 0, "", nan, nan,
           validation::Driver::seconds_since(t0), file});

  // Threshold of the data: q*^{2/3} linear in Theta (the Theta^{3/2} law), extrapolated to zero.
  const auto fit = models::fit_threshold(theta, qstar, models::ThresholdFitMethod::q_two_thirds);
  drv.add({"flume threshold from q*^{2/3} linear in Shields (MPM data)", "Theta_d", fit.theta_d, fit.theta_d_err, 0.12,
           "paper Theta_d (s = 2, DEM)", 0.12, nan, validation::Driver::seconds_since(t0),
           "ratio to the paper's 0.12: " + core::format_double(fit.theta_d / 0.12) + " (paper: consistent within a factor of 2)"});
  // The paper's factor-2 claim, stated as |ln(ratio)| / ln 2 (<= 1: within a factor 2).
  drv.add({"paper's threshold within a factor 2 of the flume threshold", "|ln(Theta_d,flume / 0.12)| / ln 2",
           std::fabs(std::log(fit.theta_d / 0.12)) / std::log(2.0), 0, 0, "factor-2 claim of the paper", nan, nan,
           validation::Driver::seconds_since(t0),
           "informative (checks the paper's number, not sedrans): <= 1 means within a factor 2; the sedrans DEM threshold is compared in figQ", true});

  // The paper's bed-load model with its water parameters, at each run's s.
  models::BedloadParams p = models::paper_water_bedload();
  std::vector<double> log_ratio;
  core::Table model;
  model.title = "qsatbedload (paper parameters mu_s = 6, mu_d = 1, Theta_d = 0.12, phi_b = 0.6), s = 2.68, as q*";
  model.comments = {"q_star_MPM: the Meyer-Peter & Mueller formula 8 (Theta - 0.047)^1.5"};
  model.columns = {"Shields[-]", "q_star_model[-]", "q_star_MPM[-]"};
  p.s = 2.68;
  for (double th = 0.02; th <= 0.5; th *= 1.05) {
    const double qm = th > p.theta_d ? models::qsatbedload(p, th) / std::sqrt(p.s - 1.0) : 0.0;
    model.rows.push_back({th, qm, th > 0.047 ? 8.0 * std::pow(th - 0.047, 1.5) : 0.0});
  }
  drv.write_table("model.dat", model);
  int n_above = 0;
  for (std::size_t i = 0; i < theta.size(); ++i) {
    p.s = s_ratio[i];
    if (theta[i] <= p.theta_d) continue;
    ++n_above;
    log_ratio.push_back(std::log(qstar[i] / (models::qsatbedload(p, theta[i]) / std::sqrt(p.s - 1.0))));
  }
  double mean = 0;
  for (double r : log_ratio) mean += r;
  mean = log_ratio.empty() ? nan : mean / static_cast<double>(log_ratio.size());
  drv.add({"data/model flux ratio above the paper's threshold (geometric mean)", "q*_MPM / q*_model",
           std::exp(mean), 0, 0, "", nan, nan, validation::Driver::seconds_since(t0),
           std::to_string(n_above) + " of " + std::to_string(theta.size()) + " runs lie above Theta = 0.12"});

  drv.add_figure("bedload_flume",
                 "Einstein number q* against the Shields number: Meyer-Peter & Mueller (1948) flume runs, the paper's bed-load "
                 "model qsatbedload with its DEM water parameters (s = 2.68), and the MPM formula 8(Theta - 0.047)^{3/2}",
                 "set logscale xy\nset xlabel 'Shields number {/Symbol Q}'\nset ylabel 'q^* = q/((s-1)gd^3)^{1/2}'\nset key top left\n"
                 "set xrange [0.02:0.5]\nset xtics (0.02, 0.05, 0.1, 0.2, 0.5)\nset yrange [1e-4:3]\n"
                 "plot 'mpm_data.dat' u 1:2 w p pt 7 ps 0.7 lc rgb 'gray30' t 'Meyer-Peter and Mueller 1948', \\\n"
                 "  'model.dat' u 1:($2 > 0 ? $2 : 1/0) w l lw 2 lc rgb 'red' t 'qsatbedload (paper parameters)', \\\n"
                 "  'model.dat' u 1:($3 > 0 ? $3 : 1/0) w l lw 2 dt 2 lc rgb 'blue' t '8({/Symbol Q}-0.047)^{3/2}'");
  return drv.finish();
}
