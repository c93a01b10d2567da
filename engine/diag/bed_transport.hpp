// How a bed moves: the transport rate through a cross-section, the bead velocity against
// height and the share of beads in flight, from one DEM state (no history, so a resumed run
// continues the same rows).
#pragma once

#include <span>
#include <vector>

#include "engine/dem/dem_system.hpp"
#include "engine/dem/disk.hpp"

namespace pf::diag {

// In a periodic pipe of length L every bead crosses each cross-section once per L / v_x, so
// the mean rate through a section is the sum over beads of v_x / L: exact on average, with no
// choice of section or sampling interval.
struct TransportRate {
  double beads_per_s = 0;
  double kg_per_s = 0;
  // Area flux of the disks, sum of pi r^2 v_x / L: the 2D bed-load rate per unit width q_s.
  double area_m2_s = 0;
};
TransportRate transport_rate(std::span<const dem::Disk> disks, double length_m);

struct VelocityLayer {
  double bottom_m = 0, top_m = 0;
  int disks = 0;  // beads whose centre lies in the layer
  double mean_vx_m_s = 0;
};
// Layers of layer_m from the floor to height_m; empty layers are left out.
std::vector<VelocityLayer> bed_velocity_profile(std::span<const dem::Disk> disks, double height_m,
                                                double layer_m);

// Beads in flight: touching nothing, with their lowest point above the bed surface.
double saltating_fraction(const dem::DemSystem& dem, double surface_height_m);

// Shields number tau_b / ((rho_s - rho_f) g d) for the bed shear tau_b.
double shields_number(double bed_shear_Pa, double particle_density_kg_m3,
                      double fluid_density_kg_m3, double gravity_m_s2, double diameter_m);

// The bed's share of the pump's pressure gradient: the fluid above the bed (height D - h_b) is
// held by the stresses on the bed surface and on the top wall, G (D - h_b) = tau_b + tau_top.
double bed_shear_Pa(double pressure_gradient_Pa_m, double pipe_height_m, double surface_height_m,
                    double top_wall_shear_Pa);

}  // namespace pf::diag
