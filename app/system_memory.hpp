// The memory a run may take on this machine, for `pipeflow check` and the
// scene loader's refusal of a 3D lattice that would not fit.
#pragma once

namespace pf::app {

// MemAvailable of /proc/meminfo (what the kernel can hand out without
// swapping), or the physical memory where that cannot be read; bytes.
double available_memory_bytes();

}  // namespace pf::app
