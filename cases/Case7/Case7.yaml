# SPHysics case for sphgen, converted from Case7.txt by sphgen --to-yaml.
# Keys, values and defaults: README.md, "YAML case files".
options:
  start: new                        # new, restart, new_with_checkpoints, restart_with_checkpoints
  kernel: cubic_spline              # gaussian, quadratic, cubic_spline, wendland
  integrator: symplectic            # predictor_corrector, verlet, symplectic, beeman
  density_filter: none              # none, shepard, mls
  kernel_correction: none           # none, kernel, gradient
  viscosity: laminar                # artificial, laminar, laminar_sps
  viscosity_value: 1.0e-06          # kinematic viscosity (m^2/s)
  vorticity: false                  # write the vorticity
  eos: tait                         # equation of state: tait, ideal_gas, morris
  h_swl: 0.5                        # depth for the speed of sound (m)
  sound_coef: 30.0                  # speed-of-sound coefficient (10 - 40)
  boundary: repulsive               # repulsive, dynamic
  wall_viscosity: 0.0008            # repulsive boundaries
  h_coefficient: 0.92               # h = coefficient * sqrt(dx^2 + dz^2)
  riemann: conservative             # Riemann solver: none, conservative, non_conservative
  tvd: true                         # TVD reconstruction
  beta_lim: 1.3                     # slope limiter
  precision: double                 # of the solver's positions: single, double
domain:
  geometry: beach                   # box, beach, external
  lattice: simple_cubic             # fluid lattice: simple_cubic, body_centred_cubic
  length: 13.0                      # LX (m)
  height: 0.8                       # LZ (m)
  dx: 0.02                          # particle spacing (m)
  dz: 0.02
  flat_length: 1.48                 # flat bed before the beach (m)
  slope: 2.8624                     # beach slope (degrees)
  periodic: {x: false, y: false, z: false}
obstacles:
  - shape: trapezoid                # rectangle, trapezoid
    foot_left: [9.605, 0.40625]     # [x, z] foot of the up-slope (m)
    top_left: [10.065, 0.6085]      # start of the top
    top_right: [10.28, 0.6085]      # end of the top
    foot_right: [10.62, 0.457]      # foot of the down-slope
wavemakers:
  - type: piston_from_file          # paddle: piston, piston_flap, piston_from_file
    x_centre: 0.0                   # mean x position (m)
    motion_file: FocusWavePaddle.dat # lines of time, x, u
    swl: 0.5                        # still-water level at the paddle (m)
    zmin: 0.0                       # bottom and top (m)
    zmax: 0.7
    t_start: 0.0                    # time the motion starts (s)
    components:                     # wave components: stroke (m), period (s), phase, start time (s)
      - {stroke: 0.0, period: 0.0, phase: 0.0, t_start: 0.0}
gates: []
bodies: []                          # floating bodies
fluid:
  flat: {xmin: 0.0, xmax: 1.48, zmin: 0.02, zmax: 0.5} # water over the flat bed (m)
  slope: {xmin: 1.5, xmax: 9.915, zmin: 0.02, zmax: 0.5} # water over the beach (m)
time:
  end: 12.0                         # tmax (s)
  output_interval: 0.04             # out (s)
  output_start: 0.0                 # trec_ini (s)
  detailed_output: {interval: 0.0, start: 1.0, end: -1.0} # end < start: none
  dt: 5.0e-05                       # initial time step (s)
  variable_dt: true
  cfl: 0.4                          # Courant number
legacy:
  compiler: 1                       # the legacy makefile's compiler (ignored)
