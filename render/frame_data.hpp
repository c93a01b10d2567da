// FrameData: the renderer's read-only view of one output instant (filled by the app from the engine).
#pragma once

#include <cmath>
#include <span>
#include <string>
#include <vector>

namespace pf::render {

// One DEM particle as drawn: a filled disk.
struct ParticleGlyph {
  int id = 0;
  double x_m = 0, y_m = 0;  // centre; x periodic in [0, nx*dx), y from the bottom wall
  double radius_m = 0;
  // 0 = never saltated, 1 = first to saltate, 2 = second, ... (docs/method.md section 7)
  int saltation_order = 0;
  double vx_m_s = 0, vy_m_s = 0;  // written to .vtp; vx is the live velocity plot's curve
  double lift_m = 0;                // lowest point above the bottom wall (the live lift plot)
  double first_saltation_time_s = -1;  // -1: not saltated (yet); the saltation marker's time
  bool saltating_now = false;  // its lowest point above the saltation height at this instant
  // A 3D run: the centre's offset from the drawn plane along the plane's normal (a frame of the
  // pipe's mid-plane: across the pipe from its axis), and the velocity along it. 0 in 2D.
  double z_m = 0, vz_m_s = 0;
};

// The fluid on an nx x ny lattice: cell (i,j) centre at ((i+0.5)dx, (j+0.5)dx), walls at y = 0 and
// y = ny*dx, periodic in x. Field arrays are spans (no copy) indexed j*nx + i, SI units.
struct FrameData {
  std::string scene_name;
  double time_s = 0;
  double flow_velocity_m_s = 0;  // the scene's nominal V, shown in the title and used for colours
  int nx = 0, ny = 0;
  double dx_m = 1e-3;
  std::span<const double> ux_m_s, uy_m_s;     // size nx*ny
  std::span<const double> density_kg_m3;      // optional (may be empty), .vti only
  std::span<const double> solid_fraction;     // optional (may be empty), .vti only
  std::vector<ParticleGlyph> particles;       // positions periodic in x in [0, nx*dx)
  // For the live plots and the profile inset (optional): the bulk (cross-section mean) velocity,
  // NaN when not known, and a reference profile u(y) on the rows j (size ny, or empty), e.g. the
  // initial power law, drawn against the frame's own u(y) in the inset.
  double bulk_velocity_m_s = NAN;
  // A 3D run's cross-section (optional): the speed on n x n cells across the pipe at x =
  // cross_section_x_m, index row * n + column (row upwards, column across), NaN outside the wall.
  // A 3D run's round pipe (0: the 2D channel): its diameter, the axis at height_m() / 2.
  double pipe_diameter_m = 0;
  int cross_section_n = 0;
  std::vector<double> cross_section_m_s;
  double cross_section_x_m = 0;
  std::vector<double> reference_profile_m_s;
  std::string reference_profile_name;

  double length_m() const { return nx * dx_m; }
  double height_m() const { return ny * dx_m; }
};

}  // namespace pf::render
