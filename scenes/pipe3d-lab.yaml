# The lab's validation (scenes/validation-lab.yaml, docs/validation.md) in the
# lab's own geometry: 20 mm glass spheres (2650 kg/m^3, the study's Table 1
# contacts) on the bottom of the round 0.1 m pipe, in a 0.5 m periodic section
# as pipe3d-water.yaml, a pump holding the bulk velocity at 1.0 m/s from a
# fully developed start, and the spheres spaced as the feed box put them into
# the pipe: 25 over 4 m, 0.16 m apart, which in the 0.5 m period is three
# spheres 0.167 m apart (layout feed). dx = 2 mm puts 50 cells across the pipe
# and 10 across a sphere; dt = 0.1 ms keeps the lattice Mach number at 0.11.
#
# The default duration (0.05 s, 500 steps) checks the set-up in a few minutes; the
# validation runs as long as the 2D lab scene:
#   pipeflow run scenes/pipe3d-lab.yaml --set run.duration_s=2.0
# and compares summary.json's stable_particle_vx_m_s with the lab's 0.479 m/s.
name: pipe3d-lab
description: 3D round pipe, three 20 mm spheres spaced as fed, pump holding bulk 1.0 m/s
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
  velocity_is: bulk
  power_law_exponent: 7.0  # fully developed, as the 2D lab scene
  perturbation: 1.0e-3
  seed: 1
drive:
  mode: bulk_velocity
  target_bulk_velocity_m_s: 1.0
particles:
  diameter_m: 0.020
  density_kg_m3: 2650
  layout: feed
  feed_spacing_m: 0.16  # the lab's 4 m / 25 beads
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
