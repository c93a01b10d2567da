// Fluid at rest in a periodic box: the set-up of the IMB tests (a D3Q19 cube under BGK, a D2Q9
// square under the default regularized operator).
#pragma once

#include <vector>

#include "engine/lbm/fluid_solver.hpp"
#include "engine/lbm/pipe_fluid_solver.hpp"

namespace pf::imb::testing {

inline lbm::PipeFluidSolver quiescent_periodic_box(int box, double tau, SlabCommunicator& comm = single_rank()) {
  lbm::PipeLatticeParameters lattice;
  lattice.nx = box;
  lattice.boundary = lbm::CrossSectionBoundary::kPeriodic;
  lattice.box_cells = box;
  lbm::CollisionParameters collision;
  collision.op = lbm::CollisionOperator::kBgk;
  collision.tau0 = tau;
  lbm::PipeFluidSolver fluid(lattice, collision, comm);
  const std::size_t cells = fluid.cells();
  std::vector<double> rho(cells, 1.0), zero(cells, 0.0);
  fluid.initialize_equilibrium(rho, zero, zero, zero);
  return fluid;
}

inline lbm::FluidSolver quiescent_periodic_square(int cells, double tau) {
  lbm::CollisionParameters collision;
  collision.tau0 = tau;
  lbm::FluidSolver fluid(cells, cells, collision, lbm::BoundaryY::kPeriodic);
  const std::size_t n = static_cast<std::size_t>(cells) * cells;
  std::vector<double> rho(n, 1.0), zero(n, 0.0);
  fluid.initialize_equilibrium(rho, zero, zero);
  return fluid;
}

}  // namespace pf::imb::testing
