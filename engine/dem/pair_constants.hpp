// What the contact of a listed body pair needs that does not change between two builds of the
// neighbour list (ids, masses and radii are fixed): the id order, the history key, the contact
// distance, the effective mass and radius and the normal dashpot coefficient. The force loop
// reads them instead of recomputing two divisions and a square root per contact per substep;
// shared by the disks and the spheres.
#pragma once

#include <span>
#include <vector>

#include "engine/dem/cell_list.hpp"
#include "engine/dem/contact_force.hpp"
#include "engine/dem/contact_history.hpp"

namespace pf::dem {

struct PairConstants {
  // The body with the smaller id first, so that the geometry and the spring's orientation
  // depend on the ids alone, not on the order the bodies are stored in.
  int first_index = 0;
  int second_index = 0;
  ContactKey key;
  double contact_distance_m = 0.0;    // r1 + r2
  double effective_mass_kg = 0.0;     // m1 m2 / (m1 + m2)
  double effective_radius_m = 0.0;    // r1 r2 / (r1 + r2)
  double normal_damping_N_s_m = 0.0;  // c_n for m_eff (contact_damping_N_s_m)
};

// One entry per pair, in the pairs' order (which is the order the forces are summed in).
template <class Body>
void list_pair_constants(std::span<const Body> bodies, std::span<const IndexPair> pairs,
                         const ContactCoefficients& law, std::vector<PairConstants>& constants);

// c_n of each body against a wall (m_eff = the body's mass).
template <class Body>
std::vector<double> wall_damping_N_s_m(std::span<const Body> bodies,
                                       const ContactCoefficients& law);

}  // namespace pf::dem
