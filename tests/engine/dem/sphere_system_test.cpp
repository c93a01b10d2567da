// The sphere integrator: bit-identical resume from its checkpointed state, results that do not
// depend on the order of the spheres, the subcycling count and the start-up checks.
#include "engine/dem/sphere_system.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

namespace pf::dem {
namespace {

// 12 spheres of 4-6 mm rained into the bottom of a closed 40 mm pipe (R = 25 mm) with
// friction, e = 0.3, EPSD rolling resistance and random spins: contacts with each other, the
// curved wall and the end walls, sticking and sliding, with rolling springs.
SphereDemParameters settling_parameters() {
  SphereDemParameters p;
  p.domain.length_m = 0.04;
  p.domain.radius_m = 0.025;
  p.domain.axis_yz_m = {0.03, 0.027};
  p.domain.periodic_x = false;
  p.fluid_density_kg_m3 = 0.0;
  p.contact.restitution = 0.3;
  p.contact.rolling_model = RollingResistanceModel::elastic_plastic;
  p.contact.rolling_friction = 0.05;
  return p;
}

std::vector<Sphere> settling_spheres(const SphereDemParameters& p) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Sphere> spheres;
  const PipeDomain& d = p.domain;
  for (int attempt = 0; spheres.size() < 12 && attempt < 100'000; ++attempt) {
    Sphere s = make_sphere(static_cast<int>(spheres.size()) + 1, 0.004 + 0.002 * unit(rng), 2650.0);
    const double y = -d.radius_m + s.radius_m + 0.012 * unit(rng);
    const double z = (d.radius_m - s.radius_m) * (2.0 * unit(rng) - 1.0);
    s.position_m = {s.radius_m + (d.length_m - 2.0 * s.radius_m) * unit(rng), d.axis_yz_m.x() + y,
                    d.axis_yz_m.y() + z};
    if (std::hypot(y, z) > d.radius_m - s.radius_m) continue;
    bool free = true;
    for (const Sphere& other : spheres)
      free = free && (other.position_m - s.position_m).norm() > other.radius_m + s.radius_m;
    if (!free) continue;
    s.velocity_m_s = 0.1 * Eigen::Vector3d(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5);
    s.omega_rad_s = 50.0 * Eigen::Vector3d(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5);
    spheres.push_back(s);
  }
  EXPECT_EQ(spheres.size(), 12u) << "the placement found no room";
  return spheres;
}

void expect_same_bits(const Sphere& a, const Sphere& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.position_m, b.position_m) << "sphere " << a.id;
  EXPECT_EQ(a.velocity_m_s, b.velocity_m_s) << "sphere " << a.id;
  EXPECT_EQ(a.omega_rad_s, b.omega_rad_s) << "sphere " << a.id;
  EXPECT_EQ(a.orientation.coeffs(), b.orientation.coeffs()) << "sphere " << a.id;
  EXPECT_EQ(a.contact_force_N, b.contact_force_N) << "sphere " << a.id;
  EXPECT_EQ(a.contact_torque_N_m, b.contact_torque_N_m) << "sphere " << a.id;
}

// Reference: the uninterrupted run. 2N substeps against N, a restore from the spheres, the
// contact history and the time, then N more: every bit must agree (exact equality).
TEST(SphereSystem, RestoreContinuesBitIdentically) {
  const SphereDemParameters p = settling_parameters();
  const std::vector<Sphere> initial = settling_spheres(p);
  SphereSystem probe(p, initial);
  ASSERT_TRUE(probe.validate().empty());
  const double dt_s = probe.stable_time_step_s();
  constexpr int kHalf = 200'000;  // 70 ms: the spheres have landed and touch

  SphereSystem uninterrupted(p, initial);
  for (int n = 0; n < kHalf; ++n) uninterrupted.step(dt_s);
  const SphereSystem first_half = uninterrupted;  // the checkpoint: a copy of the state
  for (int n = 0; n < kHalf; ++n) uninterrupted.step(dt_s);
  const auto history = first_half.history().entries();
  int pair_contacts = 0, rolling_springs = 0;
  for (const SphereContactHistoryEntry& entry : history) {
    pair_contacts += entry.key.second_id >= 0;
    rolling_springs += entry.rolling_spring_torque_N_m.norm() > 0.0;
  }
  ASSERT_GE(history.size(), 10u) << "the checkpoint must carry contact history";
  ASSERT_GT(pair_contacts, 0);
  ASSERT_GT(rolling_springs, 0);
  std::printf("checkpoint after %d substeps: %zu contacts in the history, %d between spheres\n",
              kHalf, history.size(), pair_contacts);
  SphereSystem resumed = SphereSystem::restore(
      p, std::vector<Sphere>(first_half.spheres().begin(), first_half.spheres().end()),
      std::vector<SphereContactHistoryEntry>(history.begin(), history.end()), first_half.time_s());
  for (int n = 0; n < kHalf; ++n) resumed.step(dt_s);

  EXPECT_EQ(resumed.time_s(), uninterrupted.time_s());
  for (std::size_t i = 0; i < initial.size(); ++i)
    expect_same_bits(resumed.spheres()[i], uninterrupted.spheres()[i]);
  const auto expected = uninterrupted.history().entries();
  const auto got = resumed.history().entries();
  ASSERT_EQ(got.size(), expected.size());
  EXPECT_TRUE(std::equal(got.begin(), got.end(), expected.begin()));
}

// The sum over contacts runs in key order, so storing the spheres in another order (and so
// finding the pairs in another order) must give the same bits for every sphere, by id.
// Reference: the run in id order; exact equality after 200 000 substeps.
TEST(SphereSystem, ResultDoesNotDependOnTheOrderOfTheSpheres) {
  const SphereDemParameters p = settling_parameters();
  const std::vector<Sphere> in_order = settling_spheres(p);
  std::vector<Sphere> shuffled = in_order;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937_64(4));
  ASSERT_NE(shuffled.front().id, in_order.front().id);
  SphereSystem a(p, in_order);
  SphereSystem b(p, shuffled);
  const double dt_s = a.stable_time_step_s();
  ASSERT_EQ(dt_s, b.stable_time_step_s());
  for (int n = 0; n < 200'000; ++n) {
    a.step(dt_s);
    b.step(dt_s);
  }
  std::vector<Sphere> b_by_id(b.spheres().begin(), b.spheres().end());
  std::sort(b_by_id.begin(), b_by_id.end(),
            [](const Sphere& x, const Sphere& y) { return x.id < y.id; });
  for (std::size_t i = 0; i < in_order.size(); ++i) expect_same_bits(a.spheres()[i], b_by_id[i]);
  EXPECT_GT(a.contacts().size(), 10u);
  const auto ha = a.history().entries();
  const auto hb = b.history().entries();
  ASSERT_EQ(ha.size(), hb.size());
  EXPECT_TRUE(std::equal(ha.begin(), ha.end(), hb.begin()));
}

// Subcycling: n = ceil(dt_outer / dt_D) substeps of dt_outer / n (reference: the definition).
// The substep is 1/20 of pi sqrt(m_eff / (3.5 k_t)) for the lightest pair (the tangential
// mode of a sphere, stiffer than the normal one for k_t = k_n).
TEST(SphereSystem, AdvanceSubcyclesAtTheTangentialContactPeriod) {
  SphereDemParameters p;
  p.fluid_density_kg_m3 = 0.0;
  Sphere a = make_sphere(1, 0.005, 2650.0);
  Sphere b = make_sphere(2, 0.005, 2650.0);
  a.position_m = {0.1, 0.0, 0.0};
  b.position_m = {0.2, 0.0, 0.0};
  SphereSystem system(p, {a, b});
  const double m_eff = 0.5 * a.mass_kg;
  const double period =
      std::numbers::pi * std::sqrt(m_eff / (3.5 * p.contact.tangential_stiffness_N_m));
  EXPECT_NEAR(system.smallest_contact_period_s(), period, 1e-15 * period);
  const double dt_outer = 1e-4;
  const int expected = static_cast<int>(std::ceil(dt_outer / (period / 20.0)));
  EXPECT_EQ(system.advance(dt_outer), expected);
  EXPECT_NEAR(system.time_s(), dt_outer, 1e-18);
  // Free fall under gravity over the outer step: v = g t, exactly for Verlet.
  EXPECT_NEAR(system.spheres()[0].velocity_m_s.y(), -9.81 * dt_outer, 1e-15);
}

// The hydrodynamic load held over the substeps: a force F and torque T on a free sphere give
// dv = F dt / m and d(omega) = T dt / I (reference: Newton's laws, to 1e-12 relative).
TEST(SphereSystem, HydrodynamicLoadAccelerates) {
  SphereDemParameters p;
  p.gravity_m_s2.setZero();
  Sphere s = make_sphere(1, 0.005, 2650.0);
  SphereSystem system(p, {s});
  const Eigen::Vector3d force(1e-3, -2e-3, 3e-3), torque(1e-6, 2e-6, -1e-6);
  system.set_hydrodynamic_load(0, force, torque);
  system.advance(1e-3);
  const Sphere& after = system.spheres()[0];
  EXPECT_LE((after.velocity_m_s - force * 1e-3 / s.mass_kg).norm(),
            1e-12 * (force * 1e-3 / s.mass_kg).norm());
  EXPECT_LE((after.omega_rad_s - torque * 1e-3 / s.inertia_kg_m2).norm(),
            1e-12 * (torque * 1e-3 / s.inertia_kg_m2).norm());
  // The orientation turned by |omega| dt / 2 on average over the ramp.
  EXPECT_NEAR(Eigen::AngleAxisd(after.orientation).angle(),
              0.5 * (torque * 1e-3 / s.inertia_kg_m2).norm() * 1e-3, 1e-12);
  system.clear_hydrodynamic_loads();
  EXPECT_EQ(system.spheres()[0].hydro_force_N, Eigen::Vector3d::Zero());
}

// As for disks (Validation.APeriodShorterThanTwoDiametersIsReported): a periodic pipe must be
// longer than two diameters of its largest sphere, or minimum-image contacts miss an image.
TEST(SphereSystem, APeriodShorterThanTwoDiametersIsReported) {
  SphereDemParameters p;
  Sphere sphere = make_sphere(1, 0.005, 2650.0);
  sphere.position_m = {0.01, 0.0, 0.0};
  const auto problems_at = [&](double length_m) {
    p.domain.length_m = length_m;
    return SphereSystem(p, {sphere}).validate();
  };
  const std::vector<std::string> short_pipe = problems_at(0.02);
  ASSERT_EQ(short_pipe.size(), 1u);
  EXPECT_NE(short_pipe[0].find("not longer than two diameters of its largest sphere"),
            std::string::npos);
  EXPECT_TRUE(problems_at(0.0201).empty());
}

// Start-up checks: a sphere through the wall, overlapping spheres, a duplicate id and a
// sphere beyond an end wall each give their own message.
TEST(SphereSystem, ValidateNamesEveryProblem) {
  SphereDemParameters p = settling_parameters();
  std::vector<Sphere> spheres(4, make_sphere(1, 0.005, 2650.0));
  const Eigen::Vector3d axis(0.0, p.domain.axis_yz_m.x(), p.domain.axis_yz_m.y());
  spheres[0].position_m = axis + Eigen::Vector3d(0.03, 0.024, 0.0);  // cuts the pipe wall
  spheres[1].id = 2;
  spheres[1].position_m = axis + Eigen::Vector3d(0.02, 0.0, 0.0);
  spheres[2].id = 2;                                                // duplicate id
  spheres[2].position_m = axis + Eigen::Vector3d(0.025, 0.0, 0.0);  // overlaps sphere 2
  spheres[3].id = 4;
  spheres[3].position_m = axis + Eigen::Vector3d(0.038, 0.0, 0.0);  // cuts the end wall
  const std::vector<std::string> problems = SphereSystem(p, spheres).validate();
  const auto mentions = [&](const std::string& text) {
    return std::count_if(problems.begin(), problems.end(), [&](const std::string& problem) {
      return problem.find(text) != std::string::npos;
    });
  };
  EXPECT_EQ(mentions("cuts the pipe wall"), 1);
  EXPECT_EQ(mentions("overlap by"), 1);
  EXPECT_EQ(mentions("unique"), 1);
  EXPECT_EQ(mentions("cuts an end wall"), 1);
  EXPECT_EQ(problems.size(), 4u);
}

}  // namespace
}  // namespace pf::dem
