// The contact stiffness chosen by the DEM's overlap criterion (docs/method.md section 10,
// "Contact stiffness of a bed"): soft enough for a long contact, stiff enough that the disks
// overlap at most a small fraction of their diameter.
#pragma once

namespace pf::dem {

// The largest overlap of a linear spring k struck at normal speed v by an effective mass m:
// v sqrt(m / k), the undamped value (a dashpot only lowers it).
double impact_overlap_m(double effective_mass_kg, double stiffness_N_m, double impact_speed_m_s);

// The softest normal stiffness at which a slab disk of density rho_p and thickness t, striking
// a wall or a body much heavier than itself head-on at v, overlaps at most beta of its diameter:
// m = rho_p pi d^2 t / 4, so v sqrt(m / k) <= beta d gives k = rho_p pi t v^2 / (4 beta^2), the
// same for every d. A disk striking another disk has a lighter effective mass, hence less
// overlap, so the bound holds for every contact of the scene.
double stiffness_for_overlap_fraction(double particle_density_kg_m3, double thickness_m,
                                      double impact_speed_m_s, double overlap_fraction);

// The dense bed's criterion: overlaps of at most 0.5% of d (half of the 1% the field allows) at
// the fastest impact, taken as twice the bulk velocity V (the peak of the flow over a bed that
// fills 40% of the pipe is about 1.9 V, and beads are slower than the water that carries them).
struct BedOverlapCriterion {
  double overlap_fraction = 0.005;
  double impact_speed_over_bulk = 2.0;
  double impact_speed_m_s(double bulk_velocity_m_s) const {
    return impact_speed_over_bulk * bulk_velocity_m_s;
  }
};

// stiffness_for_overlap_fraction at the criterion's impact speed for bulk velocity V.
double bed_contact_stiffness_N_m(double particle_density_kg_m3, double thickness_m,
                                 double bulk_velocity_m_s, const BedOverlapCriterion& criterion = {});

}  // namespace pf::dem
