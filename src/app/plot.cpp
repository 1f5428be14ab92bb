#include "app/plot.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "core/errors.hpp"
#include "core/output.hpp"

namespace sedrans::app {

namespace fs = std::filesystem;

namespace {

const char* kPlotUsage =
    "usage: sedrans plot DIR [--quiet]\n"
    "  render the profiles and time series of the run in DIR (the --out folder of sedrans run)\n"
    "  with gnuplot into DIR/plots/: NAME.gp (re-run with gnuplot NAME.gp there), NAME.png, NAME.svg\n"
    "  (gnuplot from PATH, or the program named by SEDRANS_GNUPLOT; Debian: gnuplot-nox)\n";

struct Figure {
  std::string stem, caption, body;
};

// name -> column number (1-based) of a table, from its "# columns:" line.
std::map<std::string, int> columns_of(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("# columns:", 0) != 0) continue;
    std::istringstream ts(line.substr(10));
    std::map<std::string, int> m;
    std::string tok, name;
    int k = 0;
    while (ts >> tok) {
      if (!core::parse_column_token(tok, &name)) throw InputError(file.string() + ": column token '" + tok + "' is not name[unit]");
      m[name] = ++k;
    }
    return m;
  }
  throw InputError(file.string() + ": no '# columns:' header line (written by an older sedrans? run the scene again)");
}

// A table of the run: its file name relative to DIR/plots/ and its columns.
struct Data {
  std::string ref;  // '../NAME.dat'
  std::map<std::string, int> col;
  std::string c(const std::string& name) const {
    const auto it = col.find(name);
    if (it == col.end()) throw InputError(ref + ": no column '" + name + "'");
    return std::to_string(it->second);
  }
};

Data data(const fs::path& dir, const std::string& stem) {
  return {"'../" + stem + ".dat'", columns_of(dir / (stem + ".dat"))};
}

// A number of the flat summary.json ("key": value on one line), or NaN.
double summary_number(const fs::path& dir, const std::string& key) {
  std::ifstream in(dir / "summary.json");
  std::string line;
  const std::string pat = "\"" + key + "\":";
  while (std::getline(in, line)) {
    const auto at = line.find(pat);
    if (at == std::string::npos || line.find_first_not_of(" ") != at) continue;
    try {
      return std::stod(line.substr(at + pat.size()));
    } catch (const std::exception&) {
      return std::nan("");
    }
  }
  return std::nan("");
}

std::string num(double v) { return core::format_double(v); }  // full precision: positions and lines

std::string short_num(double v, int digits) {  // for a legend
  char b[32];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

std::vector<Figure> transport_figures(const fs::path& dir) {
  const Data tp = data(dir, "transport_profile"), fp = data(dir, "fluid_profile"), ts = data(dir, "timeseries");
  const double q_sat = summary_number(dir, "q_sat"), q_err = summary_number(dir, "q_sat_err");
  const double t_ss = summary_number(dir, "t_steady");
  std::vector<Figure> f;
  const std::string zlab = "set ylabel 'z/d (0 where {/Symbol f} = {/Symbol f}_b/2)'\nset yrange [*:15]\n";
  f.push_back({"phi_profile", "volume fraction phi/phi_b against z, steady-state average (transport_profile.dat)",
               "set xlabel '{/Symbol f}/{/Symbol f}_b'\n" + zlab + "set key bottom right\nplot " + tp.ref + " u " +
                   tp.c("phi_over_phi_b") + ":" + tp.c("z") + " w l lw 2 lc rgb 'black' t '{/Symbol f}/{/Symbol f}_b'"});
  f.push_back({"flux_density_profile",
               "flux density vartheta(z) (flux per unit height; q_sat its integral), steady-state average (transport_profile.dat)",
               "set xlabel '{/Symbol J}(z) [(gd)^{1/2}]'\n" + zlab + "set key top right\nplot " + tp.ref + " u " +
                   tp.c("vartheta") + ":" + tp.c("z") + " w l lw 2 lc rgb 'red' t '{/Symbol J}(z)'"});
  f.push_back({"fluid_velocity_profile", "fluid velocity u(z), steady-state average (fluid_profile.dat)",
               "set xlabel 'u [(gd)^{1/2}]'\n" + zlab + "set key top left\nplot " + fp.ref + " u " + fp.c("u_dem") + ":" +
                   fp.c("z") + " w l lw 2 lc rgb 'blue' t 'u(z)'"});
  f.push_back({"stress_profile",
               "fluid stress tau_f, grain stress tau_p and their sum (1 above the bed: momentum balance) against z (fluid_profile.dat)",
               "set xlabel '{/Symbol t} [{/Symbol r}_f u_*^2]'\n" + zlab + "set xrange [0:1.2]\nset key bottom right\nplot " +
                   fp.ref + " u " + fp.c("tau_f") + ":" + fp.c("z") + " w l lw 2 lc rgb 'blue' t '{/Symbol t}_f', '' u " +
                   fp.c("tau_p") + ":" + fp.c("z") + " w l lw 2 lc rgb 'red' t '{/Symbol t}_p', '' u " + fp.c("tau_total") + ":" +
                   fp.c("z") + " w l dt 2 lc rgb 'black' t '{/Symbol t}_f + {/Symbol t}_p'"});
  std::string flux = "set xlabel 't [(d/g)^{1/2}], since the flow started'\nset ylabel 'q [d (gd)^{1/2}]'\nset key bottom right\n";
  if (std::isfinite(t_ss)) flux += "set arrow from " + num(t_ss) + ", graph 0 to " + num(t_ss) + ", graph 1 nohead dt 2 lc rgb 'gray40'\n";
  flux += "plot " + ts.ref + " u " + ts.c("t") + ":" + ts.c("q") + " w l lc rgb 'steelblue' t 'q(t)'";
  if (std::isfinite(q_sat))
    flux += ", " + num(q_sat) + " w l lw 2 lc rgb 'black' t 'q_{sat} = " + short_num(q_sat, 4) +
            (std::isfinite(q_err) ? " +- " + short_num(q_err, 2) : std::string()) + "'";
  f.push_back({"timeseries_flux", "flux q(t) and the steady-state q_sat (dashed: t_steady, start of the average) (timeseries.dat)", flux});
  f.push_back({"timeseries_grains", "transported grains per unit area n(t) and their mean velocity u_bar(t) (timeseries.dat)",
               "set xlabel 't [(d/g)^{1/2}], since the flow started'\nset ylabel 'n d^2'\nset y2label 'u_bar [(gd)^{1/2}]'\n"
               "set ytics nomirror\nset y2tics\nset key bottom right\nplot " +
                   ts.ref + " u " + ts.c("t") + ":" + ts.c("n") + " w l lc rgb 'black' t 'n', '' u " + ts.c("t") + ":" +
                   ts.c("u_bar") + " axes x1y2 w l lc rgb 'red' t 'u_bar'"});
  return f;
}

std::vector<Figure> column_figures(const fs::path& dir, bool wall_units) {
  const Data p = data(dir, "profile");
  const std::string z = wall_units ? "z^+ = z u_*/{/Symbol n}" : "z/d (0 where {/Symbol f} = {/Symbol f}_b/2)";
  const std::string y = wall_units ? "set logscale y\n" : "set yrange [*:20]\n";
  std::vector<Figure> f;
  f.push_back({"velocity_profile", std::string("fluid velocity u/u_* against ") + (wall_units ? "z+" : "z/d") + " (profile.dat)",
               "set xlabel 'u/u_*'\nset ylabel '" + z + "'\n" + y + "set key top left\nplot " + p.ref + " u " + p.c("u") + ":" +
                   p.c("z") + " w l lw 2 lc rgb 'blue' t 'u'"});
  f.push_back({"stress_profile", "fluid stress: viscous, turbulent and total (profile.dat)",
               "set xlabel '{/Symbol t} [{/Symbol r}_f u_*^2]'\nset ylabel '" + z + "'\n" + y + "set key center right\nplot " + p.ref +
                   " u " + p.c("tau_visc") + ":" + p.c("z") + " w l lw 2 lc rgb 'blue' t 'viscous', '' u " + p.c("tau_turb") + ":" +
                   p.c("z") + " w l lw 2 lc rgb 'red' t 'turbulent', '' u " + p.c("tau_f") + ":" + p.c("z") +
                   " w l dt 2 lc rgb 'black' t 'total'"});
  f.push_back({"mixing_length_profile", "mixing length l (profile.dat)",
               "set xlabel 'l'\nset ylabel '" + z + "'\n" + y + "set key top left\nplot " + p.ref + " u " + p.c("l") + ":" +
                   p.c("z") + " w l lw 2 lc rgb 'black' t 'l'"});
  return f;
}

std::vector<Figure> settling_figures(const fs::path& dir) {
  const Data s = data(dir, "settling");
  return {{"settling", "settling speed of a single grain against time (settling.dat)",
           "set xlabel 't [(d/g)^{1/2}]'\nset ylabel 'w/w_{model}'\nset key bottom right\nplot " + s.ref + " u " + s.c("t") + ":" +
               s.c("w_over_w_model") + " w l lw 2 lc rgb 'blue' t 'w/w_{model}', 1 w l dt 2 lc rgb 'black' t 'models::settling_velocity'"}};
}

// The script of one figure, as Driver::add_figure writes it for the report.
std::string script(const Figure& f) {
  std::ostringstream gp;
  gp << "# " << f.caption << "\n# run in this folder: gnuplot " << f.stem << ".gp\n"
     << "set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'\n"
     << "set output '" << f.stem << ".png'\n"
     << "set key box opaque\nset grid\n"
     << f.body << "\n"
     << "set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'\n"
     << "set output '" << f.stem << ".svg'\nreplot\nunset output\n";
  return gp.str();
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The gnuplot to run: SEDRANS_GNUPLOT, or gnuplot on PATH; "" if none.
std::string find_gnuplot() {
  if (const char* g = std::getenv("SEDRANS_GNUPLOT")) return (*g && fs::exists(g)) ? g : "";
  return std::system("command -v gnuplot >/dev/null 2>&1") == 0 ? "gnuplot" : "";
}

}  // namespace

int plot_command(const std::vector<std::string>& args) {
  std::string dir_arg;
  bool quiet = false;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--help" || args[i] == "-h") {
      std::cout << kPlotUsage;
      return 0;
    }
    if (args[i] == "--quiet" || args[i] == "-q") quiet = true;
    else if (!args[i].empty() && args[i][0] == '-') {
      std::cerr << "sedrans plot: unknown option '" << args[i] << "'\n" << kPlotUsage;
      return 1;
    } else if (dir_arg.empty()) dir_arg = args[i];
    else {
      std::cerr << "sedrans plot: more than one folder given\n" << kPlotUsage;
      return 1;
    }
  }
  if (dir_arg.empty()) {
    std::cerr << "sedrans plot: needs the run folder DIR\n" << kPlotUsage;
    return 1;
  }
  const fs::path dir(dir_arg);
  try {
    if (!fs::is_regular_file(dir / "summary.json"))
      throw InputError(dir_arg + ": no summary.json here (give the --out folder of a sedrans run)");
    std::vector<Figure> figs;
    if (fs::exists(dir / "timeseries.dat")) figs = transport_figures(dir);
    else if (fs::exists(dir / "settling.dat")) figs = settling_figures(dir);
    else if (fs::exists(dir / "log_intercept.dat")) figs = column_figures(dir, true);
    else if (fs::exists(dir / "profile.dat")) figs = column_figures(dir, false);
    else
      throw InputError(dir_arg + ": no tables to plot (a transport run stopped before its first outputs? resume it with "
                                 "sedrans run --resume " + dir_arg + ")");
    const fs::path out = dir / "plots";
    core::ensure_writable_dir(out);
    for (const auto& f : figs) core::write_file_atomic(out / (f.stem + ".gp"), script(f));
    const std::string gnuplot = find_gnuplot();
    if (gnuplot.empty())
      throw IoError("gnuplot not found (install it: sudo apt-get install -y gnuplot-nox); the scripts are written: "
                    "cd " + out.string() + " && gnuplot NAME.gp");
    for (const auto& f : figs) {
      const std::string cmd = "cd " + shell_quote(out.string()) + " && " + shell_quote(gnuplot) + " " + shell_quote(f.stem + ".gp") + " 2>&1";
      std::string said;
      int st = -1;
      if (FILE* p = popen(cmd.c_str(), "r")) {
        char buf[4096];
        std::size_t n;
        while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) said.append(buf, n);
        st = pclose(p);
      }
      if (st != 0)
        throw IoError("gnuplot failed on " + (out / (f.stem + ".gp")).string() + (said.empty() ? std::string() : ": " + said));
      if (!quiet) std::cerr << "sedrans: wrote " << (out / (f.stem + ".png")).string() << " (.svg, .gp)\n";
    }
    return 0;
  } catch (const InputError& e) {
    std::cerr << "sedrans: error: " << e.what() << "\n";
    return 2;
  } catch (const IoError& e) {
    std::cerr << "sedrans: " << e.what() << "\n";
    return 4;
  }
}

}  // namespace sedrans::app
