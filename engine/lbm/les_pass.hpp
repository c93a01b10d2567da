// The LES relaxation in a pass of its own (docs/method.md section 3), as the
// 2D kernel does it (fluid_solver.cpp; the 3D kernel, whose collision loop is
// SIMD, fuses the LES into it): a row's cells are collided in runs of at most
// kLesChunk, each run first computing every cell's (tau*, 1/tau*) in a short
// loop and then colliding the same cells with them. Fused into the collision,
// the chain rho -> Pi -> two square roots -> 1/tau* holds up every population
// of the cell, and the loop runs at that chain's latency; alone, the loop is
// short enough for the core (or the vector unit) to overlap many cells.
#pragma once

namespace pf::lbm {

// Cells per run: its (tau*, omega) buffers and the populations it read stay
// in L1 for the collision that follows.
inline constexpr int kLesChunk = 256;

}  // namespace pf::lbm
