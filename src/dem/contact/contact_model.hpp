#pragma once
// The contact model = one law per slot (contact.normal, contact.tangential).
// The hot loop is instantiated for the concrete types, no virtual call per
// contact.
#include <sstream>

#include "core/errors.hpp"
#include "dem/contact/normal_linear.hpp"
#include "dem/contact/tangential_spring.hpp"

namespace sedrans::dem {

struct ContactModel {
  NormalLinear normal;
  TangentialSpring tangential;

  // Paper defaults (k = 5000, gamma = 4.7, mu = 0.5, k_t = 2/7 k, gamma_t = 0).
  static ContactModel paper() { return ContactModel{}; }
  // From physical targets for a grain pair of mean grains.
  static ContactModel from_targets(double t_c, double e, double mu) {
    ContactModel c;
    c.normal = NormalLinear::from_targets(t_c, e);
    c.tangential = TangentialSpring{2.0 / 7.0 * c.normal.k, 0.0, mu};
    return c;
  }
  // Refuses impossible parameters before t = 0, naming the key.
  void validate() const {
    std::ostringstream s;
    if (!(normal.k > 0)) s << "ContactModel normal.k = " << normal.k << " (allowed > 0); ";
    if (!(normal.gamma >= 0)) s << "ContactModel normal.gamma = " << normal.gamma << " (allowed >= 0); ";
    if (!(tangential.k_t > 0)) s << "ContactModel tangential.k_t = " << tangential.k_t << " (allowed > 0); ";
    if (!(tangential.gamma_t >= 0))
      s << "ContactModel tangential.gamma_t = " << tangential.gamma_t << " (allowed >= 0); ";
    if (!(tangential.mu >= 0)) s << "ContactModel tangential.mu = " << tangential.mu << " (allowed >= 0); ";
    if (!s.str().empty()) throw InputError("invalid contact model: " + s.str());
  }
};

}  // namespace sedrans::dem
