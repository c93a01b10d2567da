// The overlap criterion for the contact stiffness (see contact_stiffness.hpp).
#include "engine/dem/contact_stiffness.hpp"

#include <cmath>
#include <numbers>

namespace pf::dem {

double impact_overlap_m(double effective_mass_kg, double stiffness_N_m, double impact_speed_m_s) {
  return impact_speed_m_s * std::sqrt(effective_mass_kg / stiffness_N_m);
}

double stiffness_for_overlap_fraction(double particle_density_kg_m3, double thickness_m,
                                      double impact_speed_m_s, double overlap_fraction) {
  return particle_density_kg_m3 * std::numbers::pi * thickness_m * impact_speed_m_s *
         impact_speed_m_s / (4.0 * overlap_fraction * overlap_fraction);
}

double bed_contact_stiffness_N_m(double particle_density_kg_m3, double thickness_m,
                                 double bulk_velocity_m_s, const BedOverlapCriterion& criterion) {
  return stiffness_for_overlap_fraction(particle_density_kg_m3, thickness_m,
                                        criterion.impact_speed_m_s(bulk_velocity_m_s),
                                        criterion.overlap_fraction);
}

}  // namespace pf::dem
