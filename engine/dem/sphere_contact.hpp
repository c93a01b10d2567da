// One sphere contact evaluated: geometry and relative motion at the contact point into forces,
// torques and the updated vector springs (the same code for sphere-sphere and sphere-wall).
#pragma once

#include <Eigen/Core>

#include "engine/dem/contact_force.hpp"

namespace pf::dem {

// The rigid-body motion of one side of a contact. A wall is all zeros.
struct SphereContactBody {
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_rad_s = Eigen::Vector3d::Zero();
  double radius_m = 0.0;  // centre to contact point
  // Velocity at the force's time level, for the dashpot only (as in the 2D ContactBody).
  Eigen::Vector3d dashpot_velocity_m_s = Eigen::Vector3d::Zero();
};

struct SphereContactGeometry {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  // unit, from the first body to the second
  double overlap_m = 0.0;                             // delta > 0
  double effective_mass_kg = 0.0;   // m1 m2 / (m1 + m2); m of the sphere for a wall
  double effective_radius_m = 0.0;  // r1 r2 / (r1 + r2); r of the sphere for a wall
};

struct SphereContactSprings {
  Eigen::Vector3d tangential_spring_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d rolling_spring_torque_N_m = Eigen::Vector3d::Zero();
};

struct SphereContactOutcome {
  Eigen::Vector3d force_on_second_N = Eigen::Vector3d::Zero();  // the first gets the opposite
  Eigen::Vector3d torque_on_first_N_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_on_second_N_m = Eigen::Vector3d::Zero();
  double normal_force_N = 0.0;
  Eigen::Vector3d tangential_force_N = Eigen::Vector3d::Zero();  // on the second body
  SphereContactSprings springs;
  bool sliding = false;
};

// A spring stored in last substep's tangent plane, turned into the plane normal to `normal`:
// its normal component removed and the rest rescaled to the old length, so that a contact that
// rolls or whose pair rotates keeps its stored elastic energy (Luding 2008, Granular Matter
// 10:235, eq. 17; the LIGGGHTS/LAMMPS "history rotation"). Zero stays zero, and a spring
// parallel to the normal (the tangent plane turned by 90 degrees in one substep) is dropped.
Eigen::Vector3d rotate_into_tangent_plane(const Eigen::Vector3d& spring,
                                          const Eigen::Vector3d& normal);

// The contact point of the first body lies at r1 n from its centre, the second's at -r2 n.
// The second moves relative to the first at v_rel = v2 - v1 - (w1 r1 + w2 r2) x n; its
// tangential part grows the rotated tangential spring by v_t dt and the overlap rate is
// -v_rel . n (from the dashpot velocities). Torques about each centre: -r1 n x F_t on the
// first and -r2 n x F_t on the second (F_t on the second), plus the rolling torque M_r on the
// first and -M_r on the second, M_r driven by the rolling part of w1 - w2.
// new_contact (no stored springs): weights the dashpot for the part of the step in contact.
SphereContactOutcome evaluate_sphere_contact(const ContactCoefficients& law,
                                             const SphereContactBody& first,
                                             const SphereContactBody& second,
                                             const SphereContactGeometry& geometry,
                                             const SphereContactSprings& previous, double dt_s,
                                             bool new_contact = false);
// The same with c_n given (contact_damping_N_s_m of geometry.effective_mass_kg).
SphereContactOutcome evaluate_sphere_contact(
    const ContactCoefficients& law, double normal_damping_N_s_m, const SphereContactBody& first,
    const SphereContactBody& second, const SphereContactGeometry& geometry,
    const SphereContactSprings& previous, double dt_s, bool new_contact);

}  // namespace pf::dem
