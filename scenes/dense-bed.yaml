# A dense bed, the study's own next step (its conclusion: five beads limit the
# particle interactions; closely spaced clusters should be studied next).
# 300 beads of 6-10 mm (uniform in d, seeded) are rained onto the pipe bottom,
# settled under their buoyant weight in still water, and then carried by a flow
# that a pump holds at a bulk velocity of 1.5 m/s. bed.csv and bed_profile.csv
# record the transport rate, the bead velocity against height, the saltating
# fraction, the porosity and the bed's shear (docs/method.md section 10).
name: dense-bed
description: 300 beads of 6-10 mm deposited as a bed, pump holding bulk 1.5 m/s
pipe:
  length_m: 0.5
  diameter_m: 0.1
lattice:
  dx_m: 1.0e-3
  dt_s: 1.0e-5
  thickness_m: 1.0e-3
fluid:
  density_kg_m3: 1000
  viscosity_m2_s: 1.0e-6
  collision: regularized
  smagorinsky_constant: 0.14
  wall_model: mixing_length
initial_flow:
  velocity_m_s: 1.5
  velocity_is: bulk
  power_law_exponent: 7.0
  perturbation: 1.0e-3
drive:
  mode: bulk_velocity
  target_bulk_velocity_m_s: 1.5
particles:
  layout: bed
  count: 300
  density_kg_m3: 2650
  bed:
    size_distribution: uniform
    min_diameter_m: 0.006
    max_diameter_m: 0.010
    seed: 1
contact:
  # Chosen by the DEM's overlap criterion, not taken from the five-bead study (whose 2e7 N/m
  # needs 80 substeps per fluid step for 6 mm beads): the softest k at which the deepest overlap
  # stays below beta = 0.5% of a diameter at the fastest impact the scene can produce
  # (docs/method.md section 10). A bead of diameter d (mass m = rho_p pi d^2 t / 4, slab
  # t = 1 mm) striking the floor or a heavier bead head-on at v overlaps at most v sqrt(m / k),
  # so k >= rho_p pi t v^2 / (4 beta^2), whatever d. The fastest water, the peak of the flow
  # over the bed, is about 1.9 V, so v = 2 V = 3 m/s: k >= 7.49e5 N/m. The bed's weight
  # (about 3e-3 N on a floor contact) overlaps it by about 1e-6 d (1.1e-5 d measured, in force
  # chains). k_t = k_n as in the study. The 1/20-period substep rule then takes 16 substeps per
  # fluid step. tests/app/dense_bed_stiffness_test.cpp checks the bound in a flowing bed.
  normal_stiffness_N_m: 7.5e5
  tangential_stiffness_N_m: 7.5e5
  friction: 0.8
  restitution: 0.6
  # Without rolling resistance a pile of frictional disks has rolling mechanisms
  # and creeps: the deposited bed of this scene was still speeding up after
  # 50 ms of settling (a bead at 0.03 m/s). EPSD rolling resistance with
  # mu_r = 0.1, a common value for rounded grains, holds it: at rest below
  # 1e-6 m/s within about 20 ms (docs/method.md section 10).
  rolling_model: epsd
  rolling_friction: 0.1
gravity_m_s2: [0, -9.81]
run:
  duration_s: 0.5
output:
  interval_s: 0.02
  png_frames: true
  video: true
  # Hundreds of beads: black in the bed, magenta while saltating, white once landed
  # (the saltation-order colours cycle past the ninth bead).
  particle_colour: saltation_state
  # The bed fills about 40% of the pipe, so the flow above it runs well above the
  # bulk 1.5 m/s: the default top of 1.25 V would saturate it.
  velocity_max_m_s: 3.0
