// Per-pair contact constants, computed once per neighbour-list build.
#include "engine/dem/pair_constants.hpp"

#include "engine/dem/disk.hpp"
#include "engine/dem/sphere.hpp"

namespace pf::dem {

template <class Body>
void list_pair_constants(std::span<const Body> bodies, std::span<const IndexPair> pairs,
                         const ContactCoefficients& law, std::vector<PairConstants>& constants) {
  constants.clear();
  constants.reserve(pairs.size());
  for (const IndexPair& pair : pairs) {
    const bool in_order = bodies[pair.first].id <= bodies[pair.second].id;
    PairConstants c;
    c.first_index = in_order ? pair.first : pair.second;
    c.second_index = in_order ? pair.second : pair.first;
    const Body& first = bodies[c.first_index];
    const Body& second = bodies[c.second_index];
    c.key = disk_pair_key(first.id, second.id);
    c.contact_distance_m = first.radius_m + second.radius_m;
    c.effective_mass_kg = first.mass_kg * second.mass_kg / (first.mass_kg + second.mass_kg);
    c.effective_radius_m = first.radius_m * second.radius_m / (first.radius_m + second.radius_m);
    c.normal_damping_N_s_m = contact_damping_N_s_m(law, c.effective_mass_kg);
    constants.push_back(c);
  }
}

template <class Body>
std::vector<double> wall_damping_N_s_m(std::span<const Body> bodies,
                                       const ContactCoefficients& law) {
  std::vector<double> damping;
  damping.reserve(bodies.size());
  for (const Body& body : bodies) damping.push_back(contact_damping_N_s_m(law, body.mass_kg));
  return damping;
}

template void list_pair_constants<Disk>(std::span<const Disk>, std::span<const IndexPair>,
                                        const ContactCoefficients&, std::vector<PairConstants>&);
template void list_pair_constants<Sphere>(std::span<const Sphere>, std::span<const IndexPair>,
                                          const ContactCoefficients&, std::vector<PairConstants>&);
template std::vector<double> wall_damping_N_s_m<Disk>(std::span<const Disk>,
                                                      const ContactCoefficients&);
template std::vector<double> wall_damping_N_s_m<Sphere>(std::span<const Sphere>,
                                                        const ContactCoefficients&);

}  // namespace pf::dem
