#pragma once
// The contact model = one law per slot (contact.normal, contact.tangential),
// or a law that fills both (contact.law = "hertz_mindlin"). The hot loop is
// instantiated for the concrete types, no virtual call per contact.
#include <array>
#include <sstream>
#include <string>

#include "core/errors.hpp"
#include "dem/contact/hertz_mindlin.hpp"
#include "dem/contact/normal_linear.hpp"
#include "dem/contact/tangential_spring.hpp"

namespace sedrans::dem {

// The contact laws, by their scene name (contact.law). Adding one: its file
// in src/dem/contact/ (parameters, the law of one contact, its closed
// forms), a row here, and its case in contact_pass.cpp's reference pass and
// kick_drift.hpp's body_and_floor (docs/extending.md).
enum class ContactLaw { linear, hertz_mindlin };
struct ContactLawName {
  const char* name;
  ContactLaw law;
};
inline constexpr std::array<ContactLawName, 2> contact_laws{{{"linear", ContactLaw::linear},
                                                             {"hertz_mindlin", ContactLaw::hertz_mindlin}}};

struct ContactModel {
  ContactLaw law = ContactLaw::linear;
  NormalLinear normal;          // (law = linear)
  TangentialSpring tangential;  // (linear: all of it; hertz_mindlin: mu)
  HertzMindlin hertz;           // (law = hertz_mindlin)

  // Paper defaults (k = 5000, gamma = 4.7, mu = 0.5, k_t = 2/7 k, gamma_t = 0).
  static ContactModel paper() { return ContactModel{}; }
  // From physical targets for a grain pair of mean grains.
  static ContactModel from_targets(double t_c, double e, double mu) {
    ContactModel c;
    c.normal = NormalLinear::from_targets(t_c, e);
    c.tangential = TangentialSpring{2.0 / 7.0 * c.normal.k, 0.0, mu};
    return c;
  }
  // Hertz-Mindlin with effective modulus E*, Poisson's ratio nu, restitution e (every impact speed).
  static ContactModel hertz_mindlin(double E_star, double nu, double e, double mu) {
    ContactModel c;
    c.law = ContactLaw::hertz_mindlin;
    c.hertz.E_star = E_star;
    c.hertz.poisson = nu;
    c.hertz = c.hertz.with_restitution(e);
    c.tangential.mu = mu;
    return c;
  }
  bool is_linear() const { return law == ContactLaw::linear; }
  // The contact time of a collision (reduced mass m_eff, R = r_i r_j/(r_i + r_j),
  // impact speed v; the linear law's depends on m_eff alone).
  double contact_time(double m_eff, double R, double v) const {
    return is_linear() ? normal.contact_time(m_eff) : hertz.contact_time(m_eff, R, v);
  }
  // The contact time the time step is sized by: two mean grains (m_eff = m/2,
  // R = d/4; Hertz-Mindlin at its reference_speed).
  double pair_contact_time() const { return contact_time(0.5, 0.25, hertz.reference_speed); }
  // Refuses impossible parameters before t = 0, naming the key.
  void validate() const {
    std::ostringstream s;
    if (is_linear()) {
      if (!(normal.k > 0)) s << "ContactModel normal.k = " << normal.k << " (allowed > 0); ";
      if (!(normal.gamma >= 0)) s << "ContactModel normal.gamma = " << normal.gamma << " (allowed >= 0); ";
      if (!(tangential.k_t > 0)) s << "ContactModel tangential.k_t = " << tangential.k_t << " (allowed > 0); ";
      if (!(tangential.gamma_t >= 0))
        s << "ContactModel tangential.gamma_t = " << tangential.gamma_t << " (allowed >= 0); ";
    } else {
      hertz.validate(s);
    }
    if (!(tangential.mu >= 0)) s << "ContactModel tangential.mu = " << tangential.mu << " (allowed >= 0); ";
    if (!s.str().empty()) throw InputError("invalid contact model: " + s.str());
  }
};

// The law of a scene name; InputError naming the key and the choices otherwise.
inline ContactLaw contact_law_named(const std::string& name) {
  for (const auto& l : contact_laws)
    if (name == l.name) return l.law;
  std::string all;
  for (const auto& l : contact_laws) all += std::string(all.empty() ? "" : ", ") + "\"" + l.name + "\"";
  throw InputError("contact.law = \"" + name + "\" (allowed: " + all + ")");
}

}  // namespace sedrans::dem
