// Bed-load transport laws (see bed_load_laws.hpp).
#include "engine/diag/bed_load_laws.hpp"

#include <cmath>

namespace pf::diag {

namespace {

double excess_power_law(double coefficient, double critical_shields, double shields_number) {
  const double excess = shields_number - critical_shields;
  return excess > 0.0 ? coefficient * std::pow(excess, 1.5) : 0.0;
}

}  // namespace

double einstein_number(double q_s_m2_s, double particle_density_kg_m3, double fluid_density_kg_m3,
                       double gravity_m_s2, double diameter_m) {
  const double submerged_ratio = particle_density_kg_m3 / fluid_density_kg_m3 - 1.0;
  return q_s_m2_s / (std::sqrt(submerged_ratio * gravity_m_s2 * diameter_m) * diameter_m);
}

double meyer_peter_mueller(double shields_number) {
  return excess_power_law(8.0, 0.047, shields_number);
}

double wong_parker(double shields_number) { return excess_power_law(3.97, 0.0495, shields_number); }

}  // namespace pf::diag
