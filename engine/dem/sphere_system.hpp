// The 3D DEM time integrator: spheres, their vector contact springs and the pipe's walls
// advanced by velocity Verlet, with the subcycling entry point the 3D fluid coupling calls
// once per LBM step (SI units). The 3D counterpart of DemSystem, sharing its contact laws,
// history store, cell grid and Verlet list.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "engine/dem/contact_force.hpp"
#include "engine/dem/contact_history.hpp"
#include "engine/dem/contact_law.hpp"
#include "engine/dem/neighbour_list.hpp"
#include "engine/dem/pair_constants.hpp"
#include "engine/dem/pipe_domain.hpp"
#include "engine/dem/sphere.hpp"
#include "engine/dem/sphere_contact.hpp"

namespace pf::dem {

struct SphereDemParameters {
  ContactParameters contact;
  PipeDomain domain;
  Eigen::Vector3d gravity_m_s2{0.0, -9.81, 0.0};  // y is vertical, as in 2D
  double fluid_density_kg_m3 = 1000.0;            // buoyancy: weight (rho_p - rho_f) V g
  // dt_D = fraction * smallest contact period, as in 2D (DemParameters::time_step_fraction).
  double time_step_fraction = 1.0 / 20.0;
};

// One contact found by the last force evaluation (diagnostics, energy, the force sums).
struct SphereContactRecord {
  ContactKey key;
  int first_index = 0;
  int second_index = -1;  // -1 for a wall
  SphereContactGeometry geometry;
  SphereContactOutcome outcome;
};

class SphereSystem {
 public:
  // A fresh start: contact forces are evaluated at the given positions (springs start at 0).
  // Call validate() first; the constructor does not check.
  SphereSystem(SphereDemParameters parameters, std::vector<Sphere> spheres);

  // A restart: spheres (with their stored contact forces) and history exactly as
  // checkpointed, so that the continuation is bit-identical to the uninterrupted run.
  static SphereSystem restore(SphereDemParameters parameters, std::vector<Sphere> spheres,
                              std::vector<SphereContactHistoryEntry> history, double time_s);

  // Every problem with the parameters and the initial spheres, one clear message each.
  std::vector<std::string> validate() const;

  // pi sqrt(m_eff / k) for the lightest pair and the stiffest contact mode: the normal one
  // (k_n); the tangential one, 3.5 k_t, because a solid sphere's contact point has the
  // tangential effective mass 1 / (1/m + r^2/I) = (2/7) m with I = 2/5 m r^2 (a disk's m/3
  // gives the 2D run's 3 k_t); and the EPSD rolling one, k_r / I = 5.625 mu_r^2 k_n / m for a
  // sphere on a wall (R_eff = r; a 2D disk's 4.5), which bounds a pair's (2.8 for equal spheres)
  // too.
  double smallest_contact_period_s() const { return contact_period_s_; }
  double stable_time_step_s() const;

  // Subcycling for one LBM step: n = ceil(dt_outer / dt_D) substeps of dt_outer / n with the
  // hydrodynamic loads held fixed. Returns n.
  int advance(double dt_outer_s);
  // One velocity-Verlet substep.
  void step(double dt_s);

  // Written by the coupling before advance(); held until set again.
  void set_hydrodynamic_load(std::size_t index, const Eigen::Vector3d& force_N,
                             const Eigen::Vector3d& torque_N_m);
  void clear_hydrodynamic_loads();

  std::span<const Sphere> spheres() const { return spheres_; }
  const SphereDemParameters& parameters() const { return parameters_; }
  const SphereContactHistory& history() const { return history_; }
  // Sorted by key: the order the forces were summed in.
  std::span<const SphereContactRecord> contacts() const { return contacts_; }
  double time_s() const { return time_s_; }

  // (m - rho_f V) g: the submerged weight.
  Eigen::Vector3d submerged_weight_N(const Sphere& sphere) const;

 private:
  SphereSystem(SphereDemParameters parameters, std::vector<Sphere> spheres, bool evaluate_forces);
  void evaluate_contact_forces(double dt_s);
  void find_sphere_contacts(double dt_s);
  void find_wall_contacts(double dt_s);
  void kick(double half_dt_s);

  SphereDemParameters parameters_;
  ContactCoefficients law_;
  std::vector<Sphere> spheres_;
  SphereContactHistory history_;
  std::vector<SphereContactRecord> contacts_;
  std::vector<Eigen::Vector3d> predicted_velocity_m_s_;  // dashpot velocities, see step()
  std::vector<SphereContactRecord> pair_records_;        // storage reused every substep
  std::vector<SphereContactRecord> wall_records_;
  std::vector<SphereContactHistoryEntry> next_history_;
  SphereNeighbourList neighbours_;
  std::vector<PairConstants> pair_constants_;  // of neighbours_'s pairs, as of build
  long pair_constants_build_ = -1;
  std::vector<double> wall_damping_N_s_m_;  // c_n of each sphere against a wall
  double contact_period_s_ = 0.0;
  double time_s_ = 0.0;
};

}  // namespace pf::dem
