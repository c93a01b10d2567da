// The LES relaxation in a pass of its own (docs/method.md section 3), as the
// 2D kernel (fluid_solver.cpp, its own loop over runs of kLesChunk cells) and
// the 3D kernel (pipe_fluid_solver.cpp, in_les_runs) do it: a row's cells are
// collided in runs of at most
// kLesChunk, each run first computing every cell's (tau*, 1/tau*) in a short
// loop and then colliding the same cells with them. Fused into the collision,
// the chain rho -> Pi -> two square roots -> 1/tau* holds up every population
// of the cell, and the loop runs at that chain's latency; alone, the loop is
// short enough for the core (or the vector unit) to overlap many cells.
#pragma once

#include <algorithm>

namespace pf::lbm {

// Cells per run: its (tau*, omega) buffers and the populations it read stay
// in L1 for the collision that follows.
inline constexpr int kLesChunk = 256;

// For each run [begin, end) of [x_begin, x_end): relax(begin, end, tau, omega)
// fills tau[x - begin] and omega[x - begin], then collide(begin, end, tau, omega).
template <class Relax, class Collide>
inline void in_les_runs(int x_begin, int x_end, Relax&& relax, Collide&& collide) {
  alignas(64) double tau[kLesChunk], omega[kLesChunk];
  for (int begin = x_begin; begin < x_end; begin += kLesChunk) {
    const int end = std::min(x_end, begin + kLesChunk);
    relax(begin, end, tau, omega);
    collide(begin, end, static_cast<const double*>(tau), static_cast<const double*>(omega));
  }
}

}  // namespace pf::lbm
