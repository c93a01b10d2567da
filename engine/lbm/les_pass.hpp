// The LES relaxation in a pass of its own (docs/method.md section 3), as the
// 2D kernel does it (fluid_solver.cpp; the 3D kernel, whose collision loop
// has 19 populations of work per cell to hide it behind, fuses the LES into
// it): a row's cells are collided in runs of at most kLesChunk, each run first
// computing every cell's moments, stress and (tau*, 1/tau*) in a SIMD loop
// that keeps them in L1 buffers, then relaxing the populations with them.
// Fused into the 2D collision, the chain rho -> Pi -> two square roots ->
// 1/tau* holds up every population of the cell and the SIMD loop runs at that
// chain's latency (measured: the fused loop was slower than the split one);
// split, the first loop is short enough for the core to overlap many
// iterations, and the second has no division or square root left.
#pragma once

namespace pf::lbm {

// Cells per run: its eight buffers (8 KB) and the populations it read stay
// in L1 for the relaxation that follows.
inline constexpr int kLesChunk = 128;

}  // namespace pf::lbm
