// The DEM time integrator: disks, contact springs and walls advanced by velocity Verlet, with
// the subcycling entry point the LBM coupling calls once per fluid step (SI units).
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "engine/dem/contact_force.hpp"
#include "engine/dem/contact_history.hpp"
#include "engine/dem/contact_law.hpp"
#include "engine/dem/disk.hpp"
#include "engine/dem/domain.hpp"
#include "engine/dem/neighbour_list.hpp"
#include "engine/dem/pair_constants.hpp"

namespace pf::dem {

struct DemParameters {
  ContactParameters contact;
  Domain domain;
  Eigen::Vector2d gravity_m_s2{0.0, -9.81};  // docs/method.md section 1; a scene may turn it
  double fluid_density_kg_m3 = 1000.0;       // buoyancy: weight (rho_p - rho_f) V g
  // dt_D = fraction * smallest contact period. Verlet is stable below 2/pi ~ 0.64 of it; 1/20
  // puts ~20 steps in the stiffest (tangential) contact mode and ~35 in the normal one, which
  // reproduces the restitution within 0.7% for e = 0.3-0.9 (restitution_test) at ~41 substeps
  // per LBM step for 6 mm disks.
  double time_step_fraction = 1.0 / 20.0;
};

// One contact found by the last force evaluation (diagnostics and energy).
struct ContactRecord {
  ContactKey key;
  int first_index = 0;
  int second_index = -1;                              // -1 for a wall
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();  // from first to second
  double overlap_m = 0.0;
  double normal_force_N = 0.0;
  double tangential_force_N = 0.0;
  ContactSprings springs;
  bool sliding = false;
};

class DemSystem {
 public:
  // A fresh start: contact forces are evaluated at the given positions (springs start at 0).
  // Call validate() first; the constructor does not check.
  DemSystem(DemParameters parameters, std::vector<Disk> disks);

  // A restart: disks (with their stored contact forces) and history exactly as checkpointed,
  // so that the continuation is bit-identical to the uninterrupted run.
  static DemSystem restore(DemParameters parameters, std::vector<Disk> disks,
                           std::vector<ContactHistoryEntry> history, double time_s);

  // Every problem with the parameters and the initial disks, one clear message each.
  std::vector<std::string> validate() const;

  // pi sqrt(m_eff / k) for the lightest pair of disks and the stiffest contact mode: the normal
  // one (k_n), the tangential one (3 k_t: a disk's contact point has tangential inertia m/3
  // when I = m r^2 / 2) and the EPSD rolling one (4.5 mu_r^2 k_n).
  double smallest_contact_period_s() const { return contact_period_s_; }
  double stable_time_step_s() const;

  // Subcycling for one LBM step: n = ceil(dt_outer / dt_D) substeps of dt_outer / n with the
  // hydrodynamic loads held fixed. Returns n.
  int advance(double dt_outer_s);
  // One velocity-Verlet substep.
  void step(double dt_s);

  // Cundall's local non-viscous damping (Cundall & Strack 1979; PFC, YADE's NewtonIntegrator):
  // each kick takes alpha |F| off every force and torque component against the motion.
  // It damps every mode of a pile alike, the slow collective ones too, and changes no static
  // equilibrium (it vanishes with the velocity): for settling a deposit to rest, not for a
  // flow. 0, the default, is the undamped integrator bit for bit.
  void set_local_damping(double alpha);

  // Written by the coupling before advance(); held until set again.
  void set_hydrodynamic_load(std::size_t index, const Eigen::Vector2d& force_N, double torque_N_m);
  void clear_hydrodynamic_loads();

  std::span<const Disk> disks() const { return disks_; }
  const DemParameters& parameters() const { return parameters_; }
  const ContactHistory& history() const { return history_; }
  std::span<const ContactRecord> contacts() const { return contacts_; }
  double time_s() const { return time_s_; }

  // (m - rho_f V) g: the submerged weight.
  Eigen::Vector2d submerged_weight_N(const Disk& disk) const;

 private:
  DemSystem(DemParameters parameters, std::vector<Disk> disks, bool evaluate_forces);
  void evaluate_contact_forces(double dt_s);
  void evaluate_disk_contacts(double dt_s);
  void evaluate_wall_contacts(double dt_s);
  void record_contact(const ContactKey& key, int first, int second, const ContactGeometry& geometry,
                      const ContactOutcome& outcome, std::vector<ContactHistoryEntry>& history);
  void kick(double half_dt_s);
  void set_kick_gains(double half_dt_s);

  DemParameters parameters_;
  ContactCoefficients law_;
  std::vector<Disk> disks_;
  ContactHistory history_;
  std::vector<ContactRecord> contacts_;
  std::vector<Eigen::Vector2d> predicted_velocity_m_s_;  // dashpot velocities, see step()
  std::vector<ContactHistoryEntry> next_history_;
  std::vector<ContactHistoryEntry> wall_history_;
  std::vector<ContactHistoryEntry> merged_history_;  // storage reused every substep
  NeighbourList neighbours_;
  std::vector<PairConstants> pair_constants_;  // of neighbours_'s pairs, as of build
  long pair_constants_build_ = -1;
  // Per disk, fixed with the disks and the parameters: c_n against a wall, the submerged
  // mass m - rho_f V, and half_dt / m and half_dt / I for the substep length last used.
  std::vector<double> wall_damping_N_s_m_;
  std::vector<double> submerged_mass_kg_;
  std::vector<double> velocity_gain_s_kg_;
  std::vector<double> spin_gain_s_kg_m2_;
  double gains_half_dt_s_ = 0.0;
  double local_damping_ = 0.0;
  double contact_period_s_ = 0.0;
  double time_s_ = 0.0;
};

}  // namespace pf::dem
