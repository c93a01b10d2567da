// The 3D pipe scene of the command-line tests.
#pragma once

namespace pf::app::testing {

// 10 cells along the axis, 8 across (a 10 x 10 x 10 lattice with the solid layers).
constexpr const char* kSmallPipe = R"(name: small-pipe3d
geometry: pipe3d
pipe: {length_m: 0.02, diameter_m: 0.016}
lattice: {dx_m: 0.002, dt_s: 1.0e-4}
initial_flow: {velocity_m_s: 0.5, velocity_is: bulk}
drive: {mode: bulk_velocity, target_bulk_velocity_m_s: 0.5}
run: {duration_s: 0.002, threads: 1}
output: {interval_s: 0.0005, png_frames: false, video: false}
)";

// The same pipe with two 8 mm glass spheres on its bottom, 10 mm apart (4 cells across each),
// and the Table 1 contacts.
constexpr const char* kSmallPipeWithSpheres = R"(name: small-pipe3d-spheres
geometry: pipe3d
pipe: {length_m: 0.02, diameter_m: 0.016}
lattice: {dx_m: 0.002, dt_s: 1.0e-4}
initial_flow: {velocity_m_s: 0.5, velocity_is: bulk}
drive: {mode: bulk_velocity, target_bulk_velocity_m_s: 0.5}
particles: {count: 2, diameter_m: 0.008, layout: bed_row, gap_radii: 0.5, first_x_m: 0.004}
run: {duration_s: 0.002, threads: 1}
output: {interval_s: 0.0005, png_frames: false, video: false}
)";

}  // namespace pf::app::testing
