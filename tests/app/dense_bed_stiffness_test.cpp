// The contact stiffness of scenes/dense-bed.yaml against the overlap criterion it was chosen by
// (docs/method.md section 10, "Contact stiffness of a bed"): the largest overlap stays below
// beta = 0.5% of a diameter, half of the 1% that the field allows (and that the issue's
// placement test allows a deposited bed), at the fastest impact the scene can produce.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "app/scene_loader.hpp"
#include "engine/dem/contact_stiffness.hpp"
#include "engine/dem/dem_system.hpp"
#include "engine/sim/simulation.hpp"

namespace pf::app {
namespace {

const std::string kDenseBedScene = std::string(PIPEFLOW_SOURCE_DIR) + "/scenes/dense-bed.yaml";
// beta, of the smaller diameter of a contact, at an impact speed of 2 V: the peak of the
// initial flow over the bed is V D / (D - h_b) for the free section's mean (h_b about 0.4 D)
// times (n + 1) / n = 8/7 for its power law, 1.9 V, and beads are slower than the water.
const dem::BedOverlapCriterion kCriterion;
const double kOverlapBound = kCriterion.overlap_fraction;

double impact_speed_m_s(const sim::SimulationConfig& c) {
  return kCriterion.impact_speed_m_s(c.drive.target_bulk_velocity_m_s);
}

TEST(DenseBedStiffness, SceneStiffnessMeetsTheOverlapCriterion) {
  const sim::SimulationConfig c = load_scene(kDenseBedScene).simulation;
  const double required_N_m = dem::bed_contact_stiffness_N_m(
      c.particles.density_kg_m3, c.lattice.thickness_m, c.drive.target_bulk_velocity_m_s);
  EXPECT_GE(c.particles.contact.normal_stiffness_N_m, required_N_m);
  // Not stiffer than the criterion needs (rounded up by at most 10%): a stiffer bed would pay
  // for substeps that the criterion does not ask for.
  EXPECT_LE(c.particles.contact.normal_stiffness_N_m, 1.1 * required_N_m);
  // The study's ratio k_t / k_n = 1 kept.
  EXPECT_EQ(c.particles.contact.tangential_stiffness_N_m, c.particles.contact.normal_stiffness_N_m);
}

// The design case itself: the smallest bead of the scene strikes the floor head-on at 2 V with
// the scene's contact law, and its deepest overlap (every substep) stays below beta d. Without
// the dashpot (e = 1) the overlap is the harmonic oscillator's v sqrt(m / k) to 1% (the bound
// the criterion puts on the undamped contact, which the scene's k just meets).
TEST(DenseBedStiffness, HeadOnImpactAtTheFastestSpeedStaysBelowTheBound) {
  const sim::SimulationConfig c = load_scene(kDenseBedScene).simulation;
  const double d = c.particles.bed.sizes.min_diameter_m;
  for (const double restitution : {c.particles.contact.restitution, 1.0}) {
    dem::DemParameters p;
    p.contact = c.particles.contact;
    p.contact.restitution = restitution;
    p.gravity_m_s2.setZero();
    dem::Disk disk = dem::make_disk(0, 0.5 * d, c.particles.density_kg_m3, c.lattice.thickness_m);
    disk.position_m = {0.05, 0.5 * d};
    disk.velocity_m_s = {0.0, -impact_speed_m_s(c)};
    dem::DemSystem dem(p, {disk});
    double deepest_m = 0;
    for (int s = 0; s < 200 && dem.disks()[0].velocity_m_s.y() <= 0.0; ++s) {
      dem.step(dem.stable_time_step_s());
      for (const dem::ContactRecord& r : dem.contacts()) deepest_m = std::max(deepest_m, r.overlap_m);
    }
    if (restitution < 1.0) {
      EXPECT_LT(deepest_m / d, kOverlapBound);
      RecordProperty("deepest_overlap_over_d", std::to_string(deepest_m / d));
    } else {
      EXPECT_NEAR(deepest_m,
                  dem::impact_overlap_m(disk.mass_kg, p.contact.normal_stiffness_N_m,
                                        impact_speed_m_s(c)),
                  0.01 * deepest_m);
    }
  }
}

// The scene as it runs: a 0.1 m stretch of its bed (60 beads, the same height), settled under its
// weight and then sheared by the pumped flow for 10 ms, in which the top beads are picked up and
// strike the bed. The deepest overlap of any contact, sampled after every fluid step (about three
// samples per contact, so a peak is seen at no less than 75% of its depth), stays below beta of
// the contact's smaller diameter, in the first step (the settled bed under its weight, the flow
// only starting) and while flowing.
TEST(DenseBedStiffness, FlowingBedOverlapsStayBelowTheBound) {
  sim::SimulationConfig c = load_scene(kDenseBedScene).simulation;
  c.pipe.length_m = 0.1;
  c.particles.count = 60;
  sim::Simulation simulation(c);
  const auto deepest_overlap_fraction = [&] {
    const dem::DemSystem& dem = *simulation.particles();
    double deepest = 0;
    for (const dem::ContactRecord& r : dem.contacts()) {
      double d = 2 * dem.disks()[r.first_index].radius_m;
      if (r.second_index >= 0) d = std::min(d, 2 * dem.disks()[r.second_index].radius_m);
      deepest = std::max(deepest, r.overlap_m / d);
    }
    return deepest;
  };
  simulation.step();
  const double at_rest = deepest_overlap_fraction();
  double flowing = at_rest, fastest_m_s = 0;
  for (int step = 1; step < 1000; ++step) {
    simulation.step();
    flowing = std::max(flowing, deepest_overlap_fraction());
    for (const dem::Disk& disk : simulation.particles()->disks())
      fastest_m_s = std::max(fastest_m_s, disk.velocity_m_s.norm());
  }
  EXPECT_GT(at_rest, 0.0);  // the weight loads the contacts
  EXPECT_LT(at_rest, kOverlapBound);
  EXPECT_LT(flowing, kOverlapBound);
  // The run did shear the bed: some bead moved at a tenth of the bulk velocity or more.
  EXPECT_GT(fastest_m_s, 0.1 * c.drive.target_bulk_velocity_m_s);
  RecordProperty("deepest_overlap_at_rest", std::to_string(at_rest));
  RecordProperty("deepest_overlap_flowing", std::to_string(flowing));
  RecordProperty("fastest_bead_m_s", std::to_string(fastest_m_s));
  std::printf("deepest overlap / d: at rest %.3g, flowing %.3g; fastest bead %.3g m/s\n", at_rest,
              flowing, fastest_m_s);
}

}  // namespace
}  // namespace pf::app
