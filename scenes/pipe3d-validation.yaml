# The study's own validation set-up (scenes/validation.yaml, docs/validation.md)
# in the lab's geometry: five 20 mm glass spheres (2650 kg/m^3, the study's
# Table 1 contacts) a radius apart on the bottom of the round 0.1 m pipe, in a
# 0.5 m periodic section, water started from the power law at V = 1.0 m/s on the
# centreline and no pump, as the study's 2D simulation (which gave 0.522 m/s).
# dx = 2 mm puts 50 cells across the pipe and 10 across a sphere; dt = 0.1 ms
# keeps the lattice Mach number at 0.11.
#
# The default duration (0.05 s, 500 steps) checks the set-up in a few minutes;
# `pipeflow study validation-3d` runs it for 1 s, as the 2D study case, beside
# the 2D run and scenes/pipe3d-lab.yaml.
name: pipe3d-validation
description: 3D round pipe, five 20 mm spheres a radius apart, V = 1.0 m/s centreline, no pump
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
  wall_model: mixing_length
initial_flow:
  velocity_m_s: 1.0
  velocity_is: centreline
  power_law_exponent: 4.6
  perturbation: 1.0e-3
  seed: 1
drive:
  mode: none
particles:
  count: 5
  diameter_m: 0.020
  density_kg_m3: 2650
  layout: bed_row
  gap_radii: 1.0
  first_x_m: 0.1
  saltation_threshold_diameters: 0.1
contact:
  normal_stiffness_N_m: 2.0e7
  tangential_stiffness_N_m: 2.0e7
  friction: 0.8
  restitution: 0.6
coupling:
  weighting: noble_torczynski
  solid_velocity: with_rotation
gravity_m_s2: [0, -9.81]
run:
  duration_s: 0.05
output:
  interval_s: 0.005
  png_frames: true
  video: true
  fps: 25
