// The vertical mid-plane through the 3D pipe's axis as a 2D field: what the
// films draw of a 3D run (docs/method.md section 9).
#pragma once

#include "engine/lbm/fluid_solver.hpp"
#include "engine/lbm/pipe_fluid_solver.hpp"

namespace pf::lbm {

// The plane z = axis of `fields` (any number of x-planes of solver's cross-section,
// index as PipeLattice::index: a slab's or the whole pipe's) as nx x (n - 2) cells (index j * nx + x; row
// j is lattice row j + 1, so the rows span the circle's ceil(D) cells between
// the solid layers): u_x, u_y (vertical) and rho. With n even the axis lies
// between two layers of cells, and the plane is their mean over the fluid ones.
void axial_mid_plane(const PipeFluidSolver& solver, const PipeMacroscopic& fields,
                     MacroscopicFields& plane);

// The cross-section at plane x of `fields` (all of a pipe's x-planes): the speed |u| on its
// (n - 2) x (n - 2) cells between the solid layers, index row * (n - 2) + column (row j - 1 of
// the lattice upwards, column k - 1 across), NaN where the cell lies outside the wall.
void pipe_cross_section(const PipeFluidSolver& solver, const PipeMacroscopic& fields, int x,
                        std::vector<double>& speed);

}  // namespace pf::lbm
