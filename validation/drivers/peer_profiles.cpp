#include "peer_profiles.hpp"

#include <fstream>

#include "core/errors.hpp"
#include "core/output.hpp"

namespace sedrans::validation {

std::map<std::string, std::string> read_key_values(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError("cannot read '" + file + "'");
  std::map<std::string, std::string> kv;
  std::string line;
  while (std::getline(in, line)) {
    const auto sp = line.find(' ');
    if (line.empty() || line[0] == '#' || sp == std::string::npos) continue;
    kv[line.substr(0, sp)] = line.substr(sp + 1);
  }
  return kv;
}

double PeerProfiles::profile_flux() const {
  double q = 0;
  for (std::size_t i = 0; i < phi.size(); ++i) q += phi[i] * u_p[i] * dz_d;
  return q;
}

PeerProfiles read_yade_peer(const std::filesystem::path& dir) {
  const auto t = read_named_table((dir / "profiles.tsv").string());
  const auto kv = read_key_values((dir / "summary.txt").string());
  auto number = [&](const std::string& key) {
    const auto it = kv.find(key);
    if (it == kv.end()) throw InputError((dir / "summary.txt").string() + ": no '" + key + "'");
    try {
      return std::stod(it->second);
    } catch (const std::exception&) {
      throw InputError((dir / "summary.txt").string() + ": '" + key + "' is not a number: '" + it->second + "'");
    }
  };
  PeerProfiles p;
  p.z_d = t.column("z_d");
  p.phi = t.column("phi");
  p.u_p = t.column("u_p_sqrt_gd");
  p.u_f = t.column("u_f_sqrt_gd");
  if (p.z_d.size() < 2) throw InputError(t.file + ": fewer than two rows");
  p.dz_d = (p.z_d.back() - p.z_d.front()) / static_cast<double>(p.z_d.size() - 1);
  p.q_star = number("q_star");
  p.q_star_se = number("q_star_se");
  p.cpu_s_per_grain_per_s = number("cpu_s_per_grain_per_simulated_s");
  p.yade_version = kv.count("yade_version") ? kv.at("yade_version") : "unknown";
  p.window = kv.count("avg_from_s") ? "t >= " + kv.at("avg_from_s") + " s" : "";
  return p;
}

core::Table peer_table(const PeerProfiles& p) {
  core::Table t;
  t.title = "Yade HydroForceEngine two-way coupled example (the peer), Yade " + p.yade_version + ", averaged over " + p.window;
  t.comments.push_back("data/external/yade_hydroforceengine/README.md: the run, the averaging, the peer's model choices");
  t.comments.push_back("z above the base (mean height of the fixed grains' centres); velocities in sqrt(g d), d = 6 mm");
  t.columns = {"z[d]", "phi[-]", "u_p[sqrt(g*d)]", "u_f[sqrt(g*d)]"};
  for (std::size_t i = 0; i < p.z_d.size(); ++i) t.rows.push_back({p.z_d[i], p.phi[i], p.u_p[i], p.u_f[i]});
  return t;
}

}  // namespace sedrans::validation
