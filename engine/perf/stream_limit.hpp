// The bandwidth limit of the fluid kernel: a pure streaming copy over the same
// bytes as one LBM step (read 9 arrays, write 9), with no arithmetic.
#pragma once

#include "engine/lbm/lbm_field.hpp"
#include "engine/lbm/pipe_fluid_solver.hpp"

namespace pf::perf {

// Copies the 9 direction arrays of `in` into `out` (same sizes), in parallel
// over rows like the fluid kernel. Bytes moved: 2 * 9 * 8 per cell for float64.
void stream_copy(const lbm::LbmField& in, lbm::LbmField& out);

// Reads and writes back the 9 direction arrays of one lattice in place, in
// parallel over rows: the limit of an in-place streaming scheme, whose cell
// update moves the same 2 * 9 * 8 bytes without a second lattice.
void stream_in_place(lbm::LbmField& field);

// The 3D pipe's limit: its 19 direction arrays copied side by side, in
// parallel over rows along the axis; 2 * 19 * 8 bytes per cell.
void stream_copy(const lbm::PipeLattice& in, lbm::PipeLattice& out);
// Its in-place limit (the 3D AA pattern's): the 19 arrays of one lattice read
// and written back, the same 2 * 19 * 8 bytes per cell without a second lattice.
void stream_in_place(lbm::PipeLattice& field);

}  // namespace pf::perf
