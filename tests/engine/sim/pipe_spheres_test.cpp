// Spheres in the 3D pipe's time loop (engine/sim/pipe_simulation.hpp,
// pipe_spheres.hpp): the DEM domain is the lattice's pipe; a sphere at rest on
// the bottom of still water stays there, its buoyant weight carried by the
// wall contact; in a pumped pipe a sphere on the bottom is carried
// downstream, and the drag on a held sphere grows with the flow as Oseen's;
// the run is the same bits on 1 and 2 ranks and on 1 and 2 threads; bad
// spheres are refused with one message per problem.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "engine/imb/sphere_cell_volume.hpp"
#include "engine/sim/pipe_simulation.hpp"
#include "engine/sim/pipe_spheres.hpp"
#include "tests/engine/lbm/thread_ring_communicator.hpp"

namespace pf::sim {
namespace {

constexpr double kDx = 1e-3;
constexpr double kDiameter = 0.006;  // 6 cells
constexpr double kViscosity = 1e-4;  // nu_lattice = 0.1 at dt = 1 ms: tau0 = 0.8

// 16 cells across, 24 along, one 6 mm glass sphere on the bottom at x = 12 mm
// (on the cut between two ranks' slabs). bulk 0: still water, no pump.
SimulationConfig sphere_pipe(double bulk_m_s) {
  SimulationConfig c;
  c.geometry = Geometry::kPipe3d;
  c.pipe.length_m = 0.024;
  c.pipe.diameter_m = 0.016;
  c.lattice.dx_m = kDx;
  c.lattice.dt_s = 1e-3;
  c.fluid.viscosity_m2_s = kViscosity;
  c.fluid.smagorinsky_constant = 0;
  c.fluid.wall_model = lbm::WallModel::kNone;
  c.initial_flow.velocity_m_s = bulk_m_s;
  c.initial_flow.velocity_is_bulk = true;
  c.initial_flow.perturbation = 0;
  if (bulk_m_s > 0) {
    c.drive.mode = lbm::DriveMode::kBulkVelocity;
    c.drive.target_bulk_velocity_m_s = bulk_m_s;
    c.drive.response_time_s = 0.05;
  }
  c.particles.layout = ParticleLayout::kBedRow;
  c.particles.count = 1;
  c.particles.diameter_m = kDiameter;
  c.particles.density_kg_m3 = 2650;
  c.particles.first_x_m = 0.012;
  return c;
}

TEST(PipeSpheres, DemDomainIsTheLatticePipeAndTheRowRestsOnItsBottom) {
  SimulationConfig c = sphere_pipe(0);
  c.particles.count = 2;
  c.particles.first_x_m = 0.005;
  PipeSimulation s(c);
  const dem::PipeDomain& domain = s.spheres()->parameters().domain;
  const lbm::PipeCrossSection& section = s.fluid().cross_section();
  EXPECT_DOUBLE_EQ(domain.axis_yz_m.x(), section.centre * kDx);
  EXPECT_DOUBLE_EQ(domain.axis_yz_m.y(), section.centre * kDx);
  EXPECT_DOUBLE_EQ(domain.radius_m, section.radius * kDx);
  EXPECT_DOUBLE_EQ(domain.length_m, s.fluid().slab().global_planes * kDx);
  ASSERT_EQ(s.spheres()->spheres().size(), 2u);
  const double r = 0.5 * kDiameter;
  for (const dem::Sphere& sphere : s.spheres()->spheres()) {
    EXPECT_NEAR(sphere.position_m.y(), domain.axis_yz_m.x() - domain.radius_m + r, 1e-15);
    EXPECT_DOUBLE_EQ(sphere.position_m.z(), domain.axis_yz_m.y());
  }
  // gap_radii = 1: pitch 3 r, as the 2D row.
  EXPECT_NEAR(s.spheres()->spheres()[1].position_m.x() - s.spheres()->spheres()[0].position_m.x(),
              3 * r, 1e-15);
}

TEST(PipeSpheres, ExplicitSpheresAreMeasuredFromThePipeBottomAndTheMidPlane) {
  SimulationConfig c = sphere_pipe(0);
  c.particles.layout = ParticleLayout::kExplicit;
  c.particles.disks = {{0.01, 0.008, kDiameter, 0.01, 0.0, 0.002}};
  PipeSimulation s(c);
  const dem::Sphere& sphere = s.spheres()->spheres()[0];
  EXPECT_NEAR(sphere.position_m.y(), pipe_bottom_y_m(c) + 0.008, 1e-15);
  EXPECT_NEAR(sphere.position_m.z(), pipe_dem_domain(c).axis_yz_m.y() + 0.002, 1e-15);
  EXPECT_EQ(sphere.velocity_m_s.x(), 0.01);
}

TEST(PipeSpheres, BadSpheresAreRefusedWithOneMessageEach) {
  SimulationConfig c = sphere_pipe(0);
  c.particles.layout = ParticleLayout::kExplicit;
  c.particles.disks = {{0.01, 0.001, kDiameter, 0, 0}};  // through the wall
  EXPECT_FALSE(validate_spheres(c).empty());
  EXPECT_THROW(PipeSimulation{c}, std::invalid_argument);
  SimulationConfig bed = sphere_pipe(0);
  bed.particles.layout = ParticleLayout::kBed;
  bed.pipe.ends = PipeEnds::kWalls;
  EXPECT_EQ(validate_spheres(bed).size(), 2u);  // the 2D-only layout and the end walls
  SimulationConfig lagged = sphere_pipe(0);
  lagged.coupling.remap_distance = 0.05;
  ASSERT_EQ(validate_spheres(lagged).size(), 1u);
  EXPECT_NE(validate_spheres(lagged)[0].find("coupling.remap_distance_cells"), std::string::npos);
  SimulationConfig row = sphere_pipe(0);
  row.particles.count = 10;  // needs 0.012 + 9 x 9 mm
  const auto problems = validate_spheres(row);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("the row needs"), std::string::npos);
  EXPECT_TRUE(validate_spheres(sphere_pipe(0)).empty());
}

// Still water: the sphere's buoyant weight (rho_s - rho_f) V g is carried by
// the wall contact (reference: statics; tolerance 1% for the spring's last
// damped ringing), and the sphere stays at rest: its speed after 0.2 s is
// below 1e-3 of the Stokes speed it would fall at if free, (rho_s - rho_f) g
// d^2 / (18 mu) = 0.32 m/s, and it has moved less than 1e-3 d.
TEST(PipeSpheres, SphereAtRestOnTheBottomOfStillWaterStaysThere) {
  const SimulationConfig c = sphere_pipe(0);
  PipeSimulation s(c);
  const Eigen::Vector3d start = s.spheres()->spheres()[0].position_m;
  for (int k = 0; k < 200; ++k) s.step();
  const dem::Sphere& sphere = s.spheres()->spheres()[0];
  const double stokes = 1650 * 9.81 * kDiameter * kDiameter / (18 * 1000 * kViscosity);
  const double buoyant_weight = 1650 * 9.81 * std::numbers::pi / 6 * std::pow(kDiameter, 3);
  std::printf("resting sphere: speed %.3g m/s, moved %.3g m, contact / buoyant weight %.6f\n",
              sphere.velocity_m_s.norm(), (sphere.position_m - start).norm(),
              sphere.contact_force_N.y() / buoyant_weight);
  EXPECT_LT(sphere.velocity_m_s.norm(), 1e-3 * stokes);
  EXPECT_LT((sphere.position_m - start).norm(), 1e-3 * kDiameter);
  EXPECT_NEAR(sphere.contact_force_N.y() / buoyant_weight, 1.0, 0.01);
  EXPECT_GT(s.dem_substeps(), 1);
  EXPECT_GT(s.timers().seconds(Phase::kDem), 0.0);
  EXPECT_GT(s.timers().seconds(Phase::kMapParticles), 0.0);
  EXPECT_GT(s.timers().seconds(Phase::kCoupling), 0.0);
}

// A pumped pipe carries the sphere downstream (reference: the drag on a body
// in a flow points downstream; the sphere rolls, nothing holds it).
TEST(PipeSpheres, PumpedPipeCarriesTheSphereDownstream) {
  PipeSimulation s(sphere_pipe(0.02));
  const double x0 = s.spheres()->spheres()[0].position_m.x();
  for (int k = 0; k < 150; ++k) s.step();
  const dem::Sphere& sphere = s.spheres()->spheres()[0];
  EXPECT_GT(sphere.velocity_m_s.x(), 0.0);
  EXPECT_GT(sphere.position_m.x(), x0);
  EXPECT_GT(s.units().force_to_si(s.last_loads()[0].force[0]), 0.0);
  std::printf("carried sphere: v_x %.4g m/s after 0.15 s, moved %.4g m\n", sphere.velocity_m_s.x(),
              sphere.position_m.x() - x0);
}

// The mean drag on a held sphere over steps 100-150 at two bulk velocities.
double held_sphere_drag(double bulk_m_s) {
  SimulationConfig c = sphere_pipe(bulk_m_s);
  c.particles.fixed = true;
  PipeSimulation s(c);
  double sum = 0;
  for (int k = 0; k < 150; ++k) {
    s.step();
    if (k >= 100) sum += s.units().force_to_si(s.last_loads()[0].force[0]);
  }
  return sum / 50;
}

// Doubling the flow doubles the drag in creeping flow and a little more with
// inertia: Oseen's C_D = 24/Re (1 + 3/16 Re) at the sphere's Re = U d / nu of
// 0.6 and 1.2 (the bulk velocity) gives a ratio of 2.2; the wall and the
// sheared approach flow change both drags alike. Tolerance: between the
// Stokes 2 (less is a drag that does not grow linearly) and 2.5.
TEST(PipeSpheres, DragOnAHeldSphereGrowsWithTheFlow) {
  const double slow = held_sphere_drag(0.01), fast = held_sphere_drag(0.02);
  EXPECT_GT(slow, 0.0);
  const double ratio = fast / slow;
  std::printf("held sphere drag: %.4g N at 0.01 m/s, %.4g N at 0.02 m/s, ratio %.4f\n", slow,
              fast, ratio);
  EXPECT_GT(ratio, 2.0);
  EXPECT_LT(ratio, 2.5);
}

struct SphereOutcome {
  std::vector<double> state;  // position, velocity, omega, loads
  double bulk = 0;
  double bead_top = 0;  // the fluid's u_x at the sphere's top (sample())
};

SphereOutcome pumped_run(SlabCommunicator& comm,
                         lbm::PopulationPrecision precision = lbm::PopulationPrecision::kFloat64) {
  SimulationConfig c = sphere_pipe(0.02);
  c.fluid.precision = precision;
  PipeSimulation s(c, comm);
  const Eigen::Vector3d start = s.spheres()->spheres()[0].position_m;
  for (int k = 0; k < 30; ++k) s.step();
  SphereOutcome out;
  const dem::Sphere& sphere = s.spheres()->spheres()[0];
  for (int a = 0; a < 3; ++a)
    out.state.insert(out.state.end(), {sphere.position_m[a] - start[a], sphere.velocity_m_s[a],
                                       sphere.omega_rad_s[a], s.last_loads()[0].force[a],
                                       s.last_loads()[0].torque[a]});
  out.bulk = s.last_bulk_velocity();
  out.bead_top = s.sample().fluid_vx_at_bead_top_m_s;
  return out;
}

void expect_same(const SphereOutcome& a, const SphereOutcome& b) {
  ASSERT_EQ(a.state.size(), b.state.size());
  for (std::size_t i = 0; i < a.state.size(); ++i) EXPECT_EQ(a.state[i], b.state[i]) << i;
  EXPECT_EQ(a.bulk, b.bulk);
  EXPECT_EQ(a.bead_top, b.bead_top);
}

// Reference: the one-rank, one-thread run; tolerance zero. Under either storage precision.
TEST(PipeSpheres, SameBitsOnOneAndTwoRanksAndThreads) {
  const int before = omp_get_max_threads();
  for (const lbm::PopulationPrecision precision :
       {lbm::PopulationPrecision::kFloat64, lbm::PopulationPrecision::kFloat32}) {
    SCOPED_TRACE(lbm::precision_name(precision));
    omp_set_num_threads(1);
    const SphereOutcome one = pumped_run(single_rank(), precision);
    omp_set_num_threads(2);
    expect_same(one, pumped_run(single_rank(), precision));
    SphereOutcome two_ranks;
    testing::run_on_thread_ring(2, [&](SlabCommunicator& comm) {
      omp_set_num_threads(1);
      const SphereOutcome o = pumped_run(comm, precision);
      if (comm.is_first()) two_ranks = o;
    });
    expect_same(one, two_ranks);
  }
  omp_set_num_threads(before);
}

// Float32 storage (f_i - w_i in single precision, float64 arithmetic) under
// the spheres' coupling, which reads each covered cell widened and writes its
// blend rounded once. Reference: the float64 run. Tolerance, derived: at
// u = 0.02 (lattice) every |f_i - w_i| is below 1e-2, so one rounding changes
// a population by at most 2^-24 * 1e-2 = 6e-10, and 30 steps by at most
// 2e-8, a relative 2e-6 of the populations' deviations that carry the drag
// and the flow; 1e-5 of each quantity's own size is 5 times that bound
// (measured on the EPYC: at most 6e-8, the force). A
// coupling that mixed the stored f_i - w_i with f_i, or lost the rounding's
// shift, is off by the weights (order 0.1), O(1) of every load.
TEST(PipeSpheres, Float32StorageMovesTheSphereAsFloat64Does) {
  const SphereOutcome f64 = pumped_run(single_rank());
  const SphereOutcome f32 = pumped_run(single_rank(), lbm::PopulationPrecision::kFloat32);
  ASSERT_EQ(f64.state.size(), f32.state.size());
  const char* names[] = {"displacement", "velocity", "omega", "force", "torque"};
  bool any_bit_differs = false;
  for (std::size_t q = 0; q < 5; ++q) {
    double size = 0, difference = 0;
    for (int a = 0; a < 3; ++a) {
      size = std::max(size, std::abs(f64.state[5 * a + q]));
      difference = std::max(difference, std::abs(f32.state[5 * a + q] - f64.state[5 * a + q]));
      any_bit_differs = any_bit_differs || f32.state[5 * a + q] != f64.state[5 * a + q];
    }
    std::printf("float32 - float64, %s: %.3g of %.3g\n", names[q], difference, size);
    EXPECT_GT(size, 0.0) << names[q];
    EXPECT_LE(difference, 1e-5 * size) << names[q];
  }
  EXPECT_NEAR(f32.bulk, f64.bulk, 1e-5 * std::abs(f64.bulk));
  EXPECT_NEAR(f32.bead_top, f64.bead_top, 1e-5 * std::abs(f64.bead_top));
  EXPECT_TRUE(any_bit_differs) << "the float32 run stored float64";
}

}  // namespace
}  // namespace pf::sim

namespace pf::sim {
namespace {

// 3D saltation (docs/method.md section 7): a sphere saltates when its lowest
// point is more than h_s = 0.1 d above the pipe's lowest point. Reference: the
// criterion itself; a sphere resting on the bottom (lift 0) does not, one with
// its lowest point 0.05 d up does not, one 0.2 d up does, at t = 0.
TEST(PipeSpheres, SaltationIsMeasuredFromThePipeBottom) {
  SimulationConfig c = sphere_pipe(0);
  c.particles.layout = ParticleLayout::kExplicit;
  const double r = 0.5 * kDiameter;
  c.particles.disks = {{0.004, r, kDiameter, 0, 0}, {0.012, r + 0.05 * kDiameter, kDiameter, 0, 0},
                       {0.020, r + 0.2 * kDiameter, kDiameter, 0, 0}};
  PipeSimulation s(c);
  const auto spheres = s.spheres()->spheres();
  EXPECT_NEAR(s.saltation().lift_m(spheres[0]), 0.0, 1e-15);
  EXPECT_FALSE(s.saltation().saltating_now(spheres[0]));
  EXPECT_FALSE(s.saltation().saltating_now(spheres[1]));
  EXPECT_TRUE(s.saltation().saltating_now(spheres[2]));
  s.step();
  const auto& records = s.saltation().records();
  ASSERT_EQ(records.size(), 3u);
  EXPECT_FALSE(records[0].saltated);
  EXPECT_FALSE(records[1].saltated);
  EXPECT_TRUE(records[2].saltated);
  EXPECT_EQ(records[2].order, 1);
  EXPECT_EQ(records[2].first_saltation_time_s, 0.0);
  EXPECT_NEAR(records[2].max_lift_m, 0.2 * kDiameter, 1e-12);
  EXPECT_EQ(s.saltation().saltation_count(), 1);
}

}  // namespace
}  // namespace pf::sim

namespace pf::sim {
namespace {

// The feed layout (docs/method.md section 6): beads spaced as fed, evenly over
// the period, the count the period over the spacing, rounded. Reference: that
// rule; 24 mm over 7 mm is 3.43, so 3 beads 8 mm apart (surface gap 2 mm), on
// the pipe bottom as a bed_row, at the same axial positions as the 2D row.
TEST(PipeSpheres, FeedLayoutSpacesTheBeadsEvenlyOverThePeriod) {
  SimulationConfig c = sphere_pipe(0);
  c.particles.layout = ParticleLayout::kFeed;
  c.particles.feed_spacing_m = 0.007;
  c.particles.first_x_m = 0.004;
  EXPECT_EQ(feed_count(c), 3);
  const std::vector<dem::Sphere> spheres = initial_spheres(c);
  ASSERT_EQ(spheres.size(), 3u);
  const std::vector<dem::Disk> disks = initial_disks(c);
  ASSERT_EQ(disks.size(), 3u);
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    EXPECT_NEAR(spheres[k].position_m.x(), 0.004 + 0.008 * k, 1e-15);
    EXPECT_EQ(spheres[k].position_m.x(), disks[k].position_m.x());
    EXPECT_NEAR(spheres[k].position_m.y(), pipe_bottom_y_m(c) + 0.5 * kDiameter, 1e-15);
  }
  EXPECT_TRUE(validate_spheres(c).empty());
  c.particles.feed_spacing_m = 0.005;  // 5 beads 4.8 mm apart: closer than 6 mm
  ASSERT_EQ(validate_spheres(c).size(), 1u);
  EXPECT_NE(validate_spheres(c)[0].find("closer than their diameter"), std::string::npos);
  c.particles.feed_spacing_m = 0.007;
  c.particles.first_x_m = 0.007;  // the last bead's far edge at 0.007 + 0.016 + 0.003 > 0.024
  ASSERT_EQ(validate_spheres(c).size(), 1u);
  EXPECT_NE(validate_spheres(c)[0].find("lower first_x_m"), std::string::npos);
}

// The moments of the populations as they are (macroscopic() gives them streamed, as the next
// collision sees them).
lbm::PipeMacroscopic initial_fields(const PipeSimulation& s) {
  using L = lbm::D3Q19;
  const lbm::PipeLattice& lattice = s.fluid().current();
  lbm::PipeMacroscopic m;
  for (std::vector<double>* field : {&m.rho, &m.ux, &m.uy, &m.uz}) field->assign(lattice.cells(), 0.0);
  for (std::size_t c = 0; c < lattice.cells(); ++c) {
    double rho = 0, momentum[3] = {0, 0, 0};
    for (int i = 0; i < L::kQ; ++i) {
      const double f = lattice.direction(i)[c];
      rho += f;
      for (int a = 0; a < 3; ++a) momentum[a] += f * L::kC[i][a];
    }
    if (rho == 0.0) continue;
    m.rho[c] = rho;
    m.ux[c] = momentum[0] / rho;
    m.uy[c] = momentum[1] / rho;
    m.uz[c] = momentum[2] / rho;
  }
  return m;
}

// The fluid inside the spheres at the start (initial_flow.inside_particles, as
// in 2D): u = (1 - eps) u_profile + eps u_sphere in every covered cell. In still
// water a sphere moving at v gives each covered cell eps v: the fully covered
// cell at its centre v, every cell at most v, the uncovered ones 0, and
// sum(u_x) / v = sum(eps) is the sphere's volume in cells (reference: that
// definition; tolerance 1e-12 relative per cell for the equilibrium's moments'
// round-off, and 1e-6 on the sum, the accuracy of the fractions' sum in
// sphere_cell_volume_test). With `profile` the water inside stays at rest.
TEST(PipeSpheres, FluidInsideASphereStartsWithItsVelocity) {
  SimulationConfig c = sphere_pipe(0);
  c.particles.layout = ParticleLayout::kExplicit;
  const double v = 0.01;
  c.particles.disks = {{0.012, 0.008, kDiameter, v, 0.0, 0.001, -0.5 * v}};
  PipeSimulation s(c);
  const double v_lattice = s.units().velocity_to_lattice(v);
  const lbm::PipeMacroscopic m = initial_fields(s);
  double covered = 0;
  std::size_t cells = 0;
  for (std::size_t k = 0; k < m.ux.size(); ++k) {
    if (std::abs(m.ux[k]) < 1e-15) continue;  // the equilibrium's round-off on water at rest
    ++cells;
    covered += m.ux[k] / v_lattice;
    EXPECT_NEAR(m.uz[k], -0.5 * m.ux[k], 1e-12 * v_lattice);
    EXPECT_LE(m.ux[k], v_lattice * (1 + 1e-12));
  }
  const Eigen::Vector3d centre = s.spheres()->spheres()[0].position_m / kDx;
  const std::size_t centre_cell = s.fluid().index(
      static_cast<int>(centre.x()), static_cast<int>(centre.y()), static_cast<int>(centre.z()));
  EXPECT_NEAR(m.ux[centre_cell], v_lattice, 1e-12 * v_lattice);
  const double volume = std::numbers::pi / 6 * std::pow(kDiameter / kDx, 3);
  std::printf("fluid inside a moving sphere: %zu covered cells, sum eps %.9f, volume %.9f\n",
              cells, covered, volume);
  EXPECT_NEAR(covered, volume, 1e-6 * volume);
  c.initial_flow.fluid_inside_particles = FluidInsideParticles::kProfile;
  PipeSimulation at_rest(c);
  const lbm::PipeMacroscopic still = initial_fields(at_rest);
  EXPECT_TRUE(std::all_of(still.ux.begin(), still.ux.end(),
                          [](double u) { return std::abs(u) < 1e-15; }));
}

}  // namespace
}  // namespace pf::sim

namespace pf::sim {
namespace {

// flow.csv's fluid_vx_at_bead_top_m_s in 3D, as 2D's: the mean u_x along the
// pipe in the row of cells at height d above the pipe's lowest point on the
// vertical mid-plane (the two columns either side of it), over the cells the
// sphere does not touch. Reference: that mean computed here from the fields and
// the sphere-cell fractions; tolerance 1e-12 relative (the order of the sums).
TEST(PipeSpheres, FluidAtTheBeadTopIsTheMidPlaneRowOverUncoveredCells) {
  SimulationConfig c = sphere_pipe(0.02);
  c.particles.fixed = true;
  PipeSimulation s(c);
  for (int k = 0; k < 20; ++k) s.step();
  const FlowSample sample = s.sample();
  const lbm::PipeMacroscopic& m = s.macroscopic();
  const dem::Sphere& sphere = s.spheres()->spheres()[0];
  const Eigen::Vector3d centre = sphere.position_m / kDx;
  const double r = sphere.radius_m / kDx;
  const int j = static_cast<int>((pipe_bottom_y_m(c) + kDiameter) / kDx);
  const int n = s.fluid().n();  // 18: the mid-plane runs between columns 8 and 9
  double sum = 0;
  int cells = 0;
  for (int x = 0; x < s.fluid().nx(); ++x)
    for (int k : {n / 2 - 1, n / 2}) {
      if (imb::sphere_cell_fraction(x - centre.x(), j - centre.y(), k - centre.z(), r) > 0) continue;
      sum += m.ux[s.fluid().index(x, j, k)];
      ++cells;
    }
  const double expected = s.units().velocity_to_si(sum / cells);
  std::printf("fluid at the bead top: %.6g m/s over %d cells (bulk %.4g m/s)\n",
              sample.fluid_vx_at_bead_top_m_s, cells, sample.bulk_velocity_m_s);
  EXPECT_EQ(n, 18);
  EXPECT_LT(cells, 2 * s.fluid().nx());  // the sphere's top reaches into the row
  EXPECT_GT(expected, 0.0);
  EXPECT_NEAR(sample.fluid_vx_at_bead_top_m_s, expected, 1e-12 * expected);
  SimulationConfig water = c;
  water.particles.count = 0;
  PipeSimulation without(water);
  EXPECT_EQ(without.sample().fluid_vx_at_bead_top_m_s, 0.0);
}

}  // namespace
}  // namespace pf::sim
