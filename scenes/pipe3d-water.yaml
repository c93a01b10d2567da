# The lab's pipe (0.1 m across, a 0.5 m periodic section) in 3D: a D3Q19 fluid
# in a round pipe with interpolated bounce-back walls (docs/method.md section 9),
# filled with water at V = 1.0 m/s centreline from the power-law profile, no
# particles and no pump, so that it slows down as the wall takes its energy.
# dx = 2 mm puts 50 cells across; dt = 0.1 ms keeps the lattice Mach number
# at 0.09.
name: pipe3d-water
description: 3D round pipe, water only, V = 1.0 m/s centreline, 0.05 s
geometry: pipe3d
pipe:
  length_m: 0.5
  diameter_m: 0.1
lattice:
  dx_m: 2.0e-3
  dt_s: 1.0e-4
fluid:
  density_kg_m3: 1000
  viscosity_m2_s: 1.0e-6
  collision: regularized
  smagorinsky_constant: 0.14
  wall_model: none
initial_flow:
  velocity_m_s: 1.0
  velocity_is: centreline
  power_law_exponent: 4.6
  perturbation: 1.0e-3
  seed: 1
drive:
  mode: none
run:
  duration_s: 0.05
output:
  interval_s: 2.0e-3
